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
  # --warn NoTests: a CTest test whose filter matches no test case fails instead of passing.
  catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests
                       PROPERTIES TIMEOUT 300)
endforeach()

# skinning.hpp picks its kernel at compile time: test_skinning (default flags) runs the SSE2
# kernel on x86-64; the same tests run again on the 8-lane AVX2+FMA kernel, on the scalar
# kernel (-DDUALQ_SKINNING_SCALAR) and, when the build machine has AVX-512 (checked here, and
# reported), on the 16-lane AVX-512 kernel. On a CPU without AVX2 the avx2 binary fails.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx512f -mavx512vl -mavx512dq")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") && __builtin_cpu_supports(\"avx512vl\") && __builtin_cpu_supports(\"avx512dq\") ? 0 : 1; }"
                        DUALQ_BUILD_MACHINE_HAS_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
  set(skinning_variants avx2 scalar)
  if(DUALQ_BUILD_MACHINE_HAS_AVX512)
    list(APPEND skinning_variants avx512)
  else()
    message(STATUS "test_skinning_avx512 not built: the build machine has no AVX-512 (the AVX-512 kernel is untested here)")
  endif()
  foreach(variant IN LISTS skinning_variants)
    set(name test_skinning_${variant})
    add_executable(${name} test_skinning.cpp $<TARGET_OBJECTS:dualq_catch_main>)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE dualq::dualq dualq_warnings Catch2::Catch2 glm::glm)
    catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 300)
  endforeach()
  target_compile_options(test_skinning_avx2 PRIVATE -mavx2 -mfma)
  if(DUALQ_BUILD_MACHINE_HAS_AVX512)
    target_compile_options(test_skinning_avx512 PRIVATE -mavx2 -mfma -mavx512f -mavx512vl -mavx512dq)
  endif()
  target_compile_definitions(test_skinning_scalar PRIVATE DUALQ_SKINNING_SCALAR)
endif()

# Headers whose vector paths depend on AVX get an _avx2 build of their tests (on a CPU without
# AVX2 these fail):
# - convert.hpp's is_rigid takes its vector path for double only with AVX (float: always, with
#   GCC and Clang);
# - batch.hpp processes its lanes in chunks one register wide, 16 bytes with the default flags
#   and 32 with AVX, and transform_points moves 4 or 8 float points per step accordingly.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(file IN ITEMS convert batch)
    set(name test_${file}_avx2)
    add_executable(${name} test_${file}.cpp $<TARGET_OBJECTS:dualq_catch_main>)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE dualq::dualq dualq_warnings Catch2::Catch2 glm::glm)
    target_compile_options(${name} PRIVATE -mavx2 -mfma)
    catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# dual_quaternion.hpp's product and renormalization, and interpolation.hpp's blend, run in vector
# registers for float with SSE2 and for double with AVX: test_dual_quaternion and
# test_interpolation (default flags) cover the float vector and the double scalar code; their
# _avx2 builds both vector paths; their _scalar builds (-DDUALQ_PRODUCT_SCALAR) both scalar ones.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(file IN ITEMS dual_quaternion interpolation)
    foreach(variant IN ITEMS avx2 scalar)
      set(name test_${file}_${variant})
      add_executable(${name} test_${file}.cpp $<TARGET_OBJECTS:dualq_catch_main>)
      target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(${name} PRIVATE dualq::dualq dualq_warnings Catch2::Catch2 glm::glm)
      catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 300)
    endforeach()
    target_compile_options(test_${file}_avx2 PRIVATE -mavx2 -mfma)
    target_compile_definitions(test_${file}_scalar PRIVATE DUALQ_PRODUCT_SCALAR)
  endforeach()
endif()

# The headers compile and run with exceptions disabled (README "Errors": nothing throws).
add_executable(no_exceptions support/no_exceptions.cpp)
target_compile_options(no_exceptions PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(no_exceptions PRIVATE dualq::dualq dualq_warnings)
add_test(NAME no_exceptions COMMAND no_exceptions)

# The whole library under other standards and flags: each builds tests/support/all_headers.cpp
# and runs it (-std=c++17 and -std=c++20, -O0 and -O2 -ffast-math, no exceptions).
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
          ${PROJECT_BINARY_DIR}/consumer-add-subdirectory ${PROJECT_BINARY_DIR}/consumer-fetch-content)
set_tests_properties(package_clean PROPERTIES FIXTURES_SETUP dualq_consumers_clean)
set_tests_properties(package_add_subdirectory PROPERTIES FIXTURES_REQUIRED dualq_consumers_clean)

# More packaging: FetchContent, pkg-config, Meson (subproject and pkg-config) and Conan 2, each
# building and running tests/consumer/main.cpp; and the one version number seen by all of them.
# Every test is labelled "packaging"; the Conan ones also "conan". Their tools are required:
# a missing one is a configure error (scripts/install-dependencies installs them).
if(CMAKE_VERSION VERSION_LESS 3.19)
  message(FATAL_ERROR "The packaging tests need CMake 3.19 or later (tests/packaging/check_version.cmake reads JSON)")
endif()
find_program(DUALQ_GIT git REQUIRED)
find_program(DUALQ_MESON meson REQUIRED)
find_program(DUALQ_PKG_CONFIG pkg-config REQUIRED)
find_program(DUALQ_SH sh REQUIRED)
set(DUALQ_PACKAGING ${CMAKE_CURRENT_SOURCE_DIR}/packaging)
set(DUALQ_SNAPSHOT ${PROJECT_BINARY_DIR}/package-snapshot)
set(DUALQ_MESON_PREFIX ${PROJECT_BINARY_DIR}/meson-install)
# A git repository in the build tree holding the checkout's files as they are on disk (with
# uncommitted edits), one commit tagged v<version>: what FetchContent, the Meson wrap and Conan
# fetch, offline (tests/packaging/snapshot.sh).
add_test(NAME package_snapshot
  COMMAND ${DUALQ_SH} ${DUALQ_PACKAGING}/snapshot.sh ${PROJECT_SOURCE_DIR} ${DUALQ_SNAPSHOT}
          ${PROJECT_VERSION})
set_tests_properties(package_snapshot PROPERTIES FIXTURES_SETUP dualq_snapshot)
add_test(NAME package_fetch_content
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer/fetch_content
          ${PROJECT_BINARY_DIR}/consumer-fetch-content
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DDUALQ_GIT_REPOSITORY=file://${DUALQ_SNAPSHOT}
                          -DDUALQ_GIT_TAG=v${PROJECT_VERSION}
                          -DDUALQ_EXPECTED_VERSION=${PROJECT_VERSION}
                          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          --test-command consumer)
set_tests_properties(package_fetch_content PROPERTIES
                     FIXTURES_REQUIRED "dualq_snapshot;dualq_consumers_clean")
# pkg-config from a plain compiler command line, against CMake's and Meson's installed prefix.
add_test(NAME package_pkg_config:cmake
  COMMAND ${DUALQ_SH} ${CMAKE_CURRENT_SOURCE_DIR}/consumer/pkg_config/build.sh
          ${DUALQ_CONSUMER_PREFIX} ${PROJECT_BINARY_DIR}/consumer-pkg-config-cmake
          ${CMAKE_CXX_COMPILER} ${PROJECT_VERSION})
set_tests_properties(package_pkg_config:cmake PROPERTIES FIXTURES_REQUIRED dualq_installed)
# meson install of dualq itself: exactly the files under include/dualq (include/meson.build
# lists them by hand; this test keeps the list from drifting).
add_test(NAME package_meson_install
  COMMAND ${DUALQ_SH} ${DUALQ_PACKAGING}/meson_install.sh ${DUALQ_MESON} ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR}/meson-build ${DUALQ_MESON_PREFIX})
set_tests_properties(package_meson_install PROPERTIES FIXTURES_SETUP dualq_meson_installed)
add_test(NAME package_pkg_config:meson
  COMMAND ${DUALQ_SH} ${CMAKE_CURRENT_SOURCE_DIR}/consumer/pkg_config/build.sh
          ${DUALQ_MESON_PREFIX} ${PROJECT_BINARY_DIR}/consumer-pkg-config-meson
          ${CMAKE_CXX_COMPILER} ${PROJECT_VERSION})
set_tests_properties(package_pkg_config:meson PROPERTIES FIXTURES_REQUIRED dualq_meson_installed)
# A Meson project doing dependency('dualq'): as a subproject (a wrap cloning the snapshot), and
# through the dualq.pc that CMake installed.
add_test(NAME package_meson_subproject
  COMMAND ${DUALQ_SH} ${CMAKE_CURRENT_SOURCE_DIR}/consumer/meson/build.sh subproject
          ${DUALQ_SNAPSHOT} ${PROJECT_BINARY_DIR}/consumer-meson-subproject
          ${CMAKE_CXX_COMPILER} ${PROJECT_VERSION})
set_tests_properties(package_meson_subproject PROPERTIES FIXTURES_REQUIRED dualq_snapshot)
add_test(NAME package_meson_pkg_config
  COMMAND ${DUALQ_SH} ${CMAKE_CURRENT_SOURCE_DIR}/consumer/meson/build.sh pkg-config
          ${DUALQ_CONSUMER_PREFIX} ${PROJECT_BINARY_DIR}/consumer-meson-pkg-config
          ${CMAKE_CXX_COMPILER} ${PROJECT_VERSION})
set_tests_properties(package_meson_pkg_config PROPERTIES FIXTURES_REQUIRED dualq_installed)
# Conan 2 (ON in the dev preset only: it pip-installs Conan from PyPI once into the build tree,
# then `conan create` runs offline with its CONAN_HOME in the build tree).
option(DUALQ_TEST_CONAN "Test the Conan 2 recipe (pip-installs conan into the build tree)" OFF)
set(DUALQ_CONAN_PIN 2.34.0)
set(DUALQ_CONAN_VENV ${PROJECT_BINARY_DIR}/conan-venv)
set(DUALQ_VERSION_CONAN_ARGS)
if(DUALQ_TEST_CONAN)
  find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter)
  add_test(NAME package_conan_venv
    COMMAND ${DUALQ_SH} ${DUALQ_PACKAGING}/conan.sh venv ${Python3_EXECUTABLE} ${DUALQ_CONAN_VENV}
            ${DUALQ_CONAN_PIN})
  set_tests_properties(package_conan_venv PROPERTIES FIXTURES_SETUP dualq_conan LABELS "packaging;conan"
                       TIMEOUT 600)
  add_test(NAME package_conan
    COMMAND ${DUALQ_SH} ${DUALQ_PACKAGING}/conan.sh create ${DUALQ_CONAN_VENV}
            ${PROJECT_BINARY_DIR}/conan-home ${DUALQ_SNAPSHOT} ${CMAKE_CXX_COMPILER} ${PROJECT_VERSION})
  set_tests_properties(package_conan PROPERTIES FIXTURES_REQUIRED "dualq_conan;dualq_snapshot"
                       LABELS "packaging;conan")
  set(DUALQ_VERSION_CONAN_ARGS -DCONAN=${DUALQ_CONAN_VENV}/bin/conan
      -DCONAN_HOME=${PROJECT_BINARY_DIR}/conan-home-inspect -DSNAPSHOT=${DUALQ_SNAPSHOT})
endif()
add_test(NAME package_version
  COMMAND ${CMAKE_COMMAND} -DEXPECTED=${PROJECT_VERSION} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DCMAKE_PREFIX=${DUALQ_CONSUMER_PREFIX} -DMESON_BUILD=${PROJECT_BINARY_DIR}/meson-build
          -DMESON_PREFIX=${DUALQ_MESON_PREFIX} -DMESON=${DUALQ_MESON} -DPKG_CONFIG=${DUALQ_PKG_CONFIG}
          ${DUALQ_VERSION_CONAN_ARGS} -P ${DUALQ_PACKAGING}/check_version.cmake)
set(DUALQ_VERSION_FIXTURES dualq_installed dualq_meson_installed)
if(DUALQ_TEST_CONAN)
  list(APPEND DUALQ_VERSION_FIXTURES dualq_conan dualq_snapshot)
endif()
set_tests_properties(package_version PROPERTIES FIXTURES_REQUIRED "${DUALQ_VERSION_FIXTURES}")
set_tests_properties(package_install package_find_package package_add_subdirectory package_clean
  package_snapshot package_fetch_content package_pkg_config:cmake package_pkg_config:meson
  package_meson_install package_meson_subproject package_meson_pkg_config package_version
  PROPERTIES LABELS packaging)

# Fuzzers (clang only, -DDUALQ_BUILD_FUZZERS=ON): tests/fuzz/CMakeLists.txt defines the option,
# the fuzz_* targets and one CTest test each, labelled "fuzz".
add_subdirectory(fuzz)

# The drift report program (10⁶ steps): prints the tables of docs/reliability.md and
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

# The repository stands on its own: no tracked file may name a path outside it or the planning
# documents it was written from (the patterns are in the script). Needs git; fails without it.
find_package(Git QUIET)
add_test(NAME repository_self_contained
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_self_contained.cmake)

# The GLSL companion: glslangValidator and llvmpipe tests (tests/glsl/CMakeLists.txt).
add_subdirectory(glsl)

# [[nodiscard]] is on the pure functions: dropping the results of normalize(q) and
# try_normalize(q) does not compile under -Werror=unused-result, and the same source using them
# does (tests/compile_fail/check_nodiscard.cmake; the compiler of this build).
add_test(NAME nodiscard_normalize
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/nodiscard_normalize.cpp
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/nodiscard_normalize
          -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/check_nodiscard.cmake)
