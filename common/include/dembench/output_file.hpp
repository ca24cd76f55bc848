#pragma once
// How the suite writes a result (docs/design.md, "Outputs"): only a regular
// file, or nothing, is ever replaced; a result is never one of the inputs of
// the command that writes it; and a result gets its name only when it is
// complete, from a temporary file that belongs to one writer alone.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dembench {

// Throws Error, naming `what` (e.g. "-o" or "the report folder's index.html"),
// when `out` cannot take a result: an empty path; a directory; an existing
// file that is not a regular file (a device such as /dev/null, a FIFO, a
// socket), also behind a symbolic link; a link loop; a folder on the way that
// is not a folder; or the same file as one of `inputs` (compared after
// resolving links, `.` and `..`). Creates nothing, so a command can check
// every output before it starts its work.
void check_output_path(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs,
                       std::string_view what);

// Creates the parent folder of `target` and, in it, a new empty file named
// TARGET.PID-N.partial with O_EXCL, so no two processes (or writers in one
// process) ever share it. Returns its path.
std::filesystem::path create_partial_file(const std::filesystem::path& target);

// Renames `partial` over `target` in one step, after checking again that
// `target` is a regular file or absent; on failure removes `partial` and
// throws Error naming both.
void commit_partial_file(const std::filesystem::path& partial, const std::filesystem::path& target);

// The .partial files that writers of `target` left behind (killed runs).
std::vector<std::filesystem::path> partial_files_of(const std::filesystem::path& target);

// Writes `text` to a partial file beside `file` and commits it over `file`,
// so a reader never sees half a file; creates the parent folder. Throws Error
// naming the file when it cannot (disk full included).
void write_text_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace dembench
