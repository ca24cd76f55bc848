#pragma once
// The XDMF sidecar of a trajectory (docs/trajectory_schema.md, "ParaView"):
// TRAJ.xdmf beside TRAJ.h5, XML that points into the HDF5 file so ParaView
// (and VisIt) read the particles as a time series of points. The sidecar
// holds no numbers but the frame times; everything else stays in the .h5.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace dembench {

// TRAJ.xdmf for TRAJ.h5 (or TRAJ.EXT); a trajectory already named *.xdmf
// gets TRAJ.xdmf.xdmf, so the sidecar never replaces the trajectory.
std::filesystem::path xdmf_sidecar_path(const std::filesystem::path& trajectory);

// The sidecar's text for a trajectory of `particles` particles and one frame
// per entry of `frame_times`, stored as `h5_file_name` (a bare file name, so
// the pair can be moved together): a temporal collection with one Polyvertex
// grid per frame carrying radius, kind, material, id, velocity and
// angular_velocity; the walls are their particles (kind 2 and 3).
std::string trajectory_xdmf(const std::string& h5_file_name, std::size_t particles,
                            const std::vector<double>& frame_times);

}  // namespace dembench
