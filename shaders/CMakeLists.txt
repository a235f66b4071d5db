# The portable core: header-only math (core/) and frame layer (frame/) shared by the GLSL and HLSL
# entry points and C++ (cooker, renderer, tests).
add_library(ppom_core INTERFACE)
add_library(ppom::core ALIAS ppom_core)
# Installed as ppom::core. Its headers are installed once, with the shader pack they belong to
# (runtime/CMakeLists.txt: share/ppom/shaders/core beside glsl/ and hlsl/, whose entry points
# include "../core/ppom_core.h"), so the install interface points there.
target_include_directories(ppom_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/frame>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_DATADIR}/ppom/shaders/core>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_DATADIR}/ppom/shaders/frame>)
target_link_libraries(ppom_core INTERFACE glm::glm)
set_target_properties(ppom_core PROPERTIES EXPORT_NAME core)
install(TARGETS ppom_core EXPORT ppomTargets)

# The files the OpenGL backend embeds (runtime/CMakeLists.txt): GLSL entry points and includes as
# they are, and the HLSL entry points cross-compiled at build time.
file(GLOB PPOM_SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.h ${CMAKE_CURRENT_SOURCE_DIR}/frame/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.frag)
list(APPEND PPOM_SHADER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ppom_variants.txt)
file(GLOB PPOM_HLSL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hlsl/*.hlsl ${CMAKE_CURRENT_SOURCE_DIR}/hlsl/*.hlsli)
set(PPOM_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
set(PPOM_SHADER_SOURCES ${PPOM_SHADER_SOURCES} CACHE INTERNAL "GLSL and core files embedded by the GL backend")
set(PPOM_HLSL_SOURCES ${PPOM_HLSL_SOURCES} CACHE INTERNAL "HLSL files cross-compiled by the GL backend's build")
