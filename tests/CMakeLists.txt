# One Catch2 executable per module (test_<module>), each test case a ctest
# test named <module>/<case>.
include(Catch)

# Real models for the tests come from Debian's libcgal-demo: unpack the few
# that the tests use into the build tree (a local file, not a download).
set(BASSO_CGAL_DATA_DIR ${PROJECT_BINARY_DIR}/cgal-data)
set(cgal_archive /usr/share/doc/libcgal-dev/data.tar.gz)
if(EXISTS ${cgal_archive} AND NOT EXISTS ${BASSO_CGAL_DATA_DIR}/.unpacked)
  file(ARCHIVE_EXTRACT INPUT ${cgal_archive} DESTINATION ${BASSO_CGAL_DATA_DIR}
       PATTERNS data/meshes/armadillo.off data/meshes/bunny00.off
               data/meshes/elephant.off data/meshes/sphere.off)
  file(TOUCH ${BASSO_CGAL_DATA_DIR}/.unpacked)
endif()

file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(basso_test_support STATIC ${support_sources})
target_include_directories(basso_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(basso_test_support PUBLIC Catch2::Catch2 basso::core)
basso_warnings(basso_test_support)
target_compile_definitions(basso_test_support PUBLIC
  BASSO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BASSO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BASSO_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  BASSO_CGAL_DATA_DIR="${BASSO_CGAL_DATA_DIR}"
  BASSO_EXE="$<TARGET_FILE:basso>")

# basso_module_tests(MODULE LIBS...): tests/MODULE/*_test.cpp -> test_MODULE.
function(basso_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${module} ${sources})
  basso_warnings(test_${module})
  target_link_libraries(test_${module} PRIVATE basso_test_support ${ARGN})
  if(module STREQUAL "cli")
    add_dependencies(test_${module} basso) # the CLI tests run the executable
  endif()
  catch_discover_tests(test_${module} TEST_PREFIX "${module}/"
                       WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

basso_module_tests(core basso::core)
basso_module_tests(io basso::io PNG::PNG) # png_test decodes what basso writes with libpng itself
basso_module_tests(relief basso::relief basso::io Eigen3::Eigen)
basso_module_tests(tool basso::tool)
basso_module_tests(morph basso::morph basso::tool)
basso_module_tests(toolpath basso::toolpath basso::morph basso::tool basso::io)
basso_module_tests(design basso::design basso::io)
basso_module_tests(gcode basso::gcode basso::toolpath OpenMP::OpenMP_CXX) # pieces_test sets the threads
basso_module_tests(sim basso::sim basso::gcode basso::tool basso::io)
basso_module_tests(cli basso_cli)

# basso as a library: the installed package builds and runs examples/library.
# Not under the sanitizers: the installed static libraries would need the
# consumer to link their runtime too.
if(NOT BASSO_SANITIZE)
  add_test(NAME install/library_example
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/library_example.cmake)
endif()
