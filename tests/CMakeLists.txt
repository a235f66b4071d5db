include(GoogleTest)

add_executable(ppom_cooker_tests test_maxmip.cpp test_bounds.cpp test_shell.cpp test_cook.cpp)
target_link_libraries(ppom_cooker_tests PRIVATE ppom::cooker ppom::sample_scenes draco::draco OpenImageIO::OpenImageIO OpenMeshCore
  GTest::gtest_main ppom_warnings)
gtest_discover_tests(ppom_cooker_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cooker)

add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:ppom-cook> ${PROJECT_SOURCE_DIR})
add_test(NAME gltf_validator COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/validate_outputs.sh $<TARGET_FILE:ppom-cook> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli gltf_validator PROPERTIES LABELS cooker)
add_test(NAME cook_pipeline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/pipeline_test.sh $<TARGET_FILE:ppom-cook> ${PROJECT_SOURCE_DIR})
set_tests_properties(cook_pipeline PROPERTIES LABELS cooker)
