# Sanitizer and fuzzing flags, applied to every target defined after this file is included.
#
# PPOM_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer (gcc or clang); any undefined
#   behaviour aborts the process (-fno-sanitize-recover) so a test cannot pass over it.
# PPOM_FUZZ=ON: clang only. Every target gets coverage instrumentation for libFuzzer
#   (-fsanitize=fuzzer-no-link) plus ASan + UBSan; the targets in fuzz/ link -fsanitize=fuzzer.
if(PPOM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PPOM_FUZZ=ON needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(PPOM_SANITIZE ON CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(PPOM_SANITIZE)
  set(ppom_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${ppom_sanitize_flags} -g1)  # line tables for the reports
  add_link_options(${ppom_sanitize_flags})
endif()
