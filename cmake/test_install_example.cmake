# CTest install.example_engine_plugin: installs BUILD_DIR into a fresh
# prefix, checks the installed CLI's --version, then configures, builds and
# runs examples/engine_plugin against that prefix alone, as an engine
# developer's project would (find_package(dembench)). Prints each step's time.
foreach(v BUILD_DIR EXAMPLE_DIR WORK_DIR GENERATOR CXX_COMPILER VERSION)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "test_install_example.cmake: -D ${v}=... is required.")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
set(example_build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(step name)
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  string(TIMESTAMP t1 "%s")
  math(EXPR took "${t1} - ${t0}")
  message(STATUS "${name}: ${took} s")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${out}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
step("installed dembench --version" ${prefix}/bin/dembench --version)
if(NOT step_output MATCHES "${VERSION}")
  message(FATAL_ERROR "The installed dembench --version printed '${step_output}', not ${VERSION}.")
endif()
# CMAKE_FIND_USE_PACKAGE_REGISTRY off and the prefix alone: the example
# must find this install, not the build tree.
step("configure the example" ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${example_build} -G ${GENERATOR}
     -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
step("build the example" ${CMAKE_COMMAND} --build ${example_build})
step("run the example" ${example_build}/engine_plugin)
message(STATUS "${step_output}")
