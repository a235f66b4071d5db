# A consumer project that cooks several assets as build steps with ppom_cook(): what an engine's
# asset build does. Configure with -DPPOM_ASSET_DIR=<folder with the sample sources> (written by
# `ppom-cook -o <folder>`) and -DPPOM_COOK_EXECUTABLE=<path to ppom-cook>.
cmake_minimum_required(VERSION 3.20)
project(ppom_cook_pipeline NONE)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_LIST_DIR}/../../cmake)
include(PpomCook)

set(A ${PPOM_ASSET_DIR})
ppom_cook(OUTPUT cooked/sphere-bricks.glb INPUT ${A}/sphere.source.glb HEIGHT ${A}/bricks.png
          HEIGHT_SCALE 0.08 HEIGHT_OFFSET -0.04)
ppom_cook(OUTPUT cooked/sphere-thin.gltf INPUT ${A}/sphere.source.glb HEIGHT ${A}/thin.png HEIGHT_SCALE 0.05)
ppom_cook(OUTPUT cooked/cylinder-thin.glb INPUT ${A}/cylinder.source.glb HEIGHT ${A}/thin.png HEIGHT_SCALE 0.05)
ppom_cook(OUTPUT cooked/cylinder-bricks.glb INPUT ${A}/cylinder.source.glb HEIGHT cylinder=${A}/bricks.png
          HEIGHT_SCALE 0.04 ARGS --wrap repeat)
ppom_add_cooked_assets(assets ALL OUTPUTS cooked/sphere-bricks.glb cooked/sphere-thin.gltf cooked/cylinder-thin.glb
                       cooked/cylinder-bricks.glb)
