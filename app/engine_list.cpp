#include "engine_list.hpp"

#include <fmt/format.h>

#include <sstream>

#include "dembench/engine.hpp"

namespace dembench::cli {

std::vector<std::string> split_engine_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<std::string> installed_engines(const std::string& command) {
  std::vector<std::string> out;
  for (const auto& info : engine_registry()) {
    const auto a = info.factory()->probe();
    if (a.found && a.runnable) out.push_back(info.name);
    else fmt::print(stderr, "{}: skipping {}: {}\n", command, info.name, a.reason.empty() ? "not runnable" : a.reason);
  }
  return out;
}

std::map<std::string, std::string> own_contact_laws() {
  std::map<std::string, std::string> out;
  for (const auto& info : engine_registry()) out[info.name] = info.factory()->capabilities().own_law();
  return out;
}

}  // namespace dembench::cli
