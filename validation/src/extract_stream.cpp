// The extractor over a trajectory file read a chunk of frames at a time
// (extract_stream.hpp): only the particle table, the wall series and the
// frame times (a few numbers per frame) are held whole.
#include "dembench/validation/extract_stream.hpp"

#include <algorithm>

#include "dembench/trajectory.hpp"
#include "extract_internal.hpp"

namespace dembench::validation {
namespace {

// Holds one chunk of frames and one of contacts; the previous chunk is
// released before the next is read, so two are never held at once.
class FileFrames final : public detail::FrameSource {
 public:
  FileFrames(const TrajectoryReader& reader, std::size_t chunk)
      : reader_(reader), chunk_(std::max<std::size_t>(1, chunk)), times_(reader.frame_times()) {}
  [[nodiscard]] std::size_t size() const override { return times_.size(); }
  [[nodiscard]] double time(std::size_t i) const override { return times_[i]; }

  const Frame& frame(std::size_t i) override {
    if (i < frame_first_ || i >= frame_first_ + frames_.size()) {
      frames_ = {};
      frames_ = reader_.frames(i, count_from(i));
      frame_first_ = i;
    }
    return frames_[i - frame_first_];
  }

  const ContactList& contacts(std::size_t i) override {
    if (i < contact_first_ || i >= contact_first_ + contacts_.size()) {
      contacts_ = {};
      contacts_ = reader_.contacts(i, count_from(i));
      contact_first_ = i;
    }
    return contacts_[i - contact_first_];
  }

 private:
  [[nodiscard]] std::size_t count_from(std::size_t i) const {
    return std::min(chunk_, times_.size() - i);
  }

  const TrajectoryReader& reader_;
  std::size_t chunk_;
  std::vector<double> times_;
  std::vector<Frame> frames_;
  std::size_t frame_first_ = 0;
  std::vector<ContactList> contacts_;
  std::size_t contact_first_ = 0;
};

}  // namespace

Observables extract_file(const std::filesystem::path& trajectory, const ExtractOptions& options,
                         std::size_t chunk_frames) {
  validate_options(options);
  const TrajectoryReader reader(trajectory);
  // The reader has checked shapes, radii and time order when it opened the
  // file: what validate_input() checks of an in-memory trajectory.
  Trajectory meta;
  meta.header = reader.header();
  meta.box = reader.box();
  meta.particles = reader.particles();
  meta.walls = reader.walls();
  meta.timing = reader.timing();
  RunInfo info = run_info(meta);
  info.source = trajectory.string();
  // As for an in-memory trajectory: empty lists everywhere mean "not recorded".
  bool have_contacts = false;
  for (std::size_t i = 0; i < reader.frame_count() && !have_contacts; ++i)
    have_contacts = reader.contact_count(i) > 0;
  FileFrames frames(reader, chunk_frames);
  return detail::extract_frames(meta, frames, info, options, have_contacts);
}

}  // namespace dembench::validation
