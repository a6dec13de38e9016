#pragma once
/// @file text_files.hpp
/// Output files written atomically (temp file in the same folder, then
/// rename), and the unified diff that `tripodyn-gen --check` prints.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tripodyn::gen {

/// Writes `text` to `path` through a temporary file and rename(); throws
/// std::runtime_error with the reason on failure, leaving `path` untouched.
void write_file_atomically(const std::string& path, const std::string& text);

/// All or nothing: writes every (path, text) to a temporary file beside its
/// path, and renames them into place only when all were written. Throws
/// std::runtime_error with the reason on failure, after removing the
/// temporaries; no path is touched unless every file could be written.
/// A file that already holds its text is not rewritten (its time stamp
/// stays, so a build does not recompile what did not change).
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

/// Why `dir` cannot be an output folder, or "" if it can: it exists and is
/// not a folder, a part of it is not a folder, it cannot be created or
/// written, or its name is too long for the file system.
std::string output_folder_problem(const std::string& dir);

/// Why `path` cannot be written as an output file, or "": it exists and is
/// not a regular file (a folder, a device), or its name is too long.
std::string output_file_problem(const std::string& path);

/// The offset of the first token `inf` or `nan` in C++ text, outside
/// comments and string literals and not after `::` or `.` (std::nan is
/// fine): a non-finite number printed into
/// generated code (which would not compile). The model names inf and nan
/// are reserved, so no other token is spelled so.
std::optional<std::size_t> non_finite_number(const std::string& cpp);

/// `text` safe inside a // comment and a "..." literal of generated code:
/// control characters become spaces, a trailing backslash is dropped.
std::string comment_safe(std::string text);

std::optional<std::string> read_file(const std::string& path);

/// What read_bounded_file() gives: the text, or why there is none.
struct BoundedRead {
  std::optional<std::string> text;
  std::string problem;  ///< "cannot open the file", "the file is too large (...)", a read error
};

/// Every input file of tripodyn-gen (model files, URDF) is read through
/// this: a regular file, a pipe, a device or /dev/stdin alike, in blocks,
/// stopping as soon as more than `limit` bytes have come (so /dev/zero is
/// refused after `limit` bytes, not read into memory until it fails).
/// `what` names the kind of file in the message ("a model file").
BoundedRead read_bounded_file(const std::string& path, std::size_t limit, const std::string& what);

/// A unified diff (3 lines of context) from `before` to `after`; empty when equal.
std::string unified_diff(const std::string& before, const std::string& after, const std::string& before_label,
                         const std::string& after_label);

}  // namespace tripodyn::gen
