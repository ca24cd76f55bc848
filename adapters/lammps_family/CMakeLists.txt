# What the LAMMPS and LIGGGHTS adapters share (LIGGGHTS is a LAMMPS
# offspring): the deck's recipe and the dump and wall-file reader, each
# adapter supplying its own commands and contact-dump columns.
add_library(dembench_lammps_family
  lammps_family_input.cpp
  lammps_family_output.cpp
)
target_include_directories(dembench_lammps_family PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dembench_lammps_family PUBLIC dembench::common PRIVATE fmt::fmt)
dembench_set_warnings(dembench_lammps_family)
