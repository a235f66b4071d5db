# The portable core: header-only math shared by GLSL/HLSL entry points and C++ (cooker, tests).
add_library(ppom_core INTERFACE)
add_library(ppom::core ALIAS ppom_core)
target_include_directories(ppom_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_DATADIR}/ppom/shaders/core>)
target_link_libraries(ppom_core INTERFACE glm::glm)
