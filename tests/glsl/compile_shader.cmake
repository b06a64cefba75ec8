# tests/glsl/compile_shader.cmake — the string-prepend route an engine takes, checked by
# glslangValidator: writes "#version <VERSION>", the text of dualq.glsl (twice when TWICE is
# set: the include guard), tests/glsl/exercise.glsl and the stage's main into <OUTPUT>, then
# compiles it (FLAGS: e.g. -V for SPIR-V). Run with cmake -P; fails when the compiler does.
#   -DVALIDATOR= -DVERSION= -DSTAGE=vert|frag|comp -DHEADER= -DTEST_DIR= -DOUTPUT= [-DFLAGS=] [-DTWICE=1]
file(READ ${HEADER} header)
file(READ ${TEST_DIR}/exercise.glsl exercise)
file(READ ${TEST_DIR}/main.${STAGE} main)
set(text "#version ${VERSION}\n${header}")
if(TWICE)
  string(APPEND text "${header}")
endif()
string(APPEND text "${exercise}${main}")
file(WRITE ${OUTPUT} "${text}")
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
execute_process(COMMAND ${VALIDATOR} ${flags} ${OUTPUT} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "glslangValidator failed on ${OUTPUT} (#version ${VERSION}, ${STAGE}, ${FLAGS}):\n${out}${err}")
endif()
message(STATUS "compiled ${OUTPUT} (#version ${VERSION}, ${STAGE} ${FLAGS})")
