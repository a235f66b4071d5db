include(GoogleTest)

add_executable(ppom_cooker_tests test_maxmip.cpp test_bounds.cpp test_shell.cpp test_cook.cpp)
target_link_libraries(ppom_cooker_tests PRIVATE ppom::cooker ppom::sample_scenes draco::draco OpenImageIO::OpenImageIO OpenMeshCore
  GTest::gtest_main ppom_warnings)
gtest_discover_tests(ppom_cooker_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cooker)

add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:ppom-cook> ${PROJECT_SOURCE_DIR})
add_test(NAME gltf_validator COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/validate_outputs.sh $<TARGET_FILE:ppom-cook> ${PROJECT_SOURCE_DIR})
# Issue 12's classes of valid glTF the cooker once refused or cooked into invalid files, built by
# tests/cli/asset_cases.py, cooked three ways and validated against their inputs.
add_test(NAME asset_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/asset_cases_test.py $<TARGET_FILE:ppom-cook>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(cli gltf_validator asset_cases PROPERTIES LABELS cooker)
# --version of every tool: the project version and the format version.
set(_ppom_tools ppom-cook ppom-render ppom-reference ppom-compare ppom-bake ppom-validate)
if(TARGET ppom-viewer)
  list(APPEND _ppom_tools ppom-viewer)
endif()
set(_ppom_tool_files "")
foreach(_tool IN LISTS _ppom_tools)
  list(APPEND _ppom_tool_files $<TARGET_FILE:${_tool}>)
endforeach()
add_test(NAME tool_versions COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/version_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION}
         ${_ppom_tool_files})
set_tests_properties(tool_versions PROPERTIES LABELS cooker)
add_test(NAME cook_pipeline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/pipeline_test.sh $<TARGET_FILE:ppom-cook> ${PROJECT_SOURCE_DIR})
set_tests_properties(cook_pipeline PROPERTIES LABELS cooker)

# Rendering through the OpenGL backend on llvmpipe (EGL surfaceless): needs no display.
add_executable(ppom_render_tests test_render.cpp test_core_gpu_agreement.cpp test_shader_pack.cpp test_walk.cpp test_material.cpp test_watertight.cpp)
# The CPU tracer (cpu_trace.h) fills the frame block as the renderer does: runtime/src/frame_block.h.
target_include_directories(ppom_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(ppom_render_tests PRIVATE ppom::gl ppom::cooker ppom_offscreen PkgConfig::EPOXY GTest::gtest_main ppom_warnings)
gtest_discover_tests(ppom_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# The Vulkan backend on lavapipe against the GL backend (validation layer on in every test).
if(PPOM_HAVE_VULKAN)
  add_executable(ppom_vulkan_tests test_vulkan.cpp)
  target_include_directories(ppom_vulkan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ppom_vulkan_tests PRIVATE ppom::gl ppom::vk ppom::cooker ppom_offscreen GTest::gtest_main ppom_warnings)
  target_compile_definitions(ppom_vulkan_tests PRIVATE PPOM_HAVE_VULKAN=1)
  gtest_discover_tests(ppom_vulkan_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS vulkan)
  target_link_libraries(ppom_render_tests PRIVATE ppom::vk)
  target_compile_definitions(ppom_render_tests PRIVATE PPOM_HAVE_VULKAN=1)
endif()

if(PPOM_HAVE_VULKAN)
  add_test(NAME vulkan_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/vulkan_cli_test.sh $<TARGET_FILE_DIR:ppom-render>)
  set_tests_properties(vulkan_cli PROPERTIES LABELS vulkan SKIP_RETURN_CODE 77)
endif()
# Every SPIR-V module against the binding table, and the check failing on a colliding binding.
add_test(NAME shaders_binding_table COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shaders/binding_check_test.sh ${PROJECT_SOURCE_DIR}
         ${PPOM_SPIRV_DIR})
set_tests_properties(shaders_binding_table PROPERTIES LABELS shaders)

# gltfpack (plain, -c, -cc, -noq) -> ppom-cook (plain, --draco) -> glTF-Transform (copy, dedup) -> validate, render.
add_test(NAME pipeline_matrix COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/pipeline_matrix_test.sh $<TARGET_FILE_DIR:ppom-cook> ${PROJECT_SOURCE_DIR})
# Label "pipeline", not "cooker": they render (ppom-render), and LeakSanitizer reports the GL stack's
# unloaded-module allocations there (scripts/test.sh runs them in its no-leak-check group).
set_tests_properties(pipeline_matrix PROPERTIES LABELS pipeline TIMEOUT 600)

# ppom-gltf-transform (web/): glTF-Transform round trips of the cooked sample, the passes matrix, npm pack.
add_test(NAME gltf_transform_extension COMMAND bash ${PROJECT_SOURCE_DIR}/web/ppom-gltf-transform/test/run.sh
         $<TARGET_FILE_DIR:ppom-cook>)
set_tests_properties(gltf_transform_extension PROPERTIES LABELS pipeline TIMEOUT 300)

# ppom-three (web/): the three.js plugin in headless Chromium (SwiftShader WebGL2) against ppom-render
# and ppom-reference, the packed tarball, damaged files; the ES shaders checked by glslang.
add_test(NAME web.ppom_three COMMAND ${PROJECT_SOURCE_DIR}/web/ppom-three/test/run.sh $<TARGET_FILE_DIR:ppom-render>)
set_tests_properties(web.ppom_three PROPERTIES LABELS web SKIP_RETURN_CODE 77 TIMEOUT 400)

# The viewer under Xvfb: a few frames, a screenshot, a missing file (skipped without xvfb-run).
if(TARGET ppom-viewer)
  add_test(NAME viewer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_test.sh $<TARGET_FILE:ppom-viewer>
           $<TARGET_FILE:ppom-cook>)
  set_tests_properties(viewer PROPERTIES LABELS viewer TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()

# Shader pack: every GLSL and HLSL entry compiles with glslang; the HLSL ones cross-compile to
# GLSL with the same interface; both versions render identically through OSMesa.
add_test(NAME shaders_compile COMMAND bash ${PROJECT_SOURCE_DIR}/tests/shaders/compile_shaders.sh ${PROJECT_SOURCE_DIR})
add_test(NAME shaders_gl_equivalence COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/shaders/gl_equivalence.py ${PROJECT_SOURCE_DIR})
set_tests_properties(shaders_compile shaders_gl_equivalence PROPERTIES LABELS shaders)
set_tests_properties(shaders_gl_equivalence PROPERTIES SKIP_RETURN_CODE 77)

# A camera inside the prism shell through the command-line tools: ppom-render (GLSL and HLSL)
# against ppom-reference, judged by ppom-compare (issue 5's hard cases end to end).
if(TARGET ppom-render AND TARGET ppom-reference AND TARGET ppom-compare)
  add_test(NAME camera_inside_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/camera_inside_test.sh $<TARGET_FILE_DIR:ppom-render>)
  set_tests_properties(camera_inside_cli PROPERTIES LABELS accuracy)
  add_test(NAME hard_cases_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/hard_cases_test.sh $<TARGET_FILE_DIR:ppom-render>)
  set_tests_properties(hard_cases_cli PROPERTIES LABELS accuracy)
  # Issue 12 part 3: a UV sphere with collapsed pole quads renders without holes at the poles.
  add_test(NAME pole_render_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/pole_render_test.sh $<TARGET_FILE_DIR:ppom-render>)
  set_tests_properties(pole_render_cli PROPERTIES LABELS accuracy)
  # Issue 21: both poles of UV spheres with exact and 1e-16 poles, the seam next to the pole closed.
  add_test(NAME pole_seam_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/pole_seam_test.sh $<TARGET_FILE_DIR:ppom-render>)
  set_tests_properties(pole_seam_cli PROPERTIES LABELS accuracy)
  add_test(NAME open_edge_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/open_edge_test.sh $<TARGET_FILE_DIR:ppom-render>)
  set_tests_properties(open_edge_cli PROPERTIES LABELS accuracy)
endif()

add_executable(ppom_runtime_tests test_runtime.cpp)
target_link_libraries(ppom_runtime_tests PRIVATE ppom::runtime ppom::cooker OpenImageIO::OpenImageIO GTest::gtest_main ppom_warnings)
gtest_discover_tests(ppom_runtime_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runtime)
add_test(NAME find_package_consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/consumer_test.sh ${PROJECT_BINARY_DIR}
  ${PROJECT_SOURCE_DIR} $<TARGET_FILE:ppom-cook> ${PROJECT_VERSION})
set_tests_properties(find_package_consumer PROPERTIES LABELS runtime)
add_test(NAME ppom_validate_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/validate_test.sh $<TARGET_FILE:ppom-cook>
  $<TARGET_FILE:ppom-validate>)
set_tests_properties(ppom_validate_cli PROPERTIES LABELS runtime)

# Accuracy against the ground truth (micro-tessellated displaced surface).
add_executable(ppom_accuracy_tests test_accuracy.cpp)
target_include_directories(ppom_accuracy_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(ppom_accuracy_tests PRIVATE ppom::gl ppom::cooker ppom_offscreen ppom_micromesh ppom_compare
  GTest::gtest_main ppom_warnings)
if(PPOM_HAVE_VULKAN)  # the accuracy scenes on Vulkan too (render_util.h: test::Api)
  target_link_libraries(ppom_accuracy_tests PRIVATE ppom::vk)
  target_compile_definitions(ppom_accuracy_tests PRIVATE PPOM_HAVE_VULKAN=1)
endif()
gtest_discover_tests(ppom_accuracy_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS accuracy)

# Hostile input (tests/malformed/): regression tests for the bugs fuzzing and the sanitizer build
# found, and the malformed-input corpus run through the CLI (generated from the cooked sample).
add_executable(ppom_malformed_tests malformed/test_regressions.cpp)
target_include_directories(ppom_malformed_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppom_malformed_tests PRIVATE ppom::runtime ppom::cooker OpenImageIO::OpenImageIO GTest::gtest_main ppom_warnings)
gtest_discover_tests(ppom_malformed_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS malformed)
add_test(NAME malformed_corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/malformed/run_corpus.sh $<TARGET_FILE:ppom-cook>)
set_tests_properties(malformed_corpus PROPERTIES LABELS malformed TIMEOUT 900)

# Fuzz replay (fuzz/): every libFuzzer target built as a plain program (fuzz/replay_main.cpp) and
# run over its reproducers, the committed campaign corpus and the generated seeds: no randomness,
# so a fixed finding that comes back fails here. Random exploration stays in scripts/test.sh.
add_executable(ppom_fuzz_seeds ${PROJECT_SOURCE_DIR}/fuzz/make_seeds.cpp)
target_include_directories(ppom_fuzz_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppom_fuzz_seeds PRIVATE ppom::cooker ppom::sample_scenes GTest::gtest ppom_warnings)
set(fuzz_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz-seeds)
add_test(NAME fuzz_seeds COMMAND ${PROJECT_SOURCE_DIR}/fuzz/make-corpus.sh $<TARGET_FILE:ppom-cook>
  $<TARGET_FILE:ppom_fuzz_seeds> ${fuzz_seeds})
# A generator, not a check: run without leak checks under ASan, like ppom-cook in the corpus.
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS malformed ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
set(replay_libraries_gltf ppom::gltf)
set(replay_libraries_heightmap ppom::cooker OpenImageIO::OpenImageIO)
set(replay_libraries_cook ppom::cooker ppom::runtime)
set(replay_libraries_load ppom::runtime)
foreach(target gltf heightmap cook load)
  add_executable(replay_${target} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${target}.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_include_directories(replay_${target} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  target_link_libraries(replay_${target} PRIVATE ${replay_libraries_${target}} ppom_warnings)
  set(inputs ${fuzz_seeds}/${target})
  foreach(kind regressions corpus)
    if(EXISTS ${PROJECT_SOURCE_DIR}/fuzz/${kind}/${target})
      list(APPEND inputs ${PROJECT_SOURCE_DIR}/fuzz/${kind}/${target})
    endif()
  endforeach()
  add_test(NAME fuzz_replay_${target} COMMAND replay_${target} ${inputs})
  # OpenImageIO's PNG reader leaks on corrupt files (fuzz/run-fuzzers.sh): no leak checks where
  # height maps are decoded. Under ASan, one allocation over 1 GiB is a finding, as in replay_main.
  set(leaks 1)
  if(target STREQUAL heightmap OR target STREQUAL cook)
    set(leaks 0)
  endif()
  set_tests_properties(fuzz_replay_${target} PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS malformed TIMEOUT 900
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=${leaks}:max_allocation_size_mb=1024:allocator_may_return_null=0")
endforeach()

# External reference (tests/external/): the Khronos glTF Sample Viewer (npm @khronosgroup/gltf-viewer) in
# headless Chromium renders the baked sample; its coverage must match ppom-render's prism POM, and the
# cooked file must render there exactly like its input. Skipped (77) without chromium or the npm packages.
add_test(NAME external_reference COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/external/run_external.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE_DIR:ppom-cook>)
set_tests_properties(external_reference PROPERTIES LABELS external TIMEOUT 600 SKIP_RETURN_CODE 77)

# Numerical hard cases of the shared core against a double reference (tests/numerics/), built
# twice: with FMA contraction where the CPU has it, and with -ffp-contract=off.
include(${PROJECT_SOURCE_DIR}/tests/numerics/numerics.cmake)
foreach(_variant fma nofma)
  if(_variant STREQUAL "fma")
    set(_target ppom_numerics_tests)
  else()
    set(_target ppom_numerics_tests_nofma)
  endif()
  add_executable(${_target} numerics/test_numerics.cpp numerics/core_variant.cpp)
  ppom_numerics_flags(${_target} ${_variant})
  target_link_libraries(${_target} PRIVATE ppom_numerics_common GTest::gtest_main ppom_warnings)
  gtest_discover_tests(${_target} TEST_PREFIX "${_variant}." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS numerics)
endforeach()
