// tripodyn impact MODEL --q .. --qd .. --contacts NAME,.. [--e E] [--param NAME=VALUE].. [--json]
//
// The impact map with resolution of the contact set (runtime impact.hpp,
// resolve_impact): the candidate feet are those in contact at the impact
// instant; the runtime finds the largest consistent subset S that takes an
// impulse, and classifies the outcome as a row of thesis Table 3.8. JSON:
//   {"model", "e", "contacts", "qd_plus", "impulse": {NAME: [x, y, z]},
//    "contacts_after", "kinetic_before", "kinetic_after",
//    "table_3_8": {"row", "description"}, "impacting", "active"
//    [, "pinned_contacts"]}
// A model rooted at a pinned foot (tripod12, foot A) lists that foot in
// "pinned_contacts" and in "contacts_after"; it takes no impulse of the
// impact map (its reaction is internal to the reduced coordinates).

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "cli_common.hpp"
#include "model_registry.hpp"

namespace tripodyn::cli {

namespace {

class ImpactCommand final : public Command {
 public:
  explicit ImpactCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("impact", "Impact map at a contact set (thesis eq. 2.22/3.28) with Table 3.8 outcome");
    app_->footer(
        "The runtime finds the largest subset of the contacts that takes non-negative normal impulses and leaves\n"
        "no foot moving into the ground; exit code 3 if there is none or D is singular at q.");
    app_->add_option("model", model_, "Model name (see tripodyn list)")->type_name("MODEL")->required();
    app_->add_option("--q", q_, "Coordinates at the impact, comma-separated (nq values)")
        ->type_name("V1,V2,..")
        ->required();
    app_->add_option("--qd", qd_, "Velocities just before the impact")->type_name("V1,V2,..")->required();
    app_->add_option("--contacts", contacts_, "Feet in contact at the impact instant, comma-separated")
        ->type_name("NAME,..")
        ->required();
    app_->add_option("--e", e_, "Normal restitution coefficient in [0, 1] (0: eq. 3.28)")
        ->type_name("NUM")
        ->capture_default_str();
    add_parameter_option(*app_, params_);
    app_->add_flag("--json", json_, "Print JSON instead of text");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const Model& m = find_model(model_);
    const ParameterValues p = parse_parameters(m, params_);
    const ImpactRequest req = request(m);
    const ImpactOutcome r = m.impact(p, req);
    if (!r.ok) {
      std::cerr << fmt::format("tripodyn impact: no impact result for model {} at contacts {}: {} (status: {})\n",
                               m.name(), contacts_, r.reason, r.status);
      return exit_runtime;
    }
    if (r.consistent_sets > 1)
      std::cerr << fmt::format(
          "tripodyn impact: warning: {} consistent contact sets of the same size; reporting the first one\n",
          r.consistent_sets);
    const nlohmann::ordered_json j = result_json(m, req, r);
    require_finite(j, fmt::format("impact {}", m.name()));  // the table shows the same numbers
    if (json_)
      std::cout << j.dump() << "\n";
    else
      print_table(m, req, r);
    return exit_ok;
  }

 private:
  /// The state, restitution and candidate contacts (the pinned ones implicit), each checked.
  ImpactRequest request(const Model& m) const {
    ImpactRequest req;
    req.q = m.parse_coordinates(q_, "--q");
    req.qd = m.parse_coordinates(qd_, "--qd");
    req.e = parse_number(e_, "--e");
    if (!(req.e >= 0.0 && req.e <= 1.0))
      throw UsageError(fmt::format("--e: the restitution coefficient must be in [0, 1], got {}", e_));
    const auto& pinned = m.pinned_contacts();
    std::vector<std::string> given;
    for (const std::string& n : parse_names(contacts_, "--contacts")) {
      if (std::find(given.begin(), given.end(), n) != given.end())
        throw UsageError(fmt::format("--contacts: '{}' is listed twice", n));
      given.push_back(n);
      if (std::find(pinned.begin(), pinned.end(), n) != pinned.end()) continue;  // implicit anyway
      const int k = m.find_contact(n);
      if (k < 0) {
        std::string valid = join(m.contact_names());
        if (!pinned.empty())
          valid += fmt::format("; {} {} pinned and always in contact", join(pinned),
                               pinned.size() == 1 ? "is" : "are");
        throw UsageError(
            fmt::format("--contacts: unknown contact '{}' for model {} (its contacts: {})", n, m.name(), valid));
      }
      req.contacts.push_back(k);
    }
    std::sort(req.contacts.begin(), req.contacts.end());
    return req;
  }

  /// Names of the contacts `idx` (after the pinned ones if `with_pinned`).
  static std::vector<std::string> names_of(const Model& m, const std::vector<int>& idx, bool with_pinned) {
    std::vector<std::string> v;
    if (with_pinned) v = m.pinned_contacts();
    for (int k : idx) v.push_back(m.contacts()[static_cast<std::size_t>(k)].name);
    return v;
  }

  static nlohmann::ordered_json result_json(const Model& m, const ImpactRequest& req, const ImpactOutcome& r) {
    const auto& cn = m.contacts();
    nlohmann::ordered_json j;
    j["model"] = std::string(m.name());
    j["e"] = req.e;
    j["contacts"] = names_of(m, req.contacts, true);
    j["qd_plus"] = to_json(r.qd_plus);
    j["impulse"] = nlohmann::ordered_json::object();
    for (const auto& [k, lam] : r.impulse) j["impulse"][cn[static_cast<std::size_t>(k)].name] = to_json(lam);
    j["contacts_after"] = names_of(m, r.contacts_after, true);
    j["kinetic_before"] = r.kinetic_before;
    j["kinetic_after"] = r.kinetic_after;
    j["table_3_8"] = {{"row", r.table_row}, {"description", r.table_description}};
    j["impacting"] = names_of(m, r.impacting, false);
    j["active"] = names_of(m, r.active, false);
    if (!m.pinned_contacts().empty()) j["pinned_contacts"] = m.pinned_contacts();
    return j;
  }

  static void print_table(const Model& m, const ImpactRequest& req, const ImpactOutcome& r) {
    const auto& cn = m.contacts();
    const auto coord = m.coordinate_names();
    std::cout << fmt::format("impact of model {} at contacts {{{}}}, e = {}\n", m.name(),
                             join(names_of(m, req.contacts, true)), req.e);
    std::string head = fmt::format("  {:<9}", "");
    for (const auto& n : coord) head += fmt::format("{:>14}", n);
    std::cout << head << "\n";
    std::string before = fmt::format("  {:<9}", "qd-"), after = fmt::format("  {:<9}", "qd+");
    for (int k = 0; k < m.nq(); ++k) {
      before += fmt_num(req.qd(k));
      after += fmt_num(r.qd_plus(k));
    }
    std::cout << before << "\n" << after << "\n";
    std::cout << fmt::format("  {:<12}{:>14}{:>14}{:>14}   {:>14}{:>14}\n", "foot", "impulse x", "y", "z", "v_z before",
                             "v_z after");
    for (std::size_t i = 0; i < r.impulse.size(); ++i) {
      const auto& [k, lam] = r.impulse[i];
      std::cout << fmt::format("  {:<12}{}{}{}   {}{}\n", cn[static_cast<std::size_t>(k)].name, fmt_num(lam(0)),
                               fmt_num(lam(1)), fmt_num(lam(2)), fmt_num(r.velocity_before[i].second(2)),
                               fmt_num(r.velocity_after[i].second(2)));
    }
    std::cout << fmt::format("  impacting feet:  {{{}}}\n", join(names_of(m, r.impacting, false)));
    std::cout << fmt::format("  taking impulse:  {{{}}}\n", join(names_of(m, r.active, false)));
    std::cout << fmt::format("  contacts after:  {{{}}}\n", join(names_of(m, r.contacts_after, true)));
    std::cout << fmt::format("  kinetic energy:  {:.17g} -> {:.17g}\n", r.kinetic_before, r.kinetic_after);
    std::cout << fmt::format("  outcome:         {}\n", r.table_description);  // names the Table 3.8 row itself
  }

  CLI::App* app_ = nullptr;
  std::string model_, q_, qd_, contacts_, e_ = "0";
  std::vector<std::string> params_;
  bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_impact_command(CLI::App& parent) { return std::make_unique<ImpactCommand>(parent); }

}  // namespace tripodyn::cli
