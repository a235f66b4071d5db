# Tools: headless rendering, the ground-truth reference, image comparison, baking.
add_library(ppom_offscreen STATIC common/offscreen.cpp)
target_include_directories(ppom_offscreen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(ppom_offscreen PRIVATE PkgConfig::EPOXY OpenImageIO::OpenImageIO ppom_warnings)

# The ground truth as geometry (micro-tessellated, displaced on the CPU).
add_library(ppom_micromesh STATIC reference/micromesh.cpp)
target_include_directories(ppom_micromesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reference)
target_link_libraries(ppom_micromesh PUBLIC ppom::runtime PRIVATE glm::glm ppom_warnings)

# Error metrics between two renders (also a library for tests and benchmarks).
add_library(ppom_compare STATIC compare/compare.cpp)
target_include_directories(ppom_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/compare)
target_link_libraries(ppom_compare PRIVATE OpenImageIO::OpenImageIO ppom_warnings)

# The command line shared by ppom-render and ppom-reference (render_app.h).
add_library(ppom_render_app STATIC render/render_app.cpp)
target_include_directories(ppom_render_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(ppom_render_app PUBLIC ppom::gl ppom_offscreen ppom_micromesh PRIVATE ppom::cli CLI11::CLI11 ppom_warnings)
if(PPOM_HAVE_VULKAN)
  target_link_libraries(ppom_render_app PUBLIC ppom::vk)
  target_compile_definitions(ppom_render_app PRIVATE PPOM_HAVE_VULKAN=1)
endif()

add_executable(ppom-render render/main.cpp)
target_link_libraries(ppom-render PRIVATE ppom_render_app ppom_warnings)
add_executable(ppom-reference reference/main.cpp)
target_link_libraries(ppom-reference PRIVATE ppom_render_app ppom_warnings)
add_executable(ppom-compare compare/main.cpp)
target_link_libraries(ppom-compare PRIVATE ppom_compare ppom::cli CLI11::CLI11 ppom_warnings)
add_executable(ppom-bake reference/bake.cpp)
target_link_libraries(ppom-bake PRIVATE ppom_micromesh ppom::cooker ppom::cli CLI11::CLI11 ppom_warnings)
install(TARGETS ppom-render ppom-reference ppom-compare ppom-bake RUNTIME DESTINATION bin)

# Cooked files checked as the runtime loads them, every problem named.
add_executable(ppom-validate validate/main.cpp)
target_link_libraries(ppom-validate PRIVATE ppom::runtime ppom::cli CLI11::CLI11 ppom_warnings)
install(TARGETS ppom-validate RUNTIME DESTINATION bin)
