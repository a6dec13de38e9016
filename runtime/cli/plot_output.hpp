#pragma once
/// @file plot_output.hpp
/// Every table and plot the analysis commands write: CSV tables and PNG
/// plots (gnuplot), each written to a temporary next to the target and
/// renamed, so a target is never half-written, and all with the same
/// permissions (output_mode(), cli_common.hpp).
///
/// Strings reach gnuplot only as data: a title, label or file name goes
/// into a script through gnuplot_string() or gnuplot_file(), a double-quoted
/// literal in which every byte other than a letter, a digit or a blank is
/// an octal escape. Nothing of the text is then gnuplot syntax: no quote
/// ends the literal, no backquote runs a command (gnuplot substitutes
/// backquotes in double-quoted strings before it reads the escapes), no '@'
/// expands a macro, no newline starts a command. gnuplot runs by
/// posix_spawnp with an argument vector (no shell), and write_png refuses a
/// script holding a backquote or an '@' at all.

#include <string>
#include <string_view>
#include <vector>

namespace tripodyn::cli {

/// A table: header names and rows of numbers (every row as long as the header).
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Rows separated by blank lines after these row indices (gnuplot's blocks: one curve or grid line each).
  std::vector<std::size_t> block_ends;
  /// Empty: every value must be finite (a NaN or infinity is an error, nothing written). Otherwise what an
  /// empty cell means (e.g. "not computed at this sample"): a non-finite value is written as an empty cell.
  std::string empty_cell_means;
};

/// Writes `table` to `path` (shortest round-trip numbers). Throws RuntimeFailure for a non-finite value the
/// table does not allow (naming the file, row and column), std::runtime_error on I/O failure.
void write_csv(const std::string& path, const CsvTable& table);

/// Renders a PNG with gnuplot: `body` is the script after the terminal and
/// output lines (title, labels, plot commands, reading the CSVs it needs),
/// every string in it from gnuplot_string() or gnuplot_file().
/// Throws std::runtime_error if gnuplot is missing or fails (its stderr in the message).
void write_png(const std::string& path, const std::string& body, int width = 900, int height = 650);

/// `text` as a gnuplot string literal that is data only (see the file comment). A NUL byte is dropped.
std::string gnuplot_string(std::string_view text);

/// A file name as a gnuplot string literal: gnuplot_string of the path, with "./" before a relative path so
/// that none of gnuplot's special names ('<command', '|command', '-', '+', '$datablock') can be meant.
std::string gnuplot_file(std::string_view path);

/// A coordinate name in gnuplot's enhanced text as the thesis writes it:
/// phi0 -> {/Symbol f}_0, theta2c -> {/Symbol q}_{2c}; other names unchanged.
std::string gnuplot_symbol(const std::string& name);

/// An angle in enhanced text: {/Symbol p}/6 for pi/6 and the like (k pi/n, n <= 12), else the number.
std::string gnuplot_angle(double x);

}  // namespace tripodyn::cli
