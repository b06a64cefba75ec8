# libFuzzer targets: built only with clang and -DDUALQ_BUILD_FUZZERS=ON.
# Each target gets a CTest test that runs it for a bounded time from the seed corpus in
# corpus/<name>/ (read only; new inputs go to the build tree), 11 targets × 10 s ≤ 120 s.
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DDUALQ_BUILD_FUZZERS=ON
#   cmake --build build/fuzz && ctest --test-dir build/fuzz -R fuzz_
option(DUALQ_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
set(DUALQ_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs under CTest")
if(NOT DUALQ_BUILD_FUZZERS OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()

set(DUALQ_FUZZERS from_mat4 normalize log perspective screw pga skinning interpolation geometry batch clifford)
foreach(name IN LISTS DUALQ_FUZZERS)
  set(target fuzz_${name})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dualq::dualq dualq_warnings)
  # -UNDEBUG: the DUALQ_ASSERT preconditions stay active in every build type, so a fast path
  # asserting on an input the fuzzer considers valid is a crash (a finding).
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                         -fno-omit-frame-pointer -g -O1 -UNDEBUG)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${target}
           COMMAND ${target} -max_total_time=${DUALQ_FUZZ_SECONDS} -timeout=5 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${target}-
                   ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${target} PROPERTIES TIMEOUT 120 LABELS fuzz
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
