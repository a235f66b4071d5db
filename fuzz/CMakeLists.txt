# libFuzzer targets (PPOM_FUZZ=ON, clang): every library they link is built with coverage
# instrumentation plus ASan + UBSan (cmake/PpomSanitizers.cmake). Seeds: fuzz/make-corpus.sh;
# bounded runs: fuzz/run-fuzzers.sh (scripts/test.sh runs both).
foreach(target fuzz_gltf fuzz_heightmap fuzz_cook fuzz_load)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE ppom_warnings)
endforeach()
target_link_libraries(fuzz_gltf PRIVATE ppom::gltf)
target_link_libraries(fuzz_heightmap PRIVATE ppom::cooker OpenImageIO::OpenImageIO)
target_link_libraries(fuzz_cook PRIVATE ppom::cooker ppom::runtime)
target_link_libraries(fuzz_load PRIVATE ppom::runtime)
add_custom_target(fuzzers DEPENDS fuzz_gltf fuzz_heightmap fuzz_cook fuzz_load)
