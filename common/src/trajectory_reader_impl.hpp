#pragma once
// The reader's state, shared by trajectory_reader.cpp (opening and checking
// the file) and trajectory_reader_frames.cpp (reading frames, contacts and
// wall samples on demand, so a long file need never be held whole).
#include <filesystem>
#include <vector>

#include "dembench/trajectory.hpp"
#include "hdf5_util.hpp"

namespace dembench {

struct TrajectoryReader::Impl {
  std::filesystem::path path;
  h5::Where where;
  h5::Handle file;
  TrajectoryHeader header;
  Box box;
  ParticleTable particles;
  std::size_t frames = 0;
  std::vector<long long> offsets;
  std::size_t wall_samples = 0;
};

}  // namespace dembench
