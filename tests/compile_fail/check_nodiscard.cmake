# tests/compile_fail/check_nodiscard.cmake — the CTest test nodiscard_normalize.
#
#   cmake -DCXX=<compiler> -DINCLUDE_DIR=<repository>/include -DSOURCE=<...>/nodiscard_normalize.cpp
#         -DWORK_DIR=<scratch directory> -P tests/compile_fail/check_nodiscard.cmake
#
# Proves that [[nodiscard]] is on normalize and try_normalize: the source compiled with its
# results used (-DDUALQ_USE_RESULT) must succeed — so a failure below cannot come from a missing
# include or a syntax error — and compiled with the results dropped under -Werror=unused-result
# must fail with exactly two nodiscard errors, one per dropped result.

cmake_minimum_required(VERSION 3.25)

foreach(variable CXX INCLUDE_DIR SOURCE WORK_DIR)
  if(NOT ${variable})
    message(FATAL_ERROR "nodiscard_normalize: pass -D${variable}=...")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK_DIR}")
set(flags -std=c++17 -Wall -Wextra -Wpedantic -Werror -Werror=unused-result -I${INCLUDE_DIR} -c "${SOURCE}")

execute_process(COMMAND "${CXX}" ${flags} -DDUALQ_USE_RESULT -o "${WORK_DIR}/used.o"
                RESULT_VARIABLE used_result OUTPUT_VARIABLE used_output ERROR_VARIABLE used_output)
if(NOT used_result EQUAL 0)
  message(FATAL_ERROR "nodiscard_normalize: the source with the results used does not compile, "
                      "so the check below would prove nothing:\n${used_output}")
endif()

execute_process(COMMAND "${CXX}" ${flags} -o "${WORK_DIR}/dropped.o"
                RESULT_VARIABLE dropped_result OUTPUT_VARIABLE dropped_output ERROR_VARIABLE dropped_output)
if(dropped_result EQUAL 0)
  message(FATAL_ERROR "nodiscard_normalize: dropping the result of normalize(q) compiled under "
                      "-Werror=unused-result: normalize is not [[nodiscard]]")
endif()
# Exactly the two dropped results must be diagnosed, as errors from nodiscard (g++: "error:
# ignoring return value of '...normalize...', declared with attribute 'nodiscard'", clang: "error:
# ignoring return value of function declared with 'nodiscard' attribute").
string(REGEX MATCHALL "error: [^\n]*nodiscard" diagnostics "${dropped_output}")
list(LENGTH diagnostics count)
if(NOT count EQUAL 2)
  message(FATAL_ERROR "nodiscard_normalize: the compilation failed, but not with one nodiscard "
                      "error for each of the two dropped results (${count}):\n${dropped_output}")
endif()
message(STATUS "nodiscard_normalize: results used compiles; normalize and try_normalize dropped "
               "fail under -Werror=unused-result (${count} nodiscard diagnostics)")
