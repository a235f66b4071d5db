cmake_minimum_required(VERSION 3.20)
project(ppom VERSION 0.1.0 LANGUAGES C CXX)

option(PPOM_BUILD_TOOLS "Build ppom-cook and the other tools" ON)
option(PPOM_BUILD_TESTS "Build the test suite" ON)
option(PPOM_BUILD_SAMPLES "Build the sample scenes and viewer" ON)
option(PPOM_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(PPOM_WERROR "Treat compiler warnings as errors" OFF)
option(PPOM_SANITIZE "Build every target with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PPOM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang; implies ASan + UBSan)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PpomSanitizers)  # PPOM_SANITIZE / PPOM_FUZZ: flags for every target below

# Warnings for our own targets only (dependency headers are included as SYSTEM).
add_library(ppom_warnings INTERFACE)
target_compile_options(ppom_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
if(PPOM_WERROR)
  target_compile_options(ppom_warnings INTERFACE -Werror)
endif()

include(PpomDependencies)
include(GNUInstallDirs)  # before shaders/: ppom::core's install interface names CMAKE_INSTALL_DATADIR

# Lowest layer first: each folder depends only on the ones above it in this list.
add_subdirectory(shaders)  # ppom::core, the portable math
add_subdirectory(gltf)
add_subdirectory(runtime)
add_subdirectory(scenes)   # ppom::sample_scenes, pure geometry and height maps
add_subdirectory(cli)      # ppom::cli, exit codes and --version text of every program
if(PPOM_BUILD_TOOLS)
  add_subdirectory(cooker)
  add_subdirectory(tools)
endif()
add_subdirectory(samples)  # the viewer (on the cooker and ppom::gl)
if(PPOM_BUILD_BENCHMARKS AND PPOM_BUILD_TOOLS)
  add_subdirectory(bench)
endif()
if(PPOM_BUILD_TESTS AND PPOM_BUILD_TOOLS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PPOM_FUZZ)
  if(NOT PPOM_BUILD_TOOLS)
    message(FATAL_ERROR "PPOM_FUZZ needs PPOM_BUILD_TOOLS (the targets link the cooker library)")
  endif()
  add_subdirectory(fuzz)
endif()
