# The YADE adapter: generated driver parameters, the Python driver (embedded at
# build time) and the converter of its output. README.md documents the mapping.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/yade_driver.py DEMBENCH_YADE_DRIVER_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/yade_driver.py)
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
  dembench_add_test(yade_adapter_tests engine
    SOURCES
      tests/test_yade_converter.cpp
      tests/test_yade_collisions.cpp
      tests/test_yade_shear.cpp
    LIBS dembench::adapter_yade dembench::adapters nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
    TIMEOUT 600)
  target_include_directories(yade_adapter_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
endif()
