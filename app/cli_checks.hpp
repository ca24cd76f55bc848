#pragma once
// The command line's own checks, with messages a user can act on: CLI11's
// stock validators print "Value 0 not in range 0.000000 to 1797…" and call a
// symbolic link loop "does not exist".
#include <CLI/CLI.hpp>

namespace dembench::cli {

// A finite number > 0 (an integer option accepts only integers, by its type).
CLI::Validator positive();
// A finite number >= 0.
CLI::Validator non_negative();
// An integer in [lo, hi].
CLI::Validator integer_in(long long lo, long long hi);
// An existing, readable regular file (or a link to one); says which of
// "no such file", "a folder", "a link loop", "not readable" it is.
CLI::Validator existing_file();
// An existing folder.
CLI::Validator existing_folder();
// A folder to create or fill: absent, or an existing folder (not a file).
CLI::Validator output_folder();

}  // namespace dembench::cli
