# The particle-level verification suite (design §9, Chung & Ooi 2011): theory,
# measurement, criteria (criteria.toml) and judging. The runner behind
# `dembench verify`, which drives the engines, is the app's (app/verify_runner).
add_library(dembench_verification
  src/impact_theory.cpp
  src/impact_measure.cpp
  src/suite_load.cpp
  src/suite_judge.cpp
  src/results_output.cpp
  src/plots.cpp)
add_library(dembench::verification ALIAS dembench_verification)
target_include_directories(dembench_verification PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dembench_verification
  PUBLIC dembench::common
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
dembench_set_warnings(dembench_verification)

if(DEMBENCH_BUILD_TESTS)
  dembench_add_test(verification_theory_tests unit
    SOURCES tests/test_impact_theory.cpp
    LIBS dembench::verification)
endif()

if(DEMBENCH_BUILD_TESTS)
  # ParaView opens a run (issue #18): a reference_dem run's XDMF sidecar,
  # moved with its .h5, loaded and rendered by pvbatch (paraview/check_open.py;
  # exit 77, a skip, where ParaView is not installed, outside CI).
  # Debian's interpreter, where python3-h5py lives (as in common/src/plotting.cpp).
  set(debian_python python3)
  if(EXISTS /usr/bin/python3)
    set(debian_python /usr/bin/python3)
  endif()
  add_test(NAME paraview.opens_trajectory
    COMMAND ${debian_python} ${CMAKE_CURRENT_SOURCE_DIR}/paraview/check_open.py $<TARGET_FILE:dembench>
            ${DEMBENCH_SOURCE_DIR}/cases/collisions/oblique_wall_glass.toml
            ${CMAKE_CURRENT_BINARY_DIR}/paraview_open)
  set_tests_properties(paraview.opens_trajectory PROPERTIES LABELS engine TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
