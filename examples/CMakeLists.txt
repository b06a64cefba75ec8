# Example programs, examples/<name>.cpp. Each runs in CTest as a smoke test with a numeric
# self-check (exit code 0 only when its own check passes). Drawing examples write SVG files
# into the working directory given by DUALQ_EXAMPLE_OUTPUT_DIR (default: build tree).
find_package(glm REQUIRED)
file(GLOB DUALQ_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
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

# examples/character: real assets (Debian's assimp-testmodels) loaded with assimp, animated and
# skinned with dual quaternions and with matrices, drawn to PNG with stb_image_write. Built when
# assimp and stb are found (scripts/install-dependencies installs libassimp-dev,
# assimp-testmodels and libstb-dev); the test suite requires them (tests/CMakeLists.txt).
find_package(assimp QUIET)
find_path(DUALQ_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb)
find_library(DUALQ_STB_LIBRARY stb)
if(assimp_FOUND AND DUALQ_STB_INCLUDE_DIR AND DUALQ_STB_LIBRARY)
  add_executable(example_character character/character.cpp)
  set_target_properties(example_character PROPERTIES OUTPUT_NAME character)
  target_include_directories(example_character SYSTEM PRIVATE ${DUALQ_STB_INCLUDE_DIR})
  target_link_libraries(example_character PRIVATE dualq::dualq dualq_warnings glm::glm assimp::assimp ${DUALQ_STB_LIBRARY})
  if(DUALQ_BUILD_TESTS)
    add_test(NAME example:character COMMAND example_character WORKING_DIRECTORY ${DUALQ_EXAMPLE_OUTPUT_DIR})
    set_tests_properties(example:character PROPERTIES TIMEOUT 600)
  endif()
else()
  message(STATUS "dualq: examples/character not built (needs assimp and stb; run scripts/install-dependencies)")
endif()
