// libFuzzer target: the campaign expander. load_campaign takes a path and
// resolves campaign.base against it, so each input is written as
// campaigns/fuzz.toml in a scratch tree that holds copies of the shipped base
// cases at their real relative places ("quick_base.toml", "../shear_paper.toml").
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "dembench/campaign.hpp"
#include "fuzz_support.hpp"

namespace fs = std::filesystem;

namespace {

fs::path campaign_file() {
  static const fs::path file = [] {
    const fs::path root = dembench::fuzz::scratch_dir() / "cases";
    const fs::path src = fs::path(DEMBENCH_SOURCE_DIR) / "cases";
    fs::create_directories(root / "campaigns");
    for (const char* f : {"shear_quick.toml", "shear_paper.toml"})
      fs::copy_file(src / f, root / f, fs::copy_options::overwrite_existing);
    for (const auto& entry : fs::directory_iterator(src / "campaigns"))
      if (entry.path().filename().string().find("_base") != std::string::npos)
        fs::copy_file(entry.path(), root / "campaigns" / entry.path().filename(),
                      fs::copy_options::overwrite_existing);
    return root / "campaigns" / "fuzz.toml";
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path file = campaign_file();
  dembench::fuzz::write_bytes(file, {reinterpret_cast<const char*>(data), size});
  dembench::fuzz::expect_only_dembench_errors([&] {
    (void)dembench::is_campaign_file(file);
    const dembench::Campaign camp = dembench::load_campaign(file);
    for (const auto& job : camp.jobs) (void)job.runs_on("reference");
  });
  return 0;
}
