# Each engine's adapter is its own library; the registry links them all.
add_subdirectory(reference)
# Shared by the LIGGGHTS and LAMMPS adapters, so before them.
add_subdirectory(lammps_family)
add_subdirectory(liggghts)
add_subdirectory(yade)
add_subdirectory(lammps)

add_library(dembench_adapters registry.cpp)
add_library(dembench::adapters ALIAS dembench_adapters)
target_include_directories(dembench_adapters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dembench_adapters PUBLIC dembench::common
  dembench::adapter_reference dembench::adapter_liggghts dembench::adapter_yade dembench::adapter_lammps)
dembench_set_warnings(dembench_adapters)

if(DEMBENCH_BUILD_TESTS)
  dembench_add_test(engine_registry_tests engine
    SOURCES tests/test_registry.cpp tests/test_register_engine.cpp
    LIBS dembench::adapters)
  # Claims every engine must meet, written once and run on each installed
  # one (issue #14): the gravity modes' free fall, wall forces as interval means.
  dembench_add_test(engine_physics_tests engine
    SOURCES tests/engine_cell.cpp tests/test_engine_gravity.cpp tests/test_engine_wall_impulse.cpp
    LIBS dembench::adapters
    TIMEOUT 300)
  # The shear-cell claims, once for every engine (issue #15). SERIAL: a
  # two-rank run beside other jobs on the 2-core machines times out.
  dembench_add_test(engine_shear_tests engine SERIAL
    SOURCES tests/engine_cell.cpp tests/conformance.cpp tests/test_engine_shear.cpp
    LIBS dembench::adapters
    TIMEOUT 600)
  # The binary-collision claims, once for every engine and every case in
  # cases/collisions/ (issue #15), tolerances in tests/data/conformance.toml.
  # Also a library, installed as dembench::conformance, so that an outside
  # project runs them on its own engine (dembench/conformance_suite.hpp,
  # examples/engine_plugin). An OBJECT library: GoogleTest's tests register
  # themselves at start-up, which an archive's unreferenced members never do.
  add_library(dembench_conformance OBJECT
    tests/engine_cell.cpp tests/conformance.cpp tests/test_engine_collision.cpp tests/conformance_suite.cpp)
  add_library(dembench::conformance ALIAS dembench_conformance)
  target_link_libraries(dembench_conformance PUBLIC dembench::adapters GTest::gtest)
  target_compile_definitions(dembench_conformance PRIVATE DEMBENCH_SOURCE_DIR="${DEMBENCH_SOURCE_DIR}")
  dembench_set_warnings(dembench_conformance)
  dembench_add_test(engine_collision_tests engine
    SOURCES $<TARGET_OBJECTS:dembench_conformance>
    LIBS dembench::adapters
    TIMEOUT 600)
  # reference_dem under each engine's own law against the engine, on every
  # Chung & Ooi impact (issue #16, docs/contact_laws.md).
  dembench_add_test(engine_law_emulation_tests engine
    SOURCES tests/engine_cell.cpp tests/conformance.cpp tests/test_engine_law_emulation.cpp
    LIBS dembench::adapters dembench::verification
    TIMEOUT 900)
  # The early stop (docs/design.md §7) on the engines that declare it.
  dembench_add_test(engine_early_stop_tests engine
    SOURCES tests/test_engine_early_stop.cpp
    LIBS dembench::adapters dembench::validation
    TIMEOUT 300)
  dembench_add_test(engine_timeout_tests engine
    SOURCES tests/engine_cell.cpp tests/test_engine_timeout.cpp
    LIBS dembench::adapters
    TIMEOUT 300)
endif()
