#pragma once
/// @file plot_output.hpp
/// Outputs of the analysis commands: CSV tables and PNG plots (gnuplot),
/// each written to a temporary next to the target and renamed, so a target
/// is never half-written.

#include <string>
#include <vector>

namespace tripodyn::cli {

/// A table: header names and rows of numbers (every row as long as the header).
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Rows separated by blank lines after these row indices (gnuplot's blocks: one curve or grid line each).
  std::vector<std::size_t> block_ends;
};

/// Writes `table` to `path` (shortest round-trip numbers); throws on I/O failure.
void write_csv(const std::string& path, const CsvTable& table);

/// Renders a PNG with gnuplot: `body` is the script after the terminal and
/// output lines (title, labels, plot commands, reading the CSVs it needs).
/// Throws std::runtime_error if gnuplot is missing or fails (its stderr in the message).
void write_png(const std::string& path, const std::string& body, int width = 900, int height = 650);

/// A file name as a gnuplot string literal ('...' with quotes escaped).
std::string gnuplot_quote(const std::string& s);

/// A coordinate name in gnuplot's enhanced text as the thesis writes it:
/// phi0 -> {/Symbol f}_0, theta2c -> {/Symbol q}_{2c}; other names unchanged.
std::string gnuplot_symbol(const std::string& name);

/// An angle in enhanced text: {/Symbol p}/6 for pi/6 and the like (k pi/n, n <= 12), else the number.
std::string gnuplot_angle(double x);

}  // namespace tripodyn::cli
