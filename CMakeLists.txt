cmake_minimum_required(VERSION 3.16)
# The one version number: VERSION (also read by meson.build and conanfile.py).
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/VERSION DUALQ_VERSION_FILE LIMIT_COUNT 1)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/VERSION)
project(dualq VERSION ${DUALQ_VERSION_FILE} LANGUAGES CXX
        DESCRIPTION "Header-only C++17 dual quaternions and their Clifford algebras (Goldman 2024)")

# Options default to ON only when dualq is the top-level project, so that a parent
# project doing add_subdirectory(dualq) builds nothing but the interface target.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(DUALQ_IS_TOP_LEVEL ON)
else()
  set(DUALQ_IS_TOP_LEVEL OFF)
endif()
option(DUALQ_BUILD_TESTS      "Build the Catch2 test suite"         ${DUALQ_IS_TOP_LEVEL})
option(DUALQ_BUILD_BENCHMARKS "Build the Google Benchmark suite"    ${DUALQ_IS_TOP_LEVEL})
option(DUALQ_BUILD_EXAMPLES   "Build the example programs"          ${DUALQ_IS_TOP_LEVEL})
option(DUALQ_WARNINGS_AS_ERRORS "Compile project targets with -Werror" ${DUALQ_IS_TOP_LEVEL})

include(GNUInstallDirs)

add_library(dualq INTERFACE)
add_library(dualq::dualq ALIAS dualq)
target_include_directories(dualq INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(dualq INTERFACE cxx_std_17)

# ---- install + export: find_package(dualq CONFIG REQUIRED) ------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS dualq EXPORT dualqTargets)
install(DIRECTORY include/dualq DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT dualqTargets NAMESPACE dualq::
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/dualq)
configure_package_config_file(cmake/dualqConfig.cmake.in
  ${PROJECT_BINARY_DIR}/dualqConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/dualq)
# Semantic versioning (CHANGELOG.md): before 1.0.0 a minor version may break the API, so
# find_package(dualq 0.1) accepts 0.1.x only; from 1.0.0 on, any 1.y.z.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(DUALQ_COMPATIBILITY SameMinorVersion)
else()
  set(DUALQ_COMPATIBILITY SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dualqConfigVersion.cmake
  COMPATIBILITY ${DUALQ_COMPATIBILITY} ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/dualqConfig.cmake ${PROJECT_BINARY_DIR}/dualqConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/dualq)

# ---- pkg-config: dualq.pc (cmake/dualq.pc.in, shared with meson.build) -----------------
# Header-only, so it goes to share/pkgconfig. The prefix is found relative to the .pc file
# itself, so `cmake --install <build> --prefix <anywhere>` gives a correct file.
if(IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}")
  set(DUALQ_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH DUALQ_PC_UP "/${CMAKE_INSTALL_DATADIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" DUALQ_PC_UP "${DUALQ_PC_UP}")
  set(DUALQ_PC_PREFIX "\${pcfiledir}/${DUALQ_PC_UP}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(DUALQ_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(DUALQ_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
set(DUALQ_PC_VERSION "${PROJECT_VERSION}")
configure_file(cmake/dualq.pc.in ${PROJECT_BINARY_DIR}/dualq.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/dualq.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

# ---- project-wide warning flags for our own targets -----------------------------------
add_library(dualq_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(dualq_warnings INTERFACE -Wall -Wextra -Wpedantic)
  if(DUALQ_WARNINGS_AS_ERRORS)
    target_compile_options(dualq_warnings INTERFACE -Werror)
  endif()
endif()

if(DUALQ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DUALQ_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DUALQ_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
