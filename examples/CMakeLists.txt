# Example programs, examples/<name>.cpp. Each runs in CTest as a smoke test with a numeric
# self-check (exit code 0 only when its own check passes). Drawing examples write SVG files
# into the working directory given by DUALQ_EXAMPLE_OUTPUT_DIR (default: build tree).
find_package(glm REQUIRED)
file(GLOB DUALQ_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER DUALQ_EXAMPLE_SOURCES EXCLUDE REGEX "/gpu_skinning\\.cpp$")  # needs EGL: below
set(DUALQ_EXAMPLE_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output CACHE PATH "Where examples write SVG files")
file(MAKE_DIRECTORY ${DUALQ_EXAMPLE_OUTPUT_DIR})
foreach(source IN LISTS DUALQ_EXAMPLE_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  set_target_properties(example_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(example_${name} PRIVATE dualq::dualq dualq_warnings glm::glm)
  if(DUALQ_BUILD_TESTS)
    add_test(NAME example:${name} COMMAND example_${name} WORKING_DIRECTORY ${DUALQ_EXAMPLE_OUTPUT_DIR})
  endif()
endforeach()

# gpu_skinning: the GLSL companion on a GL driver (headless EGL; Mesa llvmpipe without a GPU).
# Built when EGL, libepoxy and stb_image_write.h are found (Debian: libegl-dev libepoxy-dev
# libstb-dev, installed by scripts/install-dependencies); writes gpu_skinning.png.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(DUALQ_EXAMPLE_GL QUIET IMPORTED_TARGET egl epoxy)
endif()
find_path(DUALQ_STB_INCLUDE_DIR stb/stb_image_write.h)
if(DUALQ_EXAMPLE_GL_FOUND AND DUALQ_STB_INCLUDE_DIR)
  add_executable(example_gpu_skinning gpu_skinning.cpp)
  set_target_properties(example_gpu_skinning PROPERTIES OUTPUT_NAME gpu_skinning)
  target_include_directories(example_gpu_skinning SYSTEM PRIVATE ${DUALQ_STB_INCLUDE_DIR})
  target_link_libraries(example_gpu_skinning PRIVATE dualq::dualq dualq_warnings glm::glm PkgConfig::DUALQ_EXAMPLE_GL)
  if(DUALQ_BUILD_TESTS)
    add_test(NAME example:gpu_skinning COMMAND example_gpu_skinning WORKING_DIRECTORY ${DUALQ_EXAMPLE_OUTPUT_DIR})
    # Under AddressSanitizer (the sanitize preset), leak checking is off for this test only:
    # with Mesa 22.3 llvmpipe, any draw call leaves 112 bytes in 2 blocks that LeakSanitizer
    # reports at exit from inside the DRI driver, which eglTerminate has unloaded by then, so no
    # suppression can name it (docs/glsl.md). Address and UB checks stay on; the GLSL tests,
    # compute only, run with leak checking on.
    set_tests_properties(example:gpu_skinning PROPERTIES ENVIRONMENT
      "LIBGL_ALWAYS_SOFTWARE=1;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
else()
  message(STATUS "examples: gpu_skinning not built (needs EGL, libepoxy and stb_image_write.h)")
endif()

# examples/character: real assets (Debian's assimp-testmodels) loaded with assimp, animated and
# skinned with dual quaternions and with matrices, drawn to PNG with stb_image_write. Built when
# assimp and stb are found (scripts/install-dependencies installs libassimp-dev,
# assimp-testmodels and libstb-dev); the test suite requires them (tests/CMakeLists.txt).
find_package(assimp QUIET)
find_path(DUALQ_CHARACTER_STB_DIR stb_image_write.h PATH_SUFFIXES stb)
find_library(DUALQ_CHARACTER_STB_LIBRARY stb)
if(assimp_FOUND AND DUALQ_CHARACTER_STB_DIR AND DUALQ_CHARACTER_STB_LIBRARY)
  add_executable(example_character character/character.cpp)
  set_target_properties(example_character PROPERTIES OUTPUT_NAME character)
  target_include_directories(example_character SYSTEM PRIVATE ${DUALQ_CHARACTER_STB_DIR})
  target_link_libraries(example_character PRIVATE dualq::dualq dualq_warnings glm::glm assimp::assimp ${DUALQ_CHARACTER_STB_LIBRARY})
  if(DUALQ_BUILD_TESTS)
    add_test(NAME example:character COMMAND example_character WORKING_DIRECTORY ${DUALQ_EXAMPLE_OUTPUT_DIR})
    set_tests_properties(example:character PROPERTIES TIMEOUT 600)
  endif()
else()
  message(STATUS "dualq: examples/character not built (needs assimp and stb; run scripts/install-dependencies)")
endif()
