# The GLSL companion (docs/glsl.md): include/dualq/glsl/dualq.glsl compiled by glslangValidator
# in every stage and version it claims, its C++ string header checked byte for byte, and every
# function run on Mesa's llvmpipe through headless EGL against dualq's C++ results.
# DUALQ_BUILD_GLSL_TESTS (default: with the tests) needs glslangValidator, EGL and libepoxy; a
# missing one is a configure error, never a skipped test.
option(DUALQ_BUILD_GLSL_TESTS "Build the GLSL tests (glslangValidator, EGL + libepoxy on llvmpipe)" ON)
if(NOT DUALQ_BUILD_GLSL_TESTS)
  return()
endif()

find_program(DUALQ_GLSLANG_VALIDATOR glslangValidator)
if(NOT DUALQ_GLSLANG_VALIDATOR)
  message(FATAL_ERROR "DUALQ_BUILD_GLSL_TESTS needs glslangValidator (Debian: glslang-tools; "
                      "scripts/install-dependencies), or configure with -DDUALQ_BUILD_GLSL_TESTS=OFF")
endif()
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(DUALQ_GL IMPORTED_TARGET egl epoxy)
endif()
if(NOT DUALQ_GL_FOUND)
  message(FATAL_ERROR "DUALQ_BUILD_GLSL_TESTS needs pkg-config, EGL and libepoxy (Debian: pkg-config "
                      "libegl-dev libegl-mesa0 libgl1-mesa-dri libepoxy-dev), or -DDUALQ_BUILD_GLSL_TESTS=OFF")
endif()

set(header ${PROJECT_SOURCE_DIR}/include/dualq/glsl/dualq.glsl)
set(out ${CMAKE_CURRENT_BINARY_DIR})

# ---- glslangValidator: the string-prepend route, every version x stage claimed -------------
# GLSL 3.30 and ESSL 3.00 have no compute shaders (4.30 / ESSL 3.10 do); -V targets Vulkan.
function(dualq_glsl_compile name version stage flags)
  add_test(NAME glsl_compile:${name}
    COMMAND ${CMAKE_COMMAND} -DVALIDATOR=${DUALQ_GLSLANG_VALIDATOR} "-DVERSION=${version}" -DSTAGE=${stage}
            -DHEADER=${header} -DTEST_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${out}/${name}.${stage}
            "-DFLAGS=${flags}" ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_shader.cmake)
endfunction()
foreach(stage vert frag)
  dualq_glsl_compile(330-${stage} "330 core" ${stage} "")
  dualq_glsl_compile(300es-${stage} "300 es" ${stage} "")
  dualq_glsl_compile(310es-${stage} "310 es" ${stage} "")
  dualq_glsl_compile(450-${stage} "450 core" ${stage} "")
endforeach()
dualq_glsl_compile(310es-comp "310 es" comp "")
dualq_glsl_compile(430-comp "430 core" comp "")
dualq_glsl_compile(450-comp "450 core" comp "")
foreach(stage vert frag comp)
  dualq_glsl_compile(vulkan450-${stage} "450" ${stage} "-V -o ${out}/vulkan450-${stage}.spv")
endforeach()
# The text prepended twice: the DUALQ_GLSL guard.
dualq_glsl_compile(330-twice-frag "330 core" frag "" -DTWICE=1)
# The #include route (GL_GOOGLE_include_directive), included twice, for OpenGL and Vulkan.
# (glslangValidator 12 resolves #include only when it links (-l) or generates SPIR-V (-V, -G).)
add_test(NAME glsl_compile:include-450-frag
  COMMAND ${DUALQ_GLSLANG_VALIDATOR} -l -I${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/include.frag)
add_test(NAME glsl_compile:include-vulkan450-frag
  COMMAND ${DUALQ_GLSLANG_VALIDATOR} -V -o ${out}/include-vulkan450.spv -I${PROJECT_SOURCE_DIR}/include
          ${CMAKE_CURRENT_SOURCE_DIR}/include.frag)

# ---- dualq/glsl.hpp carries the .glsl text byte for byte; the text is ASCII ------------------
add_custom_target(dualq_glsl_hpp
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${header} -DOUTPUT=${PROJECT_SOURCE_DIR}/include/dualq/glsl.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_glsl.cmake
  COMMENT "Regenerating include/dualq/glsl.hpp from include/dualq/glsl/dualq.glsl")
add_executable(glsl_hpp_matches glsl_hpp_matches.cpp)
target_link_libraries(glsl_hpp_matches PRIVATE dualq::dualq dualq_warnings)
add_test(NAME glsl_hpp_matches COMMAND glsl_hpp_matches ${header})

# ---- llvmpipe: every function against the C++ results ---------------------------------------
add_executable(test_glsl_llvmpipe test_glsl_llvmpipe.cpp $<TARGET_OBJECTS:dualq_catch_main>)
target_include_directories(test_glsl_llvmpipe PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(test_glsl_llvmpipe PRIVATE dualq::dualq dualq_warnings Catch2::Catch2 PkgConfig::DUALQ_GL)
# Beside the other tests/test_* binaries, so that scripts/check-test-counts and the whole-binary
# runs of scripts/run-tests include it.
set_target_properties(test_glsl_llvmpipe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
# The test selects llvmpipe itself (LIBGL_ALWAYS_SOFTWARE). Under the sanitize preset its leak
# checking is off: llvmpipe leaks from its unloaded DRI driver on some machines (see the
# source). The CTest runs override the preset's ASAN_OPTIONS here; a run of the binary without
# ASAN_OPTIONS (scripts/run-tests' whole-binary run) takes __asan_default_options from the
# source. Address and undefined-behaviour checks stay on.
catch_discover_tests(test_glsl_llvmpipe TEST_PREFIX "test_glsl_llvmpipe:" EXTRA_ARGS --warn NoTests
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

# ---- installed with the headers --------------------------------------------------------------
# cmake --install (the package_install test) puts the .glsl file beside the headers, unchanged.
add_test(NAME glsl_installed
  COMMAND ${CMAKE_COMMAND} -E compare_files ${header} ${DUALQ_CONSUMER_PREFIX}/include/dualq/glsl/dualq.glsl)
set_tests_properties(glsl_installed PROPERTIES FIXTURES_REQUIRED dualq_installed DEPENDS package_install)

# ---- the GL_ARB_shading_language_include route on llvmpipe -----------------------------------
# Its own program: Mesa 22.3 leaks the include paths it copies, from inside the DRI driver that
# eglTerminate has unloaded before LeakSanitizer reports, so no suppression can name them. Under
# the sanitize preset leak checking is therefore off for this test only (address and UB checks
# stay on); test_glsl_llvmpipe, which does not include, keeps it on.
add_executable(glsl_include_arb glsl_include_arb.cpp)
target_include_directories(glsl_include_arb PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(glsl_include_arb PRIVATE dualq::dualq dualq_warnings PkgConfig::DUALQ_GL)
add_test(NAME glsl_include_arb COMMAND glsl_include_arb)
set_tests_properties(glsl_include_arb PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
