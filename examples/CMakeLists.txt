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
