# The YADE adapter: generated driver parameters, the Python driver (embedded at
# build time) and the converter of its output. README.md documents the mapping.
# The driver is two files by idea, embedded as one script: the helpers, then
# the run (yade_driver_run.py uses yade_driver.py's imports and classes).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/yade_driver.py DEMBENCH_YADE_DRIVER_HELPERS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/yade_driver_run.py DEMBENCH_YADE_DRIVER_RUN)
set(DEMBENCH_YADE_DRIVER_TEXT "${DEMBENCH_YADE_DRIVER_HELPERS}\n\n${DEMBENCH_YADE_DRIVER_RUN}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/yade_driver.py ${CMAKE_CURRENT_SOURCE_DIR}/yade_driver_run.py)
configure_file(yade_driver_source.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/yade_driver_source.cpp @ONLY)

add_library(dembench_adapter_yade
  yade_engine.cpp
  yade_locate.cpp
  yade_script.cpp
  yade_output.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/yade_driver_source.cpp
)
add_library(dembench::adapter_yade ALIAS dembench_adapter_yade)
target_include_directories(dembench_adapter_yade
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(dembench_adapter_yade
  PUBLIC dembench::common
  PRIVATE nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES})
target_compile_definitions(dembench_adapter_yade PRIVATE ${HDF5_DEFINITIONS})
dembench_set_warnings(dembench_adapter_yade)

if(DEMBENCH_BUILD_TESTS)
  # The converter needs no YADE: a unit test on a hand-written raw file.
  dembench_add_test(yade_converter_tests unit
    SOURCES tests/test_yade_converter.cpp
    LIBS dembench::adapter_yade ${HDF5_C_LIBRARIES})
  target_include_directories(yade_converter_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(yade_converter_tests PRIVATE ${HDF5_DEFINITIONS})

  # Against the real YADE (and reference_dem, for the shared state and the
  # contact-time comparison).
  dembench_add_test(yade_engine_tests engine
    SOURCES
      tests/test_yade_collisions.cpp
      tests/test_yade_errors.cpp
      tests/test_yade_shear.cpp
    LIBS dembench::adapter_yade dembench::adapters fmt::fmt
    TIMEOUT 600)
  target_include_directories(yade_engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/adapters/tests)
endif()
