// libFuzzer target: the criteria reader (validation/src/criteria.cpp) on
// arbitrary text; a criteria set that loads is then queried the way the checks
// query it. Seed: validation/criteria.toml (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dembench/validation/criteria.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dembench::fuzz::expect_only_dembench_errors([&] {
    const auto criteria = dembench::validation::parse_criteria(text, "fuzz_criteria.toml");
    for (const auto& [id, c] : criteria.items) {
      for (const auto& [key, value] : c.numbers) (void)c.number(key);
      for (const auto& [key, list] : c.number_lists) (void)c.number_list(key);
      for (const auto& [key, list] : c.string_lists) (void)c.string_list(key);
      (void)criteria.at(id);
    }
  });
  return 0;
}
