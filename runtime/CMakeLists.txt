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

# The backend-neutral layer: the frame block and buffers the CPU fills, the resources a backend
# uploads and the per-frame draw plan (ppom/render_plan.h). No graphics API.
add_library(ppom_render STATIC src/render_plan.cpp src/frame_block.cpp)
add_library(ppom::render ALIAS ppom_render)
target_link_libraries(ppom_render PUBLIC ppom_runtime ppom_core glm::glm PRIVATE $<BUILD_INTERFACE:ppom_warnings>)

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
# SPIR-V for Vulkan too: every variant from the GLSL and from the HLSL (straight to SPIR-V, as
# engines consume it), each checked by spirv-val (scripts/compile-spirv.sh); below, the whole set
# is checked against the binding table.
find_program(PPOM_SPIRV_VAL spirv-val REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(spirv_dir ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${spirv_dir}/glsl ${spirv_dir}/hlsl)
set(PPOM_SPIRV_MODULES "")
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
  add_custom_command(
    OUTPUT ${spirv_dir}/glsl/${name}.spv
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/compile-spirv.sh glsl ${PPOM_SHADER_DIR}/glsl/${program}.${stage} ${stage}
            ${spirv_dir}/glsl/${name}.spv ${defines}
    DEPENDS ${PPOM_SHADER_SOURCES} ${PROJECT_SOURCE_DIR}/scripts/compile-spirv.sh
    COMMENT "GLSL -> SPIR-V (Vulkan): ${program}.${stage} ${defines}"
    VERBATIM)
  add_custom_command(
    OUTPUT ${spirv_dir}/hlsl/${name}.spv
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/compile-spirv.sh hlsl ${PPOM_SHADER_DIR}/hlsl/${program}.${stage}.hlsl ${stage}
            ${spirv_dir}/hlsl/${name}.spv ${defines}
    DEPENDS ${PPOM_HLSL_SOURCES} ${PPOM_SHADER_SOURCES} ${PROJECT_SOURCE_DIR}/scripts/compile-spirv.sh
    COMMENT "HLSL -> SPIR-V (Vulkan): ${program}.${stage} ${defines}"
    VERBATIM)
  list(APPEND PPOM_SPIRV_MODULES ${spirv_dir}/glsl/${name}.spv ${spirv_dir}/hlsl/${name}.spv)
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
add_library(ppom_gl STATIC src/gl_renderer.cpp src/shader_sources.cpp ${embed})
add_library(ppom::gl ALIAS ppom_gl)
target_include_directories(ppom_gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
add_dependencies(ppom_gl ppom_glsl_check)
target_link_libraries(ppom_gl PUBLIC ppom_render PRIVATE PkgConfig::EPOXY glm::glm $<BUILD_INTERFACE:ppom_warnings>)

# The SPIR-V modules (made in the variant loop above) checked against the binding table
# (scripts/binding-table.py: a colliding or missing binding fails the build) and the table written
# as ppom_bindings.json. Built whether or not ppom::vk is: they are part of the installed shader pack.
set(binding_table ${CMAKE_CURRENT_BINARY_DIR}/ppom_bindings.json)
add_custom_command(
  OUTPUT ${binding_table}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/binding-table.py ${PPOM_SHADER_DIR}
          --backend-table ${CMAKE_CURRENT_SOURCE_DIR}/include/ppom/bindings.h --check ${PPOM_SPIRV_MODULES} --out ${binding_table}
  DEPENDS ${PPOM_SPIRV_MODULES} ${PROJECT_SOURCE_DIR}/scripts/binding-table.py ${CMAKE_CURRENT_SOURCE_DIR}/include/ppom/bindings.h
  COMMENT "Checking every SPIR-V module against the binding table"
  VERBATIM)
add_custom_target(ppom_spirv ALL DEPENDS ${binding_table})
set(PPOM_SPIRV_DIR ${spirv_dir} CACHE INTERNAL "SPIR-V modules of the shader pack")
install(DIRECTORY ${spirv_dir}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ppom/shaders/spirv)
install(FILES ${binding_table} DESTINATION ${CMAKE_INSTALL_DATADIR}/ppom/shaders)

# The Vulkan 1.2 backend, with the SPIR-V embedded. It needs the Vulkan headers to build and
# nothing to link: the loader is opened at run time (src/vk_loader.h).
find_package(Vulkan QUIET)
if(TARGET Vulkan::Headers)
  set(spirv_embed ${CMAKE_CURRENT_BINARY_DIR}/spirv_embed.cpp)
  add_custom_command(
    OUTPUT ${spirv_embed}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/embed-spirv.py ${spirv_embed} ${spirv_dir} ${PPOM_SPIRV_MODULES}
    DEPENDS ${PPOM_SPIRV_MODULES} ${binding_table} ${PROJECT_SOURCE_DIR}/scripts/embed-spirv.py
    COMMENT "Embedding the SPIR-V modules"
    VERBATIM)
  add_library(ppom_vk STATIC src/vk_renderer.cpp src/vk_context.cpp src/vk_loader.cpp ${spirv_embed})
  add_library(ppom::vk ALIAS ppom_vk)
  target_link_libraries(ppom_vk PUBLIC ppom_render ${CMAKE_DL_LIBS} PRIVATE $<BUILD_INTERFACE:Vulkan::Headers> $<BUILD_INTERFACE:ppom_warnings>)
  set_source_files_properties(${spirv_embed} PROPERTIES COMPILE_OPTIONS "-O0")  # large constant arrays only
  set_target_properties(ppom_vk PROPERTIES EXPORT_NAME vk)
  install(TARGETS ppom_vk EXPORT ppomVkTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT ppomVkTargets NAMESPACE ppom:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ppom)
  set(PPOM_HAVE_VULKAN ON CACHE INTERNAL "ppom::vk is built")
else()
  message(STATUS "ppom: no Vulkan headers (Debian: libvulkan-dev): ppom::vk and ppom-render --api vulkan left out")
  set(PPOM_HAVE_VULKAN OFF CACHE INTERNAL "ppom::vk is built")
endif()

# Two export sets: ppomTargets (runtime, format, core, cook; needs no OpenGL) and ppomGlTargets
# (ppom::gl, which links epoxy). ppomConfig.cmake loads the second only where epoxy is found, so
# an engine uses the loader without epoxy installed.
install(TARGETS ppom_format ppom_runtime ppom_render ppom_gltf EXPORT ppomTargets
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
set_target_properties(ppom_render PROPERTIES EXPORT_NAME render)
set_target_properties(ppom_format PROPERTIES EXPORT_NAME format)
set_target_properties(ppom_gltf PROPERTIES EXPORT_NAME gltf_internal)
