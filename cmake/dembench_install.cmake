# `cmake --install BUILD [--prefix P]` (README, "Use it from your project"):
# the CLI in P/bin, the libraries in P/lib, the headers in P/include, the
# suite's data in P/share/dembench, and the package dembenchConfig.cmake
# (with its version file) in P/lib/cmake/dembench, exporting dembench::*
# and reference_dem::reference_dem. Included by the top CMakeLists.txt after
# every target exists.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DEMBENCH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/dembench)
set(DEMBENCH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/dembench)

# The libraries and every engine adapter the registry links, whatever
# engines this build has: dembench_X is exported as dembench::X.
set(dembench_libraries dembench_common dembench_validation dembench_verification dembench_adapters)
get_target_property(dembench_adapter_links dembench_adapters LINK_LIBRARIES)
foreach(lib IN LISTS dembench_adapter_links)
  if(lib MATCHES "^dembench::adapter_")
    get_target_property(real ${lib} ALIASED_TARGET)
    list(APPEND dembench_libraries ${real})
  endif()
endforeach()
# The adapters' shared code, which the LIGGGHTS and LAMMPS adapters link.
if(TARGET dembench_lammps_family)
  list(APPEND dembench_libraries dembench_lammps_family)
endif()
set(DEMBENCH_INSTALL_CONFORMANCE OFF)
if(TARGET dembench_conformance)
  list(APPEND dembench_libraries dembench_conformance)
  set(DEMBENCH_INSTALL_CONFORMANCE ON)
endif()
foreach(t IN LISTS dembench_libraries)
  string(REGEX REPLACE "^dembench_" "" export_name ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${t} PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()
target_include_directories(reference_dem PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS dembench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS reference_dem EXPORT reference_demTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ${dembench_libraries} EXPORT dembenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/dembench/objects)
foreach(dir common/include validation/include verification/include adapters/include reference_dem/include
            ${PROJECT_BINARY_DIR}/generated/include)
  if(NOT IS_ABSOLUTE ${dir})
    set(dir ${PROJECT_SOURCE_DIR}/${dir})
  endif()
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

# What the conformance suite reads (adapters/tests/engine_cell.cpp,
# data_root()), in the source tree's layout.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases/collisions DESTINATION ${DEMBENCH_INSTALL_DATADIR}/cases)
install(FILES ${PROJECT_SOURCE_DIR}/adapters/tests/data/conformance.toml
              ${PROJECT_SOURCE_DIR}/adapters/tests/data/empty_cell.toml
        DESTINATION ${DEMBENCH_INSTALL_DATADIR}/adapters/tests/data)

install(EXPORT reference_demTargets NAMESPACE reference_dem:: DESTINATION ${DEMBENCH_INSTALL_CMAKEDIR})
install(EXPORT dembenchTargets NAMESPACE dembench:: DESTINATION ${DEMBENCH_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/dembenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/generated/dembenchConfig.cmake
  INSTALL_DESTINATION ${DEMBENCH_INSTALL_CMAKEDIR}
  PATH_VARS DEMBENCH_INSTALL_DATADIR)
# 0.x: a new minor version may change the interfaces.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/generated/dembenchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/generated/dembenchConfig.cmake
              ${PROJECT_BINARY_DIR}/generated/dembenchConfigVersion.cmake
        DESTINATION ${DEMBENCH_INSTALL_CMAKEDIR})

# The install, seen from outside: examples/engine_plugin built against a
# fresh install and run (cmake/test_install_example.cmake). Not in the
# sanitizer builds, which build only the unit tests' targets
# (scripts/sanitize.sh) while an install needs every installed one.
if(DEMBENCH_BUILD_TESTS AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME install.example_engine_plugin
    COMMAND ${CMAKE_COMMAND}
      -D BUILD_DIR=${PROJECT_BINARY_DIR}
      -D EXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/engine_plugin
      -D WORK_DIR=${PROJECT_BINARY_DIR}/install_example
      -D GENERATOR=${CMAKE_GENERATOR}
      -D CXX_COMPILER=${CMAKE_CXX_COMPILER}
      -D BUILD_TYPE=${CMAKE_BUILD_TYPE}
      -D VERSION=${PROJECT_VERSION}
      -P ${PROJECT_SOURCE_DIR}/cmake/test_install_example.cmake)
  set_tests_properties(install.example_engine_plugin PROPERTIES LABELS unit TIMEOUT 300)
endif()
