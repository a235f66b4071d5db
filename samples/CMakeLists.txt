add_library(ppom_sample_scenes STATIC scenes/sample_scenes.cpp)
add_library(ppom::sample_scenes ALIAS ppom_sample_scenes)
target_include_directories(ppom_sample_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
target_link_libraries(ppom_sample_scenes PUBLIC glm::glm PRIVATE ppom_warnings)

# The viewer cooks the built-in sample with the cooker library, so it needs the tools built too.
if(PPOM_BUILD_SAMPLES AND PPOM_BUILD_TOOLS)
  add_subdirectory(viewer)
endif()
