// An engine of one's own, checked by dembench's conformance suite: the
// binary-collision claims (dembench/conformance_suite.hpp) on every case of
// the installed cases/collisions, for the engine registered here alone.
#include <filesystem>
#include <memory>
#include <string>

#include "dembench/conformance_suite.hpp"
#include "dembench/engine.hpp"

namespace {

// A stand-in for a real engine: reference_dem behind this project's own
// Engine class. A real one would launch its program in options.work_dir and
// convert what it wrote into the common trajectory (dembench/trajectory.hpp)
// at `out`; capabilities() says what it can run, for the suite to ask.
class PluginEngine final : public dembench::Engine {
 public:
  [[nodiscard]] std::string name() const override { return "plugin"; }
  [[nodiscard]] dembench::Availability probe() const override { return inner_->probe(); }
  [[nodiscard]] dembench::Capabilities capabilities() const override {
    dembench::Capabilities c = inner_->capabilities();
    c.engine = name();
    c.reference_baseline = false;  // so the suite compares it with reference_dem
    return c;
  }
  dembench::RunResult run(const dembench::Case& c, const dembench::State& state,
                          const std::filesystem::path& out, const dembench::RunOptions& options) override {
    return inner_->run(c, state, out, options);
  }

 private:
  std::unique_ptr<dembench::Engine> inner_ = dembench::make_engine("reference");
};

}  // namespace

int main(int argc, char** argv) {
  dembench::register_engine({"plugin", "reference_dem wrapped by examples/engine_plugin",
                             [] { return std::make_unique<PluginEngine>(); }});
  return dembench::run_conformance_suite(argc, argv, {{"plugin"}, DEMBENCH_DATA_DIR});
}
