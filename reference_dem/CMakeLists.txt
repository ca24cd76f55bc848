# reference_dem: the suite's own DEM engine. A plain C++ library (Eigen,
# OpenMP, std) that knows nothing of dembench::common; the adapter in
# adapters/reference maps cases and trajectories onto it.
add_library(reference_dem
  src/cell_numbering.cpp
  src/load_window.cpp
  src/neighbor_list.cpp
  src/simulation.cpp
  src/integrate.cpp
  src/rebuild.cpp
  src/force_pass.cpp
  src/force_pass_threaded.cpp
  src/shear_cell_build.cpp
  src/shear_protocol.cpp
  src/wall_forces.cpp
  src/relaxation.cpp
)
add_library(reference_dem::reference_dem ALIAS reference_dem)
target_include_directories(reference_dem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(reference_dem PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
dembench_set_warnings(reference_dem)
if(DEMBENCH_INJECT_SCALING_REGRESSION)
  target_compile_definitions(reference_dem PRIVATE RDEM_INJECT_SCALING_REGRESSION=1)
endif()
# errno from sqrt is never read and floating-point traps are never enabled;
# GCC needs to be told both before it vectorises the blocked force pass
# (roots and divisions under a select). Neither changes a result.
target_compile_options(reference_dem PRIVATE -fno-math-errno -fno-trapping-math)

if(DEMBENCH_BUILD_TESTS)
  dembench_add_test(reference_dem_unit_tests unit
    SOURCES
      tests/test_contact_law.cpp
      tests/test_contact_law_yade.cpp
      tests/test_collisions.cpp
      tests/test_oblique_impact.cpp
      tests/test_neighbor_list.cpp
      tests/test_load_window.cpp
      tests/test_history.cpp
      tests/test_conservation.cpp
      tests/test_windowed_pass.cpp
      tests/test_window_cursor.cpp
      tests/test_shear_build.cpp
      tests/test_relaxation.cpp
    LIBS reference_dem::reference_dem OpenMP::OpenMP_CXX)
endif()

# The force pass's prefetches are timing only, so no result shows when the
# compiler drops them, and GCC did: a helper holding nothing but prefetches
# was judged free of side effects and its calls removed (design §10). This
# checks the built library for both kinds (prefetcht0 where the loads are
# summed in a window, prefetcht1 where they are added in place) wherever GCC
# builds for x86-64.
if(DEMBENCH_BUILD_TESTS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_OBJDUMP)
  add_test(NAME rdem.prefetch_emitted
    COMMAND sh -c "'${CMAKE_OBJDUMP}' -d '$<TARGET_FILE:reference_dem>' | grep -o 'prefetcht[01]' | sort -u | wc -l | grep -qx 2")
  set_tests_properties(rdem.prefetch_emitted PROPERTIES LABELS unit)
endif()
