# tests/support/check_self_contained.cmake -- the CTest test repository_self_contained.
#
#   cmake -DSOURCE_DIR=<repository> [-DGIT_EXECUTABLE=<git>] -P tests/support/check_self_contained.cmake
#
# Fails when a git-tracked file names a path outside the repository (an absolute workspace
# path, a sibling "shared" folder) or one of the planning documents the project was written
# from, instead of the book or a file of its own. The patterns are assembled from pieces below so
# that this script does not match itself. Without git, or outside a git checkout, the check
# cannot list the tracked files and fails instead of passing.

cmake_minimum_required(VERSION 3.25)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "repository_self_contained: pass -DSOURCE_DIR=<repository root>")
endif()
if(NOT GIT_EXECUTABLE)
  find_program(GIT_EXECUTABLE git)
endif()
if(NOT GIT_EXECUTABLE)
  message(FATAL_ERROR "repository_self_contained: git not found; cannot list the tracked files")
endif()

execute_process(
  COMMAND "${GIT_EXECUTABLE}" -c core.quotepath=off ls-files
  WORKING_DIRECTORY "${SOURCE_DIR}"
  RESULT_VARIABLE git_result
  OUTPUT_VARIABLE tracked
  ERROR_VARIABLE git_error)
if(NOT git_result EQUAL 0)
  message(FATAL_ERROR "repository_self_contained: 'git ls-files' failed in ${SOURCE_DIR} "
                      "(${git_result}): ${git_error}")
endif()
string(REPLACE "\n" ";" tracked "${tracked}")
list(REMOVE_ITEM tracked "")
list(LENGTH tracked file_count)
if(file_count EQUAL 0)
  message(FATAL_ERROR "repository_self_contained: 'git ls-files' listed no files in ${SOURCE_DIR}")
endif()

# The forbidden names, as regular expressions built from two halves each.
set(sl "/")
set(dot "\\.")
set(patterns
  "${sl}wo" "rk${sl}"                # an absolute path into the workspace
  "shared${sl}" "spec"               # the planning folder
  "${dot}${dot}${sl}" "shared"       # a relative path to the planning folder
  "math" "-spec"                     # the planning formula document
  "des" "ign${dot}md")               # the planning design document
set(regex "")
list(LENGTH patterns n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET patterns ${i} head)
  list(GET patterns ${j} tail)
  if(regex)
    string(APPEND regex "|")
  endif()
  string(APPEND regex "${head}${tail}")
endforeach()

set(offenders 0)
foreach(path IN LISTS tracked)
  if(NOT EXISTS "${SOURCE_DIR}/${path}" OR IS_DIRECTORY "${SOURCE_DIR}/${path}")
    continue()
  endif()
  file(STRINGS "${SOURCE_DIR}/${path}" hits REGEX "(${regex})" ENCODING UTF-8)
  if(hits)
    math(EXPR offenders "${offenders} + 1")
    list(LENGTH hits hit_count)
    list(GET hits 0 first)
    string(STRIP "${first}" first)
    if(first MATCHES "^(.......................................................................).")
      set(first "${CMAKE_MATCH_1}...")
    endif()
    message(STATUS "${path}: ${hit_count} line(s), e.g. ${first}")
  endif()
endforeach()

if(offenders GREATER 0)
  message(FATAL_ERROR "repository_self_contained: ${offenders} of ${file_count} tracked files "
                      "name a path outside the repository or a planning document (listed above); "
                      "cite the book or a file of the repository instead")
endif()
message(STATUS "repository_self_contained: ${file_count} tracked files, none names a path outside the repository")
