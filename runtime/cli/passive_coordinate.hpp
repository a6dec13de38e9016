#pragma once
/// @file passive_coordinate.hpp
/// The one passive coordinate an analysis command needs (the model file's
/// `passive`), or a usage error saying what the model has instead.

#include <fmt/format.h>

#include <string_view>

#include "cli_common.hpp"

namespace tripodyn::cli {

template <class M>
int single_passive_coordinate(std::string_view command) {
  if constexpr (M::passive_coordinates.size() == 1) {
    return M::passive_coordinates[0];
  } else {
  if (M::passive_coordinates.empty())
    throw UsageError(fmt::format("{}: model {} has no passive coordinate (its model file declares none under "
                                 "'passive'); this analysis needs exactly one",
                                 command, M::name));
  std::string names;
  for (int i : M::passive_coordinates)
    names += (names.empty() ? "" : ", ") + std::string(M::coordinate_names[static_cast<std::size_t>(i)]);
  throw UsageError(fmt::format("{}: model {} has {} passive coordinates ({}); this analysis needs exactly one", command,
                               M::name, M::passive_coordinates.size(), names));
  }
}

}  // namespace tripodyn::cli
