# Benchmarks: programs that report (bench/cook_bench.sh runs them with the peers); not tests.
add_executable(make_bench_inputs make_bench_inputs.cpp)
target_link_libraries(make_bench_inputs PRIVATE ppom_cooker ppom_warnings)
add_executable(maxmip_bench maxmip_bench.cpp)
target_link_libraries(maxmip_bench PRIVATE ppom_cooker ppom_warnings)
