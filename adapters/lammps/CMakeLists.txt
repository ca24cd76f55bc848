add_library(dembench_adapter_lammps
  lammps_engine.cpp
  lammps_input.cpp
  lammps_damping.cpp
  lammps_deck_head.cpp
  lammps_deck_fixes.cpp
  lammps_deck_output.cpp
  lammps_output.cpp
  lammps_log.cpp
)
add_library(dembench::adapter_lammps ALIAS dembench_adapter_lammps)
target_include_directories(dembench_adapter_lammps PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>)
# PUBLIC: the adapter's internal headers, which its tests include, include the family's.
target_link_libraries(dembench_adapter_lammps PUBLIC dembench::common dembench_lammps_family PRIVATE fmt::fmt)
dembench_set_warnings(dembench_adapter_lammps)

if(DEMBENCH_BUILD_TESTS)
  # The damping map, deck and converter through the adapter's internal
  # headers; no LAMMPS run.
  dembench_add_test(lammps_unit_tests unit
    SOURCES tests/test_lammps_damping.cpp tests/test_lammps_deck.cpp tests/test_lammps_converter.cpp
    LIBS dembench::adapter_lammps)
  target_include_directories(lammps_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Real runs through the registry: failures detected, the normal law equal
  # to reference_dem's where LAMMPS expresses design §4 exactly.
  dembench_add_test(lammps_engine_tests engine
    SOURCES tests/test_lammps_runs.cpp
    LIBS dembench::adapters
    TIMEOUT 600)
endif()
