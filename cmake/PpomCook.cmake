# PpomCook.cmake - cook glTF assets as build steps.
#
#   include(PpomCook)            # or find_package(ppom) once installed
#   ppom_cook(OUTPUT out.glb INPUT in.glb HEIGHT bricks.png [HEIGHT_SCALE 0.05] [HEIGHT_OFFSET -0.025]
#             [ARGS <more ppom-cook flags>...])
#   ppom_add_cooked_assets(assets ALL OUTPUTS out.glb ...)   # a target that builds them
#
# Each ppom_cook() adds one custom command with a depfile written by ppom-cook itself, so the
# build re-cooks an asset when its glTF, its buffers, its images or its height maps change, and
# Ninja (or any executor of Ninja/CMake steps) cooks independent assets in parallel.
# The cooker comes from PPOM_COOK_EXECUTABLE, else the in-tree or imported target ppom-cook,
# else ppom-cook on the PATH.

function(_ppom_cook_executable out_var)
  if(PPOM_COOK_EXECUTABLE)
    set(${out_var} "${PPOM_COOK_EXECUTABLE}" PARENT_SCOPE)
  elseif(TARGET ppom::cook)
    set(${out_var} "$<TARGET_FILE:ppom::cook>" PARENT_SCOPE)
  elseif(TARGET ppom-cook)
    set(${out_var} "$<TARGET_FILE:ppom-cook>" PARENT_SCOPE)
  else()
    find_program(_ppom_cook_path ppom-cook REQUIRED)
    set(${out_var} "${_ppom_cook_path}" PARENT_SCOPE)
  endif()
endfunction()

function(ppom_cook)
  cmake_parse_arguments(PC "" "OUTPUT;INPUT;HEIGHT_SCALE;HEIGHT_OFFSET" "HEIGHT;ARGS" ${ARGN})
  if(NOT PC_OUTPUT OR NOT PC_INPUT OR NOT PC_HEIGHT)
    message(FATAL_ERROR "ppom_cook: OUTPUT, INPUT and HEIGHT are required")
  endif()
  get_filename_component(output "${PC_OUTPUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  get_filename_component(input "${PC_INPUT}" ABSOLUTE)
  _ppom_cook_executable(cook)
  set(args -i "${input}" -o "${output}" --depfile "${output}.d")
  set(height_files "")
  foreach(h IN LISTS PC_HEIGHT)
    # MATERIAL=FILE or FILE; make the file absolute for the command and the dependency.
    if(h MATCHES "^([^=]*)=(.*)$")
      get_filename_component(file "${CMAKE_MATCH_2}" ABSOLUTE)
      list(APPEND args --height "${CMAKE_MATCH_1}=${file}")
    else()
      get_filename_component(file "${h}" ABSOLUTE)
      list(APPEND args --height "${file}")
    endif()
    list(APPEND height_files "${file}")
  endforeach()
  if(DEFINED PC_HEIGHT_SCALE)
    list(APPEND args --height-scale ${PC_HEIGHT_SCALE})
  endif()
  if(DEFINED PC_HEIGHT_OFFSET)
    list(APPEND args --height-offset ${PC_HEIGHT_OFFSET})
  endif()
  get_filename_component(output_dir "${output}" DIRECTORY)
  add_custom_command(
    OUTPUT "${output}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${output_dir}"
    COMMAND ${cook} ${args} ${PC_ARGS}
    DEPENDS "${input}" ${height_files} ${cook}
    DEPFILE "${output}.d"
    COMMENT "Cooking ${PC_INPUT}"
    VERBATIM)
endfunction()

function(ppom_add_cooked_assets name)
  cmake_parse_arguments(PA "ALL" "" "OUTPUTS" ${ARGN})
  set(outputs "")
  foreach(o IN LISTS PA_OUTPUTS)
    get_filename_component(abs "${o}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
    list(APPEND outputs "${abs}")
  endforeach()
  if(PA_ALL)
    add_custom_target(${name} ALL DEPENDS ${outputs})
  else()
    add_custom_target(${name} DEPENDS ${outputs})
  endif()
endfunction()
