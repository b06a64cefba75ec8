cmake_minimum_required(VERSION 3.16)
project(dualq_consumer_add_subdirectory LANGUAGES CXX)
add_subdirectory(${DUALQ_SOURCE_DIR} dualq)
# dualq is not top level here: its tests, benchmarks and examples must stay off.
if(DUALQ_BUILD_TESTS OR DUALQ_BUILD_BENCHMARKS OR DUALQ_BUILD_EXAMPLES)
  message(FATAL_ERROR "dualq options must default to OFF under add_subdirectory()")
endif()
add_executable(consumer ../main.cpp)
target_link_libraries(consumer PRIVATE dualq::dualq)
