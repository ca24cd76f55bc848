#pragma once
// The --engines option of campaign, bench and verify, parsed one way.
#include <map>
#include <string>
#include <vector>

namespace dembench::cli {

// "reference,liggghts" -> {"reference", "liggghts"}; empty items dropped.
std::vector<std::string> split_engine_list(const std::string& list);

// Every registered engine that is installed and runnable; each skipped one
// is named on stderr with its reason, prefixed by `command`.
std::vector<std::string> installed_engines(const std::string& command);

// Every registered engine's own contact law (its first declared), for the
// report's law / implementation decomposition (docs/contact_laws.md).
std::map<std::string, std::string> own_contact_laws();

}  // namespace dembench::cli
