# Tools: headless rendering.
add_library(ppom_offscreen STATIC common/offscreen.cpp)
target_include_directories(ppom_offscreen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(ppom_offscreen PRIVATE PkgConfig::EPOXY OpenImageIO::OpenImageIO ppom_warnings)

add_executable(ppom-render render/main.cpp)
target_link_libraries(ppom-render PRIVATE ppom::gl ppom_offscreen CLI11::CLI11 ppom_warnings)
install(TARGETS ppom-render RUNTIME DESTINATION bin)
