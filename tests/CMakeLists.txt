include(GoogleTest)

add_executable(ppom_cooker_tests test_maxmip.cpp test_bounds.cpp test_shell.cpp test_cook.cpp)
target_link_libraries(ppom_cooker_tests PRIVATE ppom::cooker ppom::sample_scenes draco::draco OpenMeshCore
  GTest::gtest_main ppom_warnings)
gtest_discover_tests(ppom_cooker_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cooker)
