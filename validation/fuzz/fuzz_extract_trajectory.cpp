// libFuzzer target, structure-aware: a valid trajectory (the real writer, the
// shipped quick shear case as /case) whose values the fuzz bytes perturb
// (times, radii, densities, kinds, materials, box, walls, timing), then raw
// HDF5 patches of single elements or extents the writer itself would refuse
// (contact pairs, offsets, kinds, dataset lengths). The file is read back
// and handed to the extractor: the reader's checks are what stand between a
// bad file and the extractor's arithmetic.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include "dembench/case.hpp"
#include "dembench/trajectory.hpp"
#include "dembench/validation/observables.hpp"
#include "fuzz_support.hpp"
#include "trajectory_sample.hpp"

namespace {

using dembench::Trajectory;

double pick_double(FuzzedDataProvider& fdp) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const double special[] = {0.0, -0.0, 1.0, -1.0, 1e-300, 5e-324, 1e300, -1e300, inf, -inf,
                                   std::numeric_limits<double>::quiet_NaN(), 2.5e-4, 0.01, 1e6};
  switch (fdp.ConsumeIntegralInRange(0, 2)) {
    case 0: return special[fdp.ConsumeIntegralInRange<std::size_t>(0, std::size(special) - 1)];
    case 1: return fdp.ConsumeFloatingPointInRange(-1.0, 1.0);
    default: return fdp.ConsumeFloatingPoint<double>();
  }
}

template <class V>
auto& pick(FuzzedDataProvider& fdp, V& v) {
  return v[fdp.ConsumeIntegralInRange<std::size_t>(0, v.size() - 1)];
}

// One value perturbation through the in-memory trajectory (the writer may refuse it).
void perturb(FuzzedDataProvider& fdp, Trajectory& t) {
  auto& p = t.particles;
  switch (fdp.ConsumeIntegralInRange(0, 11)) {
    case 0: if (!t.frames.empty()) pick(fdp, t.frames).time = pick_double(fdp); break;
    case 1: pick(fdp, p.radius) = pick_double(fdp); break;
    case 2: pick(fdp, p.density) = pick_double(fdp); break;
    case 3: pick(fdp, p.kind) = static_cast<dembench::ParticleKind>(fdp.ConsumeIntegralInRange(0, 3)); break;
    case 4: pick(fdp, p.material) = fdp.ConsumeIntegral<std::int32_t>(); break;
    case 5: t.box.lx = pick_double(fdp); break;
    case 6: t.box.y_max = pick_double(fdp); break;
    case 7: if (!t.walls.empty()) pick(fdp, t.walls).time = pick_double(fdp); break;
    case 8: if (!t.walls.empty()) pick(fdp, t.walls).top_force.y() = pick_double(fdp); break;
    case 9: t.timing.dt = pick_double(fdp); break;
    case 10:
      if (!t.frames.empty()) pick(fdp, pick(fdp, t.frames).position)[fdp.ConsumeIntegralInRange(0, 2)] = pick_double(fdp);
      break;
    default: if (fdp.ConsumeBool()) t.walls.clear(); else t.frames.resize(fdp.ConsumeIntegralInRange<std::size_t>(0, t.frames.size())); break;
  }
}

struct RawTarget {
  const char* name;
  bool integer;
};
constexpr RawTarget kRawTargets[] = {
    {"particles/id", true},      {"particles/kind", true},   {"particles/material", true},
    {"particles/radius", false}, {"contacts/pair", true},     {"contacts/offset", true},
    {"frames/time", false},      {"frames/position", false}, {"walls/time", false},
    {"walls/top_force", false},
};

// One element of a dataset set to a fuzz value, or (chunked datasets) its length changed.
void raw_patch(FuzzedDataProvider& fdp, hid_t file) {
  const RawTarget& tg = kRawTargets[fdp.ConsumeIntegralInRange<std::size_t>(0, std::size(kRawTargets) - 1)];
  const hid_t ds = H5Dopen2(file, tg.name, H5P_DEFAULT);
  if (ds < 0) return;
  const hid_t space = H5Dget_space(ds);
  hsize_t dims[3] = {0, 0, 0};
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank >= 1 && rank <= 3 && H5Sget_simple_extent_dims(space, dims, nullptr) >= 0) {
    if (fdp.ConsumeBool()) {
      dims[0] = fdp.ConsumeIntegralInRange<hsize_t>(0, dims[0] + 3);
      (void)H5Dset_extent(ds, dims);  // fails on contiguous datasets, which is fine
    } else {
      hsize_t total = 1;
      for (int d = 0; d < rank; ++d) total *= dims[d];
      if (total > 0) {
        hsize_t idx = fdp.ConsumeIntegralInRange<hsize_t>(0, total - 1);
        hsize_t coord[3];
        for (int d = rank - 1; d >= 0; --d) {
          coord[d] = idx % dims[d];
          idx /= dims[d];
        }
        (void)H5Sselect_elements(space, H5S_SELECT_SET, 1, coord);
        const hid_t mem = H5Screate(H5S_SCALAR);
        const std::int64_t iv = fdp.ConsumeIntegral<std::int64_t>();
        const double dv = pick_double(fdp);
        (void)(tg.integer ? H5Dwrite(ds, H5T_NATIVE_INT64, mem, space, H5P_DEFAULT, &iv)
                          : H5Dwrite(ds, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, &dv));
        H5Sclose(mem);
      }
    }
  }
  H5Sclose(space);
  H5Dclose(ds);
}

void raw_patches(FuzzedDataProvider& fdp, const std::filesystem::path& path) {
  const int count = fdp.ConsumeIntegralInRange(0, 3);
  if (count == 0) return;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) return;
  for (int k = 0; k < count; ++k) raw_patch(fdp, file);
  H5Fclose(file);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const dembench::Case base =
      dembench::load_case(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml");
  static const std::filesystem::path file = dembench::fuzz::scratch_dir() / "extract.h5";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  FuzzedDataProvider fdp(data, size);
  const auto frames = fdp.ConsumeIntegralInRange<std::size_t>(0, 5);
  Trajectory t = dembench::fuzz::sample_trajectory(base, frames, fdp.ConsumeBool());
  const int edits = fdp.ConsumeIntegralInRange(0, 12);
  for (int k = 0; k < edits; ++k) perturb(fdp, t);
  dembench::fuzz::expect_only_dembench_errors([&] {
    std::filesystem::remove(file);
    dembench::write_trajectory(file, t);
    raw_patches(fdp, file);
    const Trajectory back = dembench::read_trajectory(file);
    (void)dembench::validation::extract(back);
  });
  return 0;
}
