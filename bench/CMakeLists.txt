# Benchmark programs: each prints JSON lines (one per measurement) on stdout.
# They are run by hand or by scripts/bench, never by ctest.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  basso_warnings(${name})
  # Public headers only: the library modules, and the basso executable for
  # benchmarks that time the whole command.
  target_link_libraries(${name} PRIVATE basso::io basso::relief basso::morph basso::toolpath basso::design
                                        basso::gcode basso::sim OpenMP::OpenMP_CXX)
  target_compile_definitions(${name} PRIVATE BASSO_EXE="$<TARGET_FILE:basso>"
                                               BASSO_SOURCE_POST_DIR="${PROJECT_SOURCE_DIR}/postprocessors"
                                               BASSO_SOURCE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(${name} basso)
  if(name STREQUAL "report_bench") # the report page is the command line's (src/cli)
    target_link_libraries(${name} PRIVATE basso_cli)
  endif()
  if(name STREQUAL "rest_gallery" OR name STREQUAL "coin_gallery") # read the job's PNGs back
    target_link_libraries(${name} PRIVATE PNG::PNG)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()
