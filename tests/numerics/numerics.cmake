# numerics.cmake - targets of the numerics suite (tests/numerics/), included by tests/ and bench/.
#
# The shared core is compiled in float twice: with FMA contraction (as GPU compilers do) and
# without. FMA code needs the CPU to have it: on x86 we read /proc/cpuinfo; elsewhere (ARM has
# FMA in its base ISA) -ffp-contract=fast alone contracts.
include_guard(GLOBAL)

if(NOT DEFINED CACHE{PPOM_NUMERICS_FMA_FLAGS})
  set(_flags "")
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
      if(EXISTS /proc/cpuinfo)
        file(STRINGS /proc/cpuinfo _cpu REGEX "^flags" LIMIT_COUNT 1)
        if(_cpu MATCHES "[ \t]fma([ \t]|$)")
          set(_flags -ffp-contract=fast -mfma)
        endif()
      endif()
    elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64|ARM64")
      set(_flags -ffp-contract=fast)
    endif()
  endif()
  set(PPOM_NUMERICS_FMA_FLAGS "${_flags}" CACHE INTERNAL "flags of the numerics suite's FMA variant (empty: no FMA here)")
  if(_flags)
    message(STATUS "numerics: FMA variant built with ${_flags}")
  else()
    message(STATUS "numerics: no FMA on this CPU; the FMA variant is the default build")
  endif()
endif()
set(PPOM_NUMERICS_NOFMA_FLAGS -ffp-contract=off)
# To measure a candidate patch of the core with the same suite, point this at a patched copy of
# shaders/core/ppom_core.h (next to a copy of ppom_lang.h) and rebuild the numerics targets.
set(PPOM_NUMERICS_CORE_HEADER "" CACHE FILEPATH "numerics suite: measure this ppom_core.h instead of shaders/core's")

# Reference, cases and statistics: ordinary flags (the reference is double precision).
add_library(ppom_numerics_common STATIC ${CMAKE_CURRENT_LIST_DIR}/reference.cpp ${CMAKE_CURRENT_LIST_DIR}/cases.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cases_queries.cpp ${CMAKE_CURRENT_LIST_DIR}/cases_watertight.cpp)
target_include_directories(ppom_numerics_common PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(ppom_numerics_common PUBLIC ppom::cooker glm::glm PRIVATE ppom_warnings)

# ppom_numerics_flags(<target> fma|nofma): the variant's flags on every source of <target>, and the
# definitions core_variant.cpp reads (variant 1 = FMA contraction, 2 = none, 0 = default build).
function(ppom_numerics_flags target variant)
  if(variant STREQUAL "fma")
    target_compile_options(${target} PRIVATE ${PPOM_NUMERICS_FMA_FLAGS})
    if(PPOM_NUMERICS_FMA_FLAGS)
      target_compile_definitions(${target} PRIVATE PPOM_NUMERICS_VARIANT=1)
    else()
      target_compile_definitions(${target} PRIVATE PPOM_NUMERICS_VARIANT=0)
    endif()
  else()
    target_compile_options(${target} PRIVATE ${PPOM_NUMERICS_NOFMA_FLAGS})
    target_compile_definitions(${target} PRIVATE PPOM_NUMERICS_VARIANT=2)
  endif()
  if(PPOM_NUMERICS_CORE_HEADER)
    target_compile_definitions(${target} PRIVATE "PPOM_NUMERICS_CORE_HEADER=\"${PPOM_NUMERICS_CORE_HEADER}\"")
  endif()
endfunction()

# ppom_numerics_core_object(<name> fma|nofma <api function> <namespace>): the core as an object
# library, for programs that hold both variants (the report).
function(ppom_numerics_core_object name variant api ns)
  add_library(${name} OBJECT ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/core_variant.cpp)
  target_link_libraries(${name} PRIVATE ppom::core ppom_warnings)
  ppom_numerics_flags(${name} ${variant})
  target_compile_definitions(${name} PRIVATE PPOM_NUMERICS_API=${api} PPOM_NUMERICS_CORE_NS=${ns})
endfunction()
