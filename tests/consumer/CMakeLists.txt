# A tiny engine-side consumer of the installed package: find_package(ppom) with the version being
# tested, the runtime, the portable core (ppom_core.h) and, unless PPOM_CONSUMER_GL is off, the GL
# backend; ppom_cook() from the package cooks an asset as a build step with the exported ppom::cook.
# -DPPOM_VERSION=<version to ask for> -DPPOM_SAMPLE_DIR=<folder written by `ppom-cook -o`>
cmake_minimum_required(VERSION 3.20)
project(ppom_consumer CXX)
option(PPOM_CONSUMER_GL "link ppom::gl too (needs epoxy)" ON)
option(PPOM_CONSUMER_VK "link ppom::vk too and draw a frame with it" OFF)
set(components runtime core cook render)
if(PPOM_CONSUMER_GL)
  list(APPEND components gl)
endif()
if(PPOM_CONSUMER_VK)
  list(APPEND components vk)
endif()
find_package(ppom ${PPOM_VERSION} REQUIRED COMPONENTS ${components})
foreach(target IN ITEMS ppom::runtime ppom::format ppom::core ppom::cook ppom::render)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "${target} missing from the package")
  endif()
endforeach()
# The shader pack for engines that compile or load it themselves: SPIR-V and the binding table.
foreach(file IN ITEMS ppom_bindings.json spirv/glsl/prism.frag.spv spirv/hlsl/prism.frag.spv glsl/prism.frag hlsl/prism.frag.hlsl)
  if(NOT EXISTS ${ppom_SHADER_DIR}/${file})
    message(FATAL_ERROR "${ppom_SHADER_DIR}/${file} missing from the package")
  endif()
endforeach()
if(NOT COMMAND ppom_cook)
  message(FATAL_ERROR "ppom_cook() missing from the package")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ppom::runtime ppom::render ppom::core)
if(PPOM_CONSUMER_GL)
  target_link_libraries(consumer PRIVATE ppom::gl)
  target_compile_definitions(consumer PRIVATE PPOM_CONSUMER_GL=1)
endif()
if(PPOM_CONSUMER_VK)
  target_link_libraries(consumer PRIVATE ppom::vk)
  target_compile_definitions(consumer PRIVATE PPOM_CONSUMER_VK=1)
endif()
target_compile_features(consumer PRIVATE cxx_std_17)

# No PPOM_COOK_EXECUTABLE and no in-tree ppom-cook here: ppom_cook() must find the imported ppom::cook.
if(PPOM_SAMPLE_DIR)
  ppom_cook(OUTPUT cooked/sphere.glb INPUT ${PPOM_SAMPLE_DIR}/sphere.source.glb HEIGHT ${PPOM_SAMPLE_DIR}/bricks.png
            HEIGHT_SCALE 0.08 HEIGHT_OFFSET -0.04)
  ppom_add_cooked_assets(consumer_assets ALL OUTPUTS cooked/sphere.glb)
endif()
