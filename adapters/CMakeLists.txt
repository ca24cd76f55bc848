# Each engine's adapter is its own library; the registry links them all.
add_subdirectory(reference)
add_subdirectory(liggghts)
add_subdirectory(yade)

add_library(dembench_adapters registry.cpp)
add_library(dembench::adapters ALIAS dembench_adapters)
target_include_directories(dembench_adapters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dembench_adapters PUBLIC dembench::common
  dembench::adapter_reference dembench::adapter_liggghts dembench::adapter_yade)
dembench_set_warnings(dembench_adapters)

if(DEMBENCH_BUILD_TESTS)
  dembench_add_test(engine_registry_tests engine
    SOURCES tests/test_registry.cpp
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
  dembench_add_test(engine_collision_tests engine
    SOURCES tests/engine_cell.cpp tests/conformance.cpp tests/test_engine_collision.cpp
    LIBS dembench::adapters
    TIMEOUT 600)
  dembench_add_test(engine_timeout_tests engine
    SOURCES tests/engine_cell.cpp tests/test_engine_timeout.cpp
    LIBS dembench::adapters
    TIMEOUT 300)
endif()
