#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite (what CI runs): the normal build and
# its tests, then the same tests built with AddressSanitizer + UndefinedBehaviorSanitizer
# (build-asan), then every libFuzzer target for a bounded time (build-fuzz, clang).
# PPOM_TEST_SANITIZE=0 / PPOM_TEST_FUZZ=0 skip the extra stages; PPOM_FUZZ_SECONDS sets the time per
# fuzz target (default 30).
set -euo pipefail
cd "$(dirname "$0")/.."
# install-deps.sh installs lavapipe and the validation layer: here the Vulkan tests fail rather
# than skip when Vulkan cannot run.
export PPOM_REQUIRE_VULKAN=1
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure --parallel 2 --timeout 900

if [ "${PPOM_TEST_SANITIZE:-1}" != 0 ]; then
  start=$SECONDS
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release -DPPOM_SANITIZE=ON -DPPOM_BUILD_SAMPLES=OFF \
    -DPPOM_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan --parallel 2
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # With LeakSanitizer: the cooker, the runtime loader and the hostile-input tests (the corpus
  # turns leak checks off for ppom-cook itself, see tests/malformed/run_corpus.sh).
  ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build-asan --output-on-failure --parallel 2 --timeout 900 \
    -L '^(cooker|runtime|malformed)$' -E '^find_package_consumer$'
  # Everything else (render, external, and labels added later) without LeakSanitizer: OpenVDB,
  # loaded by an OpenImageIO plugin, never frees two 56-byte objects, and LeakSanitizer attributes
  # them to the unloaded plugin, so no suppression can name them. Memory errors and undefined
  # behaviour still abort these tests. Not run under the sanitizers, with the reason:
  #  - find_package_consumer installs build-asan and builds tests/consumer without -fsanitize, which
  #    cannot link the instrumented static libraries; it checks packaging, which the normal run does.
  #  - shaders: glslang, spirv-cross and OSMesa driven from Python; no ppom binary to instrument.
  #  - numerics: bit-level floating-point expectations for FMA and non-FMA code generation, which
  #    the instrumentation changes (one "wrong" of 8000 queries in fma prism_folded under ASan).
  #  - accuracy: two full-frame llvmpipe comparisons that take 38 s and 84 s under ASan; the
  #    render tests run the same renderer and loader under the sanitizers.
  #  - external: ~110 s of headless Chromium rendering the Khronos Sample Viewer; the ppom-cook and
  #    ppom-render runs it makes are covered by the cooker and render tests.
  ASAN_OPTIONS=detect_leaks=0 ctest --test-dir build-asan --output-on-failure --parallel 2 --timeout 900 \
    -LE '^(cooker|runtime|malformed|shaders|numerics|accuracy|external)$'
  echo "test.sh: sanitizer build and tests took $((SECONDS - start)) s"
fi

if [ "${PPOM_TEST_FUZZ:-1}" != 0 ]; then
  start=$SECONDS
  CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DPPOM_FUZZ=ON \
    -DPPOM_BUILD_TESTS=OFF -DPPOM_BUILD_SAMPLES=OFF -DPPOM_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-fuzz --parallel 2 --target fuzzers
  fuzz/make-corpus.sh build/bin/ppom-cook build/bin/ppom_fuzz_seeds build-fuzz/seeds >/dev/null
  # A randomised search: a finding is reported loudly with its reproducer, but does not fail the
  # run (it would fail CI at random); each finding becomes a fix and a file in fuzz/regressions,
  # which the fuzz_replay_* tests above replay on every run (they do fail CI).
  fuzz/run-fuzzers.sh build-fuzz/bin build-fuzz/seeds build-fuzz/fuzz-out "${PPOM_FUZZ_SECONDS:-30}" ||
    echo "test.sh: WARNING: a fuzz target found an input; reproducers in build-fuzz/fuzz-out/artifacts"
  echo "test.sh: fuzzing build and runs took $((SECONDS - start)) s"
fi
