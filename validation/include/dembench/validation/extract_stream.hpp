#pragma once
// The extractor reading a trajectory file a few frames at a time: what
// `dembench extract` runs. Its memory is bounded by those frames and fixed
// buffers however long the run, and its observables are those of
// extract(read_trajectory(file)), bit for bit (validation/tests/test_extract_stream.cpp).
#include <cstddef>
#include <filesystem>

#include "dembench/validation/observables.hpp"

namespace dembench::validation {

// Frames per read: a frame of the paper cell is 0.56 MB of particle data
// and about 0.2 MB of contacts (its ~3,000), so four keep the reads few and
// the memory a few MB.
inline constexpr std::size_t kExtractChunkFrames = 4;

// run_info() from the file's case text, with source = the file's path, then
// the extractor over frames read `chunk_frames` at a time. Frames before
// the window and after its end are not read.
Observables extract_file(const std::filesystem::path& trajectory,
                         const ExtractOptions& options = {},
                         std::size_t chunk_frames = kExtractChunkFrames);

}  // namespace dembench::validation
