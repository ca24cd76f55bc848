#pragma once
// The case and campaign readers use the suite's one typed TOML reader under
// their historical names.
#include "dembench/toml_reader.hpp"

namespace dembench::detail {
using toml_reader::at_least;
using toml_reader::closest;
using toml_reader::in_open;
using toml_reader::in_closed;
using toml_reader::in_open_closed;
using toml_reader::non_negative;
using toml_reader::ParseContext;
using toml_reader::positive;
using toml_reader::Rule;
using toml_reader::Section;
}  // namespace dembench::detail
