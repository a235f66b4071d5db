# What every command-line program shares (ppom-cook in cooker/, the tools in tools/, the viewer in
# samples/viewer/): the exit-code classes and the --version text. Header-only and below the
# cooker, so that every program includes it by its own path (ppom_cli/...), never by climbing out
# of its folder. The version comes from project(), written into a generated header.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/ppom_cli/version.h @ONLY)
add_library(ppom_cli INTERFACE)
add_library(ppom::cli ALIAS ppom_cli)
target_include_directories(ppom_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(ppom_cli INTERFACE ppom::format)
