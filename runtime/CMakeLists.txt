include(GNUInstallDirs)

# The extension's format definitions (header-only).
add_library(ppom_format INTERFACE)
add_library(ppom::format ALIAS ppom_format)
target_include_directories(ppom_format INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# API-agnostic loader: cooked glTF -> CookedScene.
add_library(ppom_runtime STATIC src/load.cpp src/validate.cpp src/draw_lists.cpp src/material_images.cpp)
add_library(ppom::runtime ALIAS ppom_runtime)
target_include_directories(ppom_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ppom_runtime PUBLIC ppom_format PRIVATE ppom_gltf glm::glm $<BUILD_INTERFACE:ppom_warnings>)
# Material images: stb_image from Debian's libstb-dev, whose libstb holds the implementation
# (PLATFORM.md). Linked by name, so the installed package config needs no pkg-config target.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED stb)
target_include_directories(ppom_runtime SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(ppom_runtime PRIVATE ${STB_LIBRARIES})

# OpenGL 4.5 backend with the shader pack embedded.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET GLOBAL epoxy)
# Every variant of ppom_variants.txt: the GLSL compiled by glslang at build time (a shader error
# fails the build, naming its file and line), the HLSL cross-compiled to GLSL 450 (HLSL -> SPIR-V
# -> GLSL, scripts/hlsl-to-glsl.sh) and embedded beside the GLSL sources.
find_program(PPOM_GLSLANG glslangValidator REQUIRED)
find_program(PPOM_SPIRV_CROSS spirv-cross REQUIRED)
include(PpomShaderVariants)
ppom_shader_variants(variants)
set(hlsl_dir ${CMAKE_CURRENT_BINARY_DIR}/hlsl-glsl)
set(check_dir ${CMAKE_CURRENT_BINARY_DIR}/glsl-check)
file(MAKE_DIRECTORY ${hlsl_dir} ${check_dir})
set(PPOM_HLSL_GLSL "")
set(PPOM_GLSL_CHECKS "")
foreach(variant IN LISTS variants)
  string(REPLACE "|" ";" fields "${variant}")
  list(GET fields 0 program)
  list(GET fields 1 stage)
  list(GET fields 4 name)
  ppom_shader_variant_defines(defines "${variant}")
  add_custom_command(
    OUTPUT ${check_dir}/${name}.spv
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-glsl.sh ${PPOM_SHADER_DIR}/glsl/${program}.${stage} ${stage}
            ${check_dir}/${name}.spv ${defines}
    DEPENDS ${PPOM_SHADER_SOURCES} ${PROJECT_SOURCE_DIR}/scripts/check-glsl.sh
    COMMENT "GLSL: ${program}.${stage} ${defines}"
    VERBATIM)
  add_custom_command(
    OUTPUT ${hlsl_dir}/${name}.glsl
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/hlsl-to-glsl.sh ${PPOM_SHADER_DIR}/hlsl/${program}.${stage}.hlsl ${stage}
            ${hlsl_dir}/${name}.glsl ${defines}
    DEPENDS ${PPOM_HLSL_SOURCES} ${PPOM_SHADER_SOURCES} ${PROJECT_SOURCE_DIR}/scripts/hlsl-to-glsl.sh
    COMMENT "HLSL -> SPIR-V -> GLSL: ${program}.${stage} ${defines}"
    VERBATIM)
  list(APPEND PPOM_GLSL_CHECKS ${check_dir}/${name}.spv)
  list(APPEND PPOM_HLSL_GLSL ${hlsl_dir}/${name}.glsl)
endforeach()
add_custom_target(ppom_glsl_check ALL DEPENDS ${PPOM_GLSL_CHECKS})
set(embed ${CMAKE_CURRENT_BINARY_DIR}/shader_embed.cpp)
set(PPOM_EMBEDDED_SHADERS ${PPOM_SHADER_SOURCES} ${PPOM_HLSL_GLSL})
add_custom_command(
  OUTPUT ${embed}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embed} -DROOT=${PROJECT_SOURCE_DIR}/shaders "-DFILES=${PPOM_EMBEDDED_SHADERS}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${PPOM_EMBEDDED_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the shader pack"
  VERBATIM)
add_library(ppom_gl STATIC src/gl_renderer.cpp src/frame_block.cpp src/shader_sources.cpp ${embed})
add_library(ppom::gl ALIAS ppom_gl)
target_include_directories(ppom_gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ppom_gl PRIVATE $<BUILD_INTERFACE:ppom_core>)  # ppom_bindings.h, ppom_resources.h (the frame block)
add_dependencies(ppom_gl ppom_glsl_check)
target_link_libraries(ppom_gl PUBLIC ppom_runtime PRIVATE PkgConfig::EPOXY glm::glm $<BUILD_INTERFACE:ppom_warnings>)

# Two export sets: ppomTargets (runtime, format, core, cook; needs no OpenGL) and ppomGlTargets
# (ppom::gl, which links epoxy). ppomConfig.cmake loads the second only where epoxy is found, so
# an engine uses the loader without epoxy installed.
install(TARGETS ppom_format ppom_runtime ppom_gltf EXPORT ppomTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ppom_gl EXPORT ppomGlTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ppom DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ppomTargets NAMESPACE ppom:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ppom)
install(EXPORT ppomGlTargets NAMESPACE ppom:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ppom)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ppomConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ppomConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ppom)
# While the version is 0.x every minor release may break the API and the format: 0.1 satisfies
# find_package(ppom 0.1) only, not 0.0 (SameMajorVersion would accept any 0.y).
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ppomConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ppomConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ppomConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/PpomCook.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ppom)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/core ${PROJECT_SOURCE_DIR}/shaders/frame ${PROJECT_SOURCE_DIR}/shaders/glsl
  ${PROJECT_SOURCE_DIR}/shaders/hlsl DESTINATION ${CMAKE_INSTALL_DATADIR}/ppom/shaders OPTIONAL)
install(FILES ${PROJECT_SOURCE_DIR}/shaders/ppom_variants.txt DESTINATION ${CMAKE_INSTALL_DATADIR}/ppom/shaders)
# Installed names match the in-tree aliases: ppom::runtime, ppom::gl, ppom::format (ppom::core is
# named in shaders/, ppom::cook in cooker/).
set_target_properties(ppom_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(ppom_gl PROPERTIES EXPORT_NAME gl)
set_target_properties(ppom_format PROPERTIES EXPORT_NAME format)
set_target_properties(ppom_gltf PROPERTIES EXPORT_NAME gltf_internal)
