# Google Benchmark binaries: one per comparison family, bench/bench_<family>.cpp.
# Every dualq case sits beside its GLM twin in the same binary.
find_package(benchmark REQUIRED)
find_package(glm REQUIRED)
file(GLOB DUALQ_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source IN LISTS DUALQ_BENCH_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE dualq::dualq dualq_warnings benchmark::benchmark glm::glm)
endforeach()

# bench/report: bench_report parses the CSV of the bench_* binaries (driven by the POSIX
# shell wrapper bench/report) into docs/benchmarks.md and docs/images/benchmark-ratios.svg.
add_executable(bench_report report.cpp)
target_link_libraries(bench_report PRIVATE dualq_warnings)
target_compile_features(bench_report PRIVATE cxx_std_17)

# bench_character loads Debian's assimp-testmodels through examples/character/asset.hpp: it needs
# assimp (scripts/install-dependencies installs it); without it the binary is left out of the build.
find_package(assimp QUIET)
if(assimp_FOUND)
  target_link_libraries(bench_character PRIVATE assimp::assimp)
else()
  set_target_properties(bench_character PROPERTIES EXCLUDE_FROM_ALL TRUE)
  message(STATUS "dualq: bench_character not built (needs assimp)")
endif()
