add_library(dembench_adapter_liggghts
  liggghts_engine.cpp
  liggghts_input.cpp
  liggghts_deck_head.cpp
  liggghts_deck_fixes.cpp
  liggghts_deck_output.cpp
  liggghts_deck_stages.cpp
  liggghts_output.cpp
  liggghts_progress.cpp
)
add_library(dembench::adapter_liggghts ALIAS dembench_adapter_liggghts)
target_include_directories(dembench_adapter_liggghts PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>)
# PUBLIC: the adapter's internal headers, which its tests include, include the family's.
target_link_libraries(dembench_adapter_liggghts PUBLIC dembench::common dembench_lammps_family PRIVATE fmt::fmt)
dembench_set_warnings(dembench_adapter_liggghts)

if(DEMBENCH_BUILD_TESTS)
  # The converter test reaches the adapter's internal headers; the engine
  # tests go through the registry like any user of the suite.
  dembench_add_test(liggghts_converter_tests engine
    SOURCES tests/test_liggghts_converter.cpp tests/test_liggghts_progress.cpp
    LIBS dembench::adapter_liggghts)
  target_include_directories(liggghts_converter_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Issue #17: the emitters' guard (internal headers) and a real run.
  dembench_add_test(liggghts_hostile_tests engine
    SOURCES tests/test_liggghts_deck_hostile.cpp
    LIBS dembench::adapters)
  target_include_directories(liggghts_hostile_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  dembench_add_test(liggghts_failure_tests engine
    SOURCES tests/test_liggghts_failures.cpp
    LIBS dembench::adapters)
  dembench_add_test(liggghts_shear_tests engine SERIAL
    SOURCES tests/test_liggghts_shear.cpp
    LIBS dembench::adapters
    TIMEOUT 600)
endif()
