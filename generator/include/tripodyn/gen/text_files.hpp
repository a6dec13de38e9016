#pragma once
/// @file text_files.hpp
/// Output files written atomically (temp file in the same folder, then
/// rename), and the unified diff that `tripodyn-gen --check` prints.

#include <optional>
#include <string>

namespace tripodyn::gen {

/// Writes `text` to `path` through a temporary file and rename(); throws
/// std::runtime_error with the reason on failure, leaving `path` untouched.
void write_file_atomically(const std::string& path, const std::string& text);

std::optional<std::string> read_file(const std::string& path);

/// A unified diff (3 lines of context) from `before` to `after`; empty when equal.
std::string unified_diff(const std::string& before, const std::string& after, const std::string& before_label,
                         const std::string& after_label);

}  // namespace tripodyn::gen
