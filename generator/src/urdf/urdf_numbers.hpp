#pragma once
/// @file urdf/urdf_numbers.hpp
/// Numbers written into URDF and model files by the importer and exporter.
#include <fmt/format.h>

#include <string>

namespace tripodyn::gen::urdf_detail {

/// The shortest text that reads back as the same double (decimal literals are exact in both formats).
inline std::string number_text(double v) { return v == 0 ? "0" : fmt::format("{}", v); }

}  // namespace tripodyn::gen::urdf_detail
