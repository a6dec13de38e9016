#pragma once
/// @file urdf/urdf_numbers.hpp
/// Numbers written into URDF and model files by the importer and exporter.
#include <fmt/format.h>

#include <initializer_list>
#include <string>

namespace tripodyn::gen::urdf_detail {

/// The shortest text that reads back as the same double (decimal literals are exact in both formats).
inline std::string number_text(double v) { return v == 0 ? "0" : fmt::format("{}", v); }

/// Several numbers so, with `separator` between them: "1 0 -0.5", "0.1, 0, 0.2".
inline std::string numbers_text(std::initializer_list<double> values, const char* separator) {
  std::string text;
  for (const double v : values) text += (text.empty() ? "" : separator) + number_text(v);
  return text;
}

}  // namespace tripodyn::gen::urdf_detail
