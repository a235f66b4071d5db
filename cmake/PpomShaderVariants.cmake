# ppom_shader_variants(<out_var>): every shader variant the renderer builds, read from
# shaders/ppom_variants.txt (the one list), each with and without PPOM_USE_COUNTERS, for both
# stages. Each entry is "program|stage|feature|counters|file" with feature the switches joined by
# "+" ("-" for none), counters 0
# or 1, and file the variant's build name "<program>.<stage>[.<feature>][.PPOM_USE_COUNTERS]"
# (runtime/src/shader_sources.cpp names the cross-compiled files the same way).
#
# ppom_shader_variant_defines(<out_var> <entry>): the -D flags of one entry.
function(ppom_shader_variants out_var)
  file(STRINGS ${PROJECT_SOURCE_DIR}/shaders/ppom_variants.txt lines REGEX "^[a-z]")
  # A variant added to the list reconfigures the build (the cross-compiled files are listed here).
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/ppom_variants.txt)
  set(entries "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
    list(GET fields 0 program)
    list(GET fields 1 feature)
    foreach(counters 0 1)
      foreach(stage vert frag)
        set(file "${program}.${stage}")
        if(NOT feature STREQUAL "-")
          string(APPEND file ".${feature}")
        endif()
        if(counters)
          string(APPEND file ".PPOM_USE_COUNTERS")
        endif()
        list(APPEND entries "${program}|${stage}|${feature}|${counters}|${file}")
      endforeach()
    endforeach()
  endforeach()
  set(${out_var} ${entries} PARENT_SCOPE)
endfunction()

function(ppom_shader_variant_defines out_var entry)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 2 feature)
  list(GET fields 3 counters)
  set(defines "")
  if(NOT feature STREQUAL "-")
    string(REPLACE "+" ";" switches "${feature}")
    foreach(switch IN LISTS switches)
      list(APPEND defines "-D${switch}")
    endforeach()
  endif()
  if(counters)
    list(APPEND defines "-DPPOM_USE_COUNTERS")
  endif()
  set(${out_var} ${defines} PARENT_SCOPE)
endfunction()
