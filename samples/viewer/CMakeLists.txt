# ppom-viewer: GLFW window, OpenGL 4.5 core, Dear ImGui panel. Skipped (with a message) where GLFW or
# Dear ImGui is missing, so the rest of the project still configures.
find_package(glfw3 QUIET)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
if(NOT TARGET glfw OR NOT IMGUI_FOUND)
  message(STATUS "ppom-viewer skipped: needs GLFW 3 (libglfw3-dev) and Dear ImGui (libimgui-dev)")
  return()
endif()

add_executable(ppom-viewer main.cpp)
# ppom::cooker cooks the built-in sample when no file is given; OpenImageIO writes --screenshot.
target_link_libraries(ppom-viewer PRIVATE ppom::gl ppom::cooker glfw PkgConfig::IMGUI PkgConfig::EPOXY
  OpenImageIO::OpenImageIO ppom::cli CLI11::CLI11 ppom_warnings)
install(TARGETS ppom-viewer RUNTIME DESTINATION bin)
