#include <fmt/format.h>

#include "cli_common.hpp"
#include "model_registry.hpp"

namespace tripodyn::cli {

// ---------------------------------------------------------------------------
// Model helpers (non-virtual) and --param parsing
// ---------------------------------------------------------------------------

std::vector<std::string> Model::coordinate_names() const {
  std::vector<std::string> v;
  for (const auto& c : coordinates()) v.push_back(c.name);
  return v;
}

std::vector<std::string> Model::contact_names() const {
  std::vector<std::string> v;
  for (const auto& c : contacts()) v.push_back(c.name);
  return v;
}

int Model::find_contact(std::string_view n) const {
  const auto& c = contacts();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c[k].name == n) return static_cast<int>(k);
  return -1;
}

int Model::find_coordinate(std::string_view n) const {
  const auto& c = coordinates();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c[k].name == n) return static_cast<int>(k);
  return -1;
}

int Model::single_passive_coordinate(std::string_view command) const {
  const std::vector<int>& passive = passive_coordinates();
  if (passive.size() == 1) return passive[0];
  if (passive.empty())
    throw UsageError(fmt::format("{}: model {} has no passive coordinate (its model file declares none under "
                                 "'passive'); this analysis needs exactly one",
                                 command, name()));
  std::string names;
  for (int i : passive) names += (names.empty() ? "" : ", ") + coordinates()[static_cast<std::size_t>(i)].name;
  throw UsageError(fmt::format("{}: model {} has {} passive coordinates ({}); this analysis needs exactly one", command,
                               name(), passive.size(), names));
}

void Model::set_parameter(ParameterValues& values, std::string_view n, double value) const {
  std::vector<std::string> runtime;
  std::size_t index = 0;
  for (const auto& p : parameters()) {
    if (p.baked) {
      if (p.name == n)
        throw UsageError(fmt::format(
            "--param {}: parameter '{}' of model {} is baked into the generated code (value {}) and cannot be set at "
            "run time; to make it a runtime parameter, remove `baked: true` from it in its model file {} and regenerate "
            "(rebuild)",
            n, n, name(), p.value_text, model_file()));
      continue;
    }
    if (p.name == n) {
      // a parameter its model file documents as a mass or an inertia: negative is no physical body
      const bool mass_like = p.doc.find("mass") != std::string::npos || p.doc.find("inertia") != std::string::npos;
      if (mass_like && value < 0.0)
        throw UsageError(fmt::format("--param {}: {} is negative, but '{}' is a {} of model {} (must be >= 0)", n,
                                     value, n, p.doc, name()));
      values.at(index) = value;
      return;
    }
    runtime.push_back(p.name);
    ++index;
  }
  throw UsageError(fmt::format("--param: model {} has no parameter '{}' (runtime parameters: {})", name(), n,
                               runtime.empty() ? std::string("none") : join(runtime)));
}

Eigen::VectorXd Model::parse_coordinates(std::string_view text, std::string_view option) const {
  const std::vector<double> v = parse_numbers(text, option);
  if (static_cast<int>(v.size()) != nq())
    throw UsageError(fmt::format("{}: expected {} comma-separated values ({}) for model {}, got {}", option, nq(),
                                 join(coordinate_names()), name(), v.size()));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

ParameterValues parse_parameters(const Model& model, const std::vector<std::string>& items) {
  ParameterValues values = model.default_parameters();
  for (const std::string& item : items)
    for (const std::string& assignment : parse_names(item, "--param")) {
      const auto eq = assignment.find('=');
      if (eq == std::string::npos || eq == 0)
        throw UsageError(fmt::format("--param: expected NAME=VALUE, got '{}'", assignment));
      std::string n = assignment.substr(0, eq);
      while (!n.empty() && n.back() == ' ') n.pop_back();
      const double v = parse_number(std::string_view(assignment).substr(eq + 1), "--param " + n);
      model.set_parameter(values, n, v);
    }
  return values;
}

}  // namespace tripodyn::cli
