cmake_minimum_required(VERSION 3.16)
project(dualq_consumer_fetch_content LANGUAGES CXX)
# The README's FetchContent form; the test passes a local repository (file://) and its tag.
include(FetchContent)
FetchContent_Declare(dualq
  GIT_REPOSITORY ${DUALQ_GIT_REPOSITORY}
  GIT_TAG        ${DUALQ_GIT_TAG}
  GIT_SHALLOW    TRUE)
FetchContent_MakeAvailable(dualq)
# dualq is not top level here: its tests, benchmarks and examples must stay off.
if(DUALQ_BUILD_TESTS OR DUALQ_BUILD_BENCHMARKS OR DUALQ_BUILD_EXAMPLES)
  message(FATAL_ERROR "dualq options must default to OFF under FetchContent")
endif()
# The fetched tree is the tagged one (dualq_SOURCE_DIR is set by FetchContent_MakeAvailable).
file(STRINGS ${dualq_SOURCE_DIR}/VERSION fetched_version LIMIT_COUNT 1)
if(NOT fetched_version STREQUAL DUALQ_EXPECTED_VERSION)
  message(FATAL_ERROR "FetchContent gave dualq '${fetched_version}', expected '${DUALQ_EXPECTED_VERSION}'")
endif()
add_executable(consumer ../main.cpp)
target_link_libraries(consumer PRIVATE dualq::dualq)
