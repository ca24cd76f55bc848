#include <fmt/format.h>

#include "dembench/engine.hpp"
#include "dembench/engine_factories.hpp"
#include "dembench/error.hpp"

namespace dembench {

namespace {
std::vector<EngineInfo>& registry() {
  static std::vector<EngineInfo> engines{
      {"reference", "reference_dem, the suite's own engine (in process)", make_reference_engine},
      {"liggghts", "LIGGGHTS-PUBLIC 3.8 (Debian package liggghts)", make_liggghts_engine},
      {"yade", "YADE 2023.02a (Debian package yade)", make_yade_engine},
      {"lammps", "LAMMPS 29Sep2021 with GRANULAR (Debian package lammps)", make_lammps_engine},
  };
  return engines;
}
}  // namespace

const std::vector<EngineInfo>& engine_registry() { return registry(); }

void register_engine(EngineInfo info) {
  if (info.name.empty() || !info.factory)
    throw EngineError("register_engine() was given an engine without a name or a factory; both are needed.");
  for (const auto& e : registry())
    if (e.name == info.name)
      throw EngineError(fmt::format("An engine named '{}' is registered already; give yours another name.",
                                    info.name));
  registry().push_back(std::move(info));
}

std::unique_ptr<Engine> make_engine(const std::string& name) {
  std::string known;
  for (const auto& info : engine_registry()) {
    if (info.name == name) return info.factory();
    known += (known.empty() ? "" : ", ") + info.name;
  }
  throw EngineError(fmt::format("Unknown engine '{}'; the registered engines are: {}.", name, known));
}

Capabilities engine_capabilities(const std::string& name) { return make_engine(name)->capabilities(); }

std::string reference_engine_name() {
  for (const auto& info : engine_registry())
    if (info.factory()->capabilities().reference_baseline) return info.name;
  return {};
}

}  // namespace dembench
