// The XDMF sidecar (docs/trajectory_schema.md, "ParaView"): written beside
// every closed trajectory, naming datasets that exist in the .h5 with the
// shapes the XML declares, and the .h5 by its bare file name.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "dembench/trajectory.hpp"
#include "dembench/trajectory_xdmf.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

fs::path scratch_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dembench_xdmf_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Trajectory synthetic(std::size_t n, std::size_t frames) {
  Trajectory t;
  t.header.engine = "test";
  t.particles.material_names = {"glass", "steel"};
  for (std::size_t i = 0; i < n; ++i) {
    t.particles.id.push_back(static_cast<std::int64_t>(i));
    t.particles.kind.push_back(static_cast<ParticleKind>(i % 4));
    t.particles.radius.push_back(0.001);
    t.particles.density.push_back(2500.0);
    t.particles.material.push_back(static_cast<std::int32_t>(i % 2));
  }
  for (std::size_t f = 0; f < frames; ++f) {
    Frame fr;
    fr.time = 0.25 * static_cast<double>(f);
    fr.position.assign(n, Vec3(0.1, 0.2, 0.3));
    fr.velocity.assign(n, Vec3::Zero());
    fr.angular_velocity.assign(n, Vec3::Zero());
    t.frames.push_back(fr);
  }
  return t;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The dims of `dataset` in `h5`, or empty when it is not there.
std::vector<hsize_t> dataset_dims(const fs::path& h5, const std::string& dataset) {
  std::vector<hsize_t> dims;
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return dims;
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  if (d >= 0) {
    const hid_t s = H5Dget_space(d);
    dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, dims.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
  }
  H5Fclose(f);
  return dims;
}

std::string joined(const std::vector<hsize_t>& dims) {
  std::string s;
  for (const auto d : dims) {
    if (!s.empty()) s += ' ';
    s += std::to_string(d);
  }
  return s;
}

}  // namespace

TEST(TrajectoryXdmf, EveryHdfItemNamesADatasetOfTheDeclaredShape) {
  const fs::path dir = scratch_dir("shapes");
  write_trajectory(dir / "run.h5", synthetic(6, 4));
  ASSERT_TRUE(fs::exists(dir / "run.xdmf"));
  const std::string x = read_text(dir / "run.xdmf");
  const std::regex item(R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*Format="HDF">([^:<]+):([^<]+)</DataItem>)re");
  std::map<std::string, int> seen;
  for (auto it = std::sregex_iterator(x.begin(), x.end(), item); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    EXPECT_EQ(m[2].str(), "run.h5") << "the .h5 by its bare file name";
    EXPECT_EQ(joined(dataset_dims(dir / "run.h5", m[3].str())), m[1].str()) << m[3].str();
    ++seen[m[3].str()];
  }
  for (const char* d : {"/frames/position", "/frames/velocity", "/frames/angular_velocity",
                        "/particles/radius", "/particles/kind", "/particles/material", "/particles/id"})
    EXPECT_EQ(seen[d], 4) << d << ": one reference per frame";
}

TEST(TrajectoryXdmf, OneTimedPolyvertexGridPerFrameWithEveryAttribute) {
  const fs::path dir = scratch_dir("grids");
  write_trajectory(dir / "run.h5", synthetic(6, 4));
  const std::string x = read_text(dir / "run.xdmf");
  EXPECT_EQ(count(x, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(count(x, "TopologyType=\"Polyvertex\" NumberOfElements=\"6\""), 4u);
  for (const char* t : {"\"0\"", "\"0.25\"", "\"0.5\"", "\"0.75\""})
    EXPECT_EQ(count(x, std::string("<Time Value=") + t), 1u) << t;
  for (const char* a : {"radius", "kind", "material", "id", "velocity", "angular_velocity"})
    EXPECT_EQ(count(x, std::string("<Attribute Name=\"") + a + "\""), 4u) << a;
  // Frame 3's slab: start (3, 0, 0), stride 1, count (1, N, 3).
  EXPECT_NE(x.find(">3 0 0 1 1 1 1 6 3</DataItem>"), std::string::npos);
  EXPECT_EQ(x.find(dir.string()), std::string::npos) << "no absolute path: the pair can be moved";
}

TEST(TrajectoryXdmf, AFileNameWithXmlCharactersIsEscaped) {
  const fs::path dir = scratch_dir("escape");
  write_trajectory(dir / "a&b<c>.h5", synthetic(2, 1));
  const std::string x = read_text(dir / "a&b<c>.xdmf");
  EXPECT_NE(x.find(">a&amp;b&lt;c&gt;.h5:/frames/position<"), std::string::npos);
  EXPECT_EQ(x.find("a&b"), std::string::npos);
}

TEST(TrajectoryXdmf, AnUnclosedWriterLeavesNoSidecar) {
  const fs::path dir = scratch_dir("unclosed");
  {
    const Trajectory t = synthetic(2, 1);
    TrajectoryWriter w(dir / "run.h5", t.header, t.box, t.particles);
    w.append_frame(t.frames[0]);
  }
  EXPECT_FALSE(fs::exists(dir / "run.xdmf"));
}

TEST(TrajectoryXdmf, TheSidecarNeverReplacesTheTrajectory) {
  EXPECT_EQ(xdmf_sidecar_path("out/run.h5"), fs::path("out/run.xdmf"));
  EXPECT_EQ(xdmf_sidecar_path("state"), fs::path("state.xdmf"));
  EXPECT_EQ(xdmf_sidecar_path("odd.xdmf"), fs::path("odd.xdmf.xdmf"));
}
