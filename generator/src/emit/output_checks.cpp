// The derived dynamics evaluated in double precision, straight down the
// program of temporaries (linear in its size), at the default parameters.

#include "tripodyn/gen/output_checks.hpp"

#include <cmath>

#include "parse/model_reader.hpp"

namespace tripodyn::gen {

std::string non_finite_output(const DerivedModel& model) {
  std::string first;
  for (int sample = 0; sample < 2; ++sample) {
    std::map<GiNaC::ex, double, GiNaC::ex_is_less> values;
    for (const auto& p : model.spec.parameters) values[p.symbol] = detail::numeric_value(p.value, {});
    for (const auto& [symbol, v] : model.mount_values()) values[symbol] = v;  // repeated legs' mounts
    const auto& in = model.tree.in;
    for (std::size_t k = 0; k < in.q.size(); ++k) {
      const double q = 0.3 + 0.1 * static_cast<double>(k) + 0.9 * sample;
      values[in.q[k]] = q;
      if (k < in.qd.size()) values[in.qd[k]] = 0.5 - 0.2 * sample;
      if (k < in.qdd.size()) values[in.qdd[k]] = 0.7 + 0.1 * sample;
      if (k < in.trig_of_coordinate.size() && in.trig_of_coordinate[k] >= 0) {
        const auto t = static_cast<std::size_t>(in.trig_of_coordinate[k]);
        values[in.s[t]] = std::sin(q);
        values[in.c[t]] = std::cos(q);
      }
    }
    for (const auto& d : model.program.definitions()) values[d.name] = detail::numeric_value(d.value, values);
    std::string why;
    for (const auto& f : model.functions)
      for (const auto& [name, e] : f.outputs)
        if (why.empty() && !std::isfinite(detail::numeric_value(e, values)))
          why = f.name + " " + name + " is " + std::to_string(detail::numeric_value(e, values));
    if (why.empty()) return "";
    if (first.empty()) first = why;
  }
  return first;
}

}  // namespace tripodyn::gen
