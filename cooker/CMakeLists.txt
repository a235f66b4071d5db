# The cooker as a library of stages (tests link it) plus a thin CLI. The built-in sample
# (sample.cpp) draws its geometry from ppom::sample_scenes, a layer below (scenes/), not from samples/.
add_library(ppom_cooker STATIC
  heightmap.cpp bounds.cpp shell.cpp write.cpp draco_out.cpp meshopt_out.cpp cook.cpp report.cpp util.cpp sample.cpp)
add_library(ppom::cooker ALIAS ppom_cooker)
target_include_directories(ppom_cooker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppom_cooker
  PUBLIC ppom::gltf ppom::format ppom::core ppom::sample_scenes ppom::cli glm::glm nlohmann_json::nlohmann_json
         Threads::Threads
  PRIVATE OpenImageIO::OpenImageIO meshoptimizer::meshoptimizer ppom_warnings)

add_executable(ppom-cook main.cpp)
target_link_libraries(ppom-cook PRIVATE ppom_cooker CLI11::CLI11 ppom_warnings)
# Exported as ppom::cook: PpomCook.cmake's ppom_cook() runs the imported executable in consumers.
set_target_properties(ppom-cook PROPERTIES EXPORT_NAME cook)
install(TARGETS ppom-cook EXPORT ppomTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
