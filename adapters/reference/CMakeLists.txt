# The reference engine's adapter: reference_dem in process behind the Engine
# interface, plus the shared-state preparation used by `dembench prepare`.
add_library(dembench_adapter_reference
  reference_engine.cpp
  reference_mapping.cpp
  reference_prepare.cpp
)
add_library(dembench::adapter_reference ALIAS dembench_adapter_reference)
target_include_directories(dembench_adapter_reference PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>)
target_link_libraries(dembench_adapter_reference
  PUBLIC dembench::common
  PRIVATE reference_dem::reference_dem fmt::fmt)
target_compile_definitions(dembench_adapter_reference PRIVATE
  DEMBENCH_VERSION="${PROJECT_VERSION}")
dembench_set_warnings(dembench_adapter_reference)

if(DEMBENCH_BUILD_TESTS)
  # The short physics run of cases/shear_quick.toml (lives with reference_dem's
  # tests, but needs the case parser and this adapter).
  dembench_add_test(reference_dem_physics_tests physics
    SOURCES ${PROJECT_SOURCE_DIR}/reference_dem/tests/test_shear_quick.cpp
    LIBS dembench::adapter_reference reference_dem::reference_dem dembench::common
    TIMEOUT 600)
endif()
