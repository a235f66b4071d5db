# Internal glTF reading shared by the cooker and the runtime (not installed, not public API).
add_library(ppom_gltf STATIC asset.cpp accessors.cpp meshopt.cpp uri.cpp tinygltf_impl.cpp)
add_library(ppom::gltf ALIAS ppom_gltf)
target_include_directories(ppom_gltf PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(ppom_gltf PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE draco::draco meshoptimizer::meshoptimizer $<BUILD_INTERFACE:ppom_warnings>)
# Every file that includes tiny_gltf.h must see the same configuration.
target_compile_definitions(ppom_gltf PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
set_target_properties(ppom_gltf PROPERTIES POSITION_INDEPENDENT_CODE ON)
