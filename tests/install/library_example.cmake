# ctest script: install this build into a private prefix, then configure,
# build and run examples/library against the installed package only, as
# another project would (find_package(basso)).
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -P library_example.cmake
set(prefix ${BUILD_DIR}/install-test/prefix)
set(consumer ${BUILD_DIR}/install-test/library)
file(REMOVE_RECURSE ${BUILD_DIR}/install-test)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}")
  endif()
  message(STATUS "${out}")
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(header basso/relief/compress.hpp basso/toolpath/plan.hpp basso/gcode/writer.hpp
               basso/sim/simulate.hpp)
  if(NOT EXISTS ${prefix}/include/${header})
    message(FATAL_ERROR "not installed: include/${header}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/library -B ${consumer}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${consumer} -j2)
run(${consumer}/carve_dome ${prefix}/share/basso/postprocessors ${consumer}/carve_dome.nc)
