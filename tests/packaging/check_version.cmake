# The one version number (VERSION) as every way of consuming dualq reports it:
#   cmake -DEXPECTED=<PROJECT_VERSION> -DSOURCE_DIR=... -DCMAKE_PREFIX=<cmake --install prefix>
#         -DMESON_BUILD=<meson build dir> -DMESON_PREFIX=<meson install prefix>
#         -DMESON=<meson> -DPKG_CONFIG=<pkg-config> [-DCONAN=<conan> -DCONAN_HOME=<dir> -DSNAPSHOT=<snapshot dir>]
#         -P check_version.cmake
# Checks VERSION, CMake's installed dualqConfigVersion.cmake, the dualq.pc that CMake and that
# Meson install, Meson's project version, Conan's (when CONAN is given: the presets that run
# the Conan test), the README's "describes" line and the newest CHANGELOG.md entry.
function(check what actual)
  if(actual STREQUAL EXPECTED)
    message(STATUS "${what}: ${actual}")
  else()
    message(SEND_ERROR "${what}: '${actual}', expected '${EXPECTED}'")
  endif()
endfunction()
function(run_or_fail out)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} failed (${rc}): ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

file(STRINGS ${SOURCE_DIR}/VERSION version LIMIT_COUNT 1)
check("VERSION" "${version}")

cmake_policy(VERSION 3.16)

# find_package(dualq <request>) against the installed version file: compatible or not.
function(version_file_accepts request out_version out_compatible out_exact)
  set(PACKAGE_FIND_VERSION ${request})
  string(REPLACE "." ";" parts "${request}")
  list(GET parts 0 PACKAGE_FIND_VERSION_MAJOR)
  list(GET parts 1 PACKAGE_FIND_VERSION_MINOR)
  list(GET parts 2 PACKAGE_FIND_VERSION_PATCH)
  include(${CMAKE_PREFIX}/share/cmake/dualq/dualqConfigVersion.cmake)
  set(${out_version} "${PACKAGE_VERSION}" PARENT_SCOPE)
  set(${out_compatible} "${PACKAGE_VERSION_COMPATIBLE}" PARENT_SCOPE)
  set(${out_exact} "${PACKAGE_VERSION_EXACT}" PARENT_SCOPE)
endfunction()
version_file_accepts(${EXPECTED} config_version compatible exact)
check("CMake dualqConfigVersion.cmake" "${config_version}")
if(NOT compatible OR NOT exact)
  message(SEND_ERROR "dualqConfigVersion.cmake does not accept find_package(dualq ${EXPECTED} EXACT)")
endif()
# Semantic versioning (CHANGELOG.md): 0.y.z satisfies only requests for 0.y, x.y.z (x >= 1)
# requests for x. A request newer than the installed version is never satisfied, so the
# breaking change that the version file must reject is a request for the version before it.
string(REPLACE "." ";" parts "${EXPECTED}")
list(GET parts 0 major)
list(GET parts 1 minor)
if(major EQUAL 0)
  set(same "0.${minor}.0")
  math(EXPR previous "${minor} - 1")
  set(breaking "0.${previous}.0")
  math(EXPR next "${minor} + 1")
  set(newer "0.${next}.0")
else()
  set(same "${major}.0.0")
  math(EXPR previous "${major} - 1")
  set(breaking "${previous}.0.0")
  math(EXPR next "${major} + 1")
  set(newer "${next}.0.0")
endif()
version_file_accepts(${same} ignored compatible ignored)
if(NOT compatible)
  message(SEND_ERROR "dualqConfigVersion.cmake ${EXPECTED} rejects find_package(dualq ${same})")
endif()
set(semver_ok TRUE)
foreach(request ${newer} ${breaking})
  if(request MATCHES "-")  # 0.0.z has no earlier minor version
    continue()
  endif()
  version_file_accepts(${request} ignored compatible ignored)
  if(compatible)
    message(SEND_ERROR "dualqConfigVersion.cmake ${EXPECTED} accepts find_package(dualq ${request})")
    set(semver_ok FALSE)
  endif()
endforeach()
if(semver_ok)
  message(STATUS "CMake dualqConfigVersion.cmake: accepts ${same}, rejects ${breaking} and ${newer}")
endif()

unset(ENV{PKG_CONFIG_PATH})
foreach(kind CMAKE MESON)
  set(ENV{PKG_CONFIG_LIBDIR} ${${kind}_PREFIX}/share/pkgconfig)
  run_or_fail(pc_version ${PKG_CONFIG} --modversion dualq)
  string(TOLOWER ${kind} name)
  check("dualq.pc installed by ${name}" "${pc_version}")
endforeach()

run_or_fail(projectinfo ${MESON} introspect --projectinfo ${MESON_BUILD})
string(JSON meson_version GET "${projectinfo}" version)
check("meson project()" "${meson_version}")

if(CONAN)
  set(ENV{CONAN_HOME} ${CONAN_HOME})  # in the build tree: ~/.conan2 is never touched
  run_or_fail(inspect ${CONAN} inspect ${SNAPSHOT} --format=json)
  string(JSON conan_version GET "${inspect}" version)
  check("conanfile.py" "${conan_version}")
else()
  message(STATUS "conanfile.py: checked only where the Conan test runs (DUALQ_TEST_CONAN=ON, preset dev)")
endif()

file(STRINGS ${SOURCE_DIR}/README.md readme REGEX "This README describes dualq [0-9]" LIMIT_COUNT 1)
string(REGEX REPLACE ".*This README describes dualq ([0-9][0-9.]*[0-9]).*" "\\1" readme_version "${readme}")
check("README.md" "${readme_version}")

file(STRINGS ${SOURCE_DIR}/CHANGELOG.md changelog REGEX "^## \\[?[0-9]" LIMIT_COUNT 1)
string(REGEX REPLACE "^## \\[?([0-9][0-9.]*[0-9]).*" "\\1" changelog_version "${changelog}")
check("CHANGELOG.md newest entry" "${changelog_version}")
