# One place for the warning policy: every target of the project calls
# dembench_set_warnings(target) so CI's -Werror applies uniformly.
function(dembench_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
                         -Woverloaded-virtual -Wnull-dereference -Wformat=2)
  if(DEMBENCH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Tests are labelled unit, engine or physics (see README); this keeps the
# labelling in one place.
function(dembench_add_test target label)
  # SERIAL: the target's tests run alone. A run on several MPI ranks beside
  # another test oversubscribes the two cores, and LIGGGHTS's per-step
  # reductions (the wall-force means) then wait a time slice each.
  cmake_parse_arguments(ARG "SERIAL" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${ARG_SOURCES})
  dembench_set_warnings(${target})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    DEMBENCH_SOURCE_DIR="${DEMBENCH_SOURCE_DIR}"
    DEMBENCH_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(serial FALSE)
  set(processors 1)
  if(ARG_SERIAL)
    set(serial TRUE)
    set(processors 2)
  endif()
  # Passive waiting for every test: OpenMP's busy-polling waiters turn a core
  # lost to another test into a 30-40x slow-down (issue #17), while sleeping
  # waiters only lose that core's share. (Open MPI's ranks yield already: the
  # LIGGGHTS adapter sets OMPI_MCA_mpi_yield_when_idle=1 for every run.)
  gtest_discover_tests(${target}
    PROPERTIES LABELS ${label} TIMEOUT ${ARG_TIMEOUT} RUN_SERIAL ${serial} PROCESSORS ${processors}
      ENVIRONMENT OMP_WAIT_POLICY=passive
    DISCOVERY_TIMEOUT 60)
endfunction()
