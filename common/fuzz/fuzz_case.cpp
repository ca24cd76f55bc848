// libFuzzer target: the case reader (parse and validate, then the derived
// quantities every engine uses) on arbitrary text. Seeds: cases/**/*.toml and
// common/tests/invalid_cases/*.toml (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dembench/case.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dembench::fuzz::expect_only_dembench_errors([&] {
    const dembench::Case c = dembench::parse_case(text, "fuzz.toml");
    // A case that validates must also derive: dt, masses and the step count
    // are what the engines are handed.
    (void)dembench::derive(c);
  });
  return 0;
}
