# Benchmarks: programs that report (bench/cook_bench.sh runs them with the peers); not tests.
add_executable(make_bench_inputs make_bench_inputs.cpp)
target_link_libraries(make_bench_inputs PRIVATE ppom_cooker ppom_warnings)
add_executable(maxmip_bench maxmip_bench.cpp)
target_link_libraries(maxmip_bench PRIVATE ppom_cooker ppom_warnings)
add_executable(load_time load_time.cpp)  # bench/bytes.sh: load time of plain, R8 and --meshopt cooks
target_link_libraries(load_time PRIVATE ppom::runtime ppom_warnings)
add_executable(speed_error speed_error.cpp)
target_link_libraries(speed_error PRIVATE ppom::gl ppom_cooker ppom_offscreen ppom_micromesh ppom_compare ppom_warnings)
add_executable(cost_breakdown cost_breakdown.cpp)  # bench/cost_breakdown.sh: where the frame goes, stage by stage
target_link_libraries(cost_breakdown PRIVATE ppom::gl ppom_cooker ppom_offscreen ppom_micromesh ppom_compare ppom_warnings)
if(PPOM_HAVE_VULKAN)  # the OpenGL / Vulkan side-by-side table
  target_link_libraries(speed_error PRIVATE ppom::vk)
  target_compile_definitions(speed_error PRIVATE PPOM_HAVE_VULKAN=1)
endif()

# Numerical hard cases of the shared core, with and without FMA contraction (tests/numerics/).
include(${PROJECT_SOURCE_DIR}/tests/numerics/numerics.cmake)
ppom_numerics_core_object(ppom_numerics_core_fma fma numericsCoreFma ppom_numcore_fma)
ppom_numerics_core_object(ppom_numerics_core_nofma nofma numericsCoreNoFma ppom_numcore_nofma)
add_executable(numerics_report numerics_report.cpp $<TARGET_OBJECTS:ppom_numerics_core_fma>
  $<TARGET_OBJECTS:ppom_numerics_core_nofma>)
target_link_libraries(numerics_report PRIVATE ppom_numerics_common ppom_warnings)
add_executable(many_objects many_objects.cpp)  # hundreds of instances: all prism POM, the relief LOD, all classic POM
target_link_libraries(many_objects PRIVATE ppom::gl ppom_cooker ppom_offscreen ppom_compare ppom_warnings)
if(PPOM_HAVE_VULKAN)  # many_objects --api vulkan
  target_link_libraries(many_objects PRIVATE ppom::vk)
  target_compile_definitions(many_objects PRIVATE PPOM_HAVE_VULKAN=1)
endif()
add_executable(lod_thresholds lod_thresholds.cpp)  # the relief LOD's thresholds: cheaper methods' error against prism POM by relief span
target_link_libraries(lod_thresholds PRIVATE ppom::gl ppom_cooker ppom_offscreen ppom_compare ppom_warnings)
