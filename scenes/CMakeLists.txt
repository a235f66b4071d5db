# The built-in sample geometry and procedural height maps: pure functions of their parameters (no
# I/O, only glm), so they sit at the bottom of the build, below the cooker. The cooker's built-in
# sample (`ppom-cook -o DIR`), the viewer, the tests and the benchmarks all draw on them; samples/
# holds only programs built on top (the viewer, the cook-pipeline consumer project).
add_library(ppom_sample_scenes STATIC sample_scenes.cpp)
add_library(ppom::sample_scenes ALIAS ppom_sample_scenes)
target_include_directories(ppom_sample_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppom_sample_scenes PUBLIC glm::glm PRIVATE ppom_warnings)
