# One executable per test file: tests/test_<header>.cpp -> target test_<header>.
# New test files are picked up automatically (CONFIGURE_DEPENDS), so adding a header's
# tests never needs an edit here.
find_package(Catch2 2 REQUIRED)
find_package(glm REQUIRED)
include(Catch)

# Catch2's main() compiled once for all test executables.
add_library(dualq_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(dualq_catch_main PUBLIC Catch2::Catch2)

file(GLOB DUALQ_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS DUALQ_TEST_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} $<TARGET_OBJECTS:dualq_catch_main>)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE dualq::dualq dualq_warnings Catch2::Catch2 glm::glm)
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 300)
endforeach()

# skinning.hpp picks its kernel at compile time: test_skinning (default flags) runs the SSE2
# kernel on x86-64; the same tests run again on the 8-lane AVX2+FMA kernel and on the scalar
# kernel (-DDUALQ_SKINNING_SCALAR). On a CPU without AVX2 the avx2 binary fails (never skips).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(variant avx2 scalar)
    set(name test_skinning_${variant})
    add_executable(${name} test_skinning.cpp $<TARGET_OBJECTS:dualq_catch_main>)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE dualq::dualq dualq_warnings Catch2::Catch2 glm::glm)
    catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 300)
  endforeach()
  target_compile_options(test_skinning_avx2 PRIVATE -mavx2 -mfma)
  target_compile_definitions(test_skinning_scalar PRIVATE DUALQ_SKINNING_SCALAR)
endif()

# The headers compile and run with exceptions disabled (design.md error policy).
add_executable(no_exceptions support/no_exceptions.cpp)
target_compile_options(no_exceptions PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(no_exceptions PRIVATE dualq::dualq dualq_warnings)
add_test(NAME no_exceptions COMMAND no_exceptions)

# The whole library under other standards and flags: each builds tests/support/all_headers.cpp
# and runs it (design.md: -std=c++17 and -std=c++20, -O0 and -O2 -ffast-math, no exceptions).
function(dualq_flag_variant name standard)
  add_executable(${name} support/all_headers.cpp)
  set_target_properties(${name} PROPERTIES CXX_STANDARD ${standard} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(${name} PRIVATE ${ARGN})
  target_link_libraries(${name} PRIVATE dualq::dualq dualq_warnings glm::glm)
  add_test(NAME build_variant:${name} COMMAND ${name})
endfunction()
dualq_flag_variant(all_headers_cxx17 17)
dualq_flag_variant(all_headers_cxx20 20)
dualq_flag_variant(all_headers_O0 17 -O0)
dualq_flag_variant(all_headers_fast_math 17 -O2 -ffast-math)
dualq_flag_variant(all_headers_no_exceptions 17 -fno-exceptions -fno-rtti)

# Packaging: install into the build tree, then configure and build a tiny consumer
# with find_package(dualq CONFIG REQUIRED), and another with add_subdirectory().
set(DUALQ_CONSUMER_PREFIX ${PROJECT_BINARY_DIR}/consumer-install)
add_test(NAME package_install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${DUALQ_CONSUMER_PREFIX})
add_test(NAME package_find_package
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer/find_package
          ${PROJECT_BINARY_DIR}/consumer-find-package
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DCMAKE_PREFIX_PATH=${DUALQ_CONSUMER_PREFIX}
                          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          --test-command consumer)
set_tests_properties(package_find_package PROPERTIES DEPENDS package_install
                     FIXTURES_REQUIRED "dualq_installed;dualq_consumers_clean")
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP dualq_installed)
add_test(NAME package_add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer/add_subdirectory
          ${PROJECT_BINARY_DIR}/consumer-add-subdirectory
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DDUALQ_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          --test-command consumer)
# Each run configures the consumers from scratch: a cache left by an earlier configuration
# (another compiler path) would otherwise make ctest --build-and-test fail.
add_test(NAME package_clean
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${PROJECT_BINARY_DIR}/consumer-find-package
          ${PROJECT_BINARY_DIR}/consumer-add-subdirectory)
set_tests_properties(package_clean PROPERTIES FIXTURES_SETUP dualq_consumers_clean)
set_tests_properties(package_add_subdirectory PROPERTIES FIXTURES_REQUIRED dualq_consumers_clean)

# Fuzzers (clang only, -DDUALQ_BUILD_FUZZERS=ON): tests/fuzz/CMakeLists.txt defines the option,
# the fuzz_* targets and one CTest test each, labelled "fuzz" (issue 9).
add_subdirectory(fuzz)

# The drift report program (10⁶ steps, issue 9): prints the tables of docs/reliability.md and
# rewrites docs/images/drift.svg. Not a test; run it by hand:
#   cmake --build <dir> --target drift_report && <dir>/tests/drift_report 1000000 docs/images/drift.svg
add_executable(drift_report support/drift_report.cpp)
target_include_directories(drift_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drift_report PRIVATE dualq::dualq dualq_warnings glm::glm)

# The real-character tests (test_character.cpp) load Debian's assimp-testmodels with assimp,
# through the example's loader (examples/character/asset.hpp). assimp is required: a missing
# loader must be a configure error, never a silently skipped test (scripts/install-dependencies
# installs libassimp-dev and assimp-testmodels).
find_package(assimp REQUIRED)
if(NOT EXISTS /usr/share/assimp/models/X/BCN_Epileptic.X)
  message(FATAL_ERROR "test_character needs Debian's assimp-testmodels (/usr/share/assimp/models); run scripts/install-dependencies")
endif()
target_link_libraries(test_character PRIVATE assimp::assimp)
