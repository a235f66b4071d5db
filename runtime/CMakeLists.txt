# The extension's format definitions (header-only for now; the loader library comes with the runtime).
add_library(ppom_format INTERFACE)
add_library(ppom::format ALIAS ppom_format)
target_include_directories(ppom_format INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
