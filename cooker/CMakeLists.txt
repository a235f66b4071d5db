# The cooker as a library of stages (tests link it) plus a thin CLI.
add_library(ppom_cooker STATIC
  heightmap.cpp bounds.cpp shell.cpp write.cpp draco_out.cpp cook.cpp report.cpp util.cpp sample.cpp)
add_library(ppom::cooker ALIAS ppom_cooker)
target_include_directories(ppom_cooker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppom_cooker
  PUBLIC ppom::gltf ppom::format ppom::core glm::glm nlohmann_json::nlohmann_json Threads::Threads
  PUBLIC ppom::sample_scenes PRIVATE OpenImageIO::OpenImageIO ppom_warnings)

add_executable(ppom-cook main.cpp)
target_link_libraries(ppom-cook PRIVATE ppom_cooker CLI11::CLI11 ppom_warnings)
install(TARGETS ppom-cook RUNTIME DESTINATION bin)
