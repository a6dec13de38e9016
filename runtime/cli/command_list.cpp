// tripodyn list [--json]: the compiled-in models with their coordinates,
// contacts and parameters (runtime ones with their defaults, baked ones with
// their values).

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>

#include "cli_common.hpp"
#include "model_registry.hpp"

namespace tripodyn::cli {

namespace {

bool is_number(const std::string& s) {
  try {
    parse_number(s, "value");
    return true;
  } catch (const UsageError&) {
    return false;
  }
}

class ListCommand final : public Command {
 public:
  explicit ListCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("list", "List the compiled-in models: coordinates, contacts, parameters");
    app_->add_flag("--json", json_, "Print JSON instead of text");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    if (json_) {
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (const Model* m : models()) {
        nlohmann::ordered_json j;
        j["name"] = std::string(m->name());
        j["description"] = m->description();
        j["nq"] = m->nq();
        j["coordinates"] = nlohmann::ordered_json::array();
        for (const auto& c : m->coordinates()) j["coordinates"].push_back({{"name", c.name}, {"doc", c.doc}});
        j["contacts"] = nlohmann::ordered_json::array();
        for (const auto& c : m->contacts()) j["contacts"].push_back({{"name", c.name}, {"doc", c.doc}});
        if (!m->pinned_contacts().empty()) j["pinned_contacts"] = m->pinned_contacts();
        j["parameters"] = nlohmann::ordered_json::array();
        for (const auto& p : m->parameters()) {
          nlohmann::ordered_json pj;
          pj["name"] = p.name;
          pj["kind"] = p.baked ? "baked" : "runtime";
          pj["value"] = p.value;  // null if not a number
          pj["value_text"] = p.value_text;
          pj["doc"] = p.doc;
          j["parameters"].push_back(std::move(pj));
        }
        out.push_back(std::move(j));
      }
      std::cout << out.dump(2) << "\n";
      return exit_ok;
    }
    bool first = true;
    for (const Model* m : models()) {
      if (!first) std::cout << "\n";
      first = false;
      std::cout << fmt::format("{}{}\n", m->name(), m->description().empty() ? "" : " - " + m->description());
      std::cout << fmt::format("  coordinates ({}):\n", m->nq());
      for (std::size_t k = 0; k < m->coordinates().size(); ++k) {
        const auto& c = m->coordinates()[k];
        std::cout << fmt::format("    {:<6} {:<10} {}\n", fmt::format("q[{}]", k), c.name, c.doc);
      }
      std::cout << fmt::format("  contacts ({}):\n", m->contacts().size());
      for (const auto& c : m->contacts()) std::cout << fmt::format("    {:<14} {}\n", c.name, c.doc);
      for (const auto& c : m->pinned_contacts())
        std::cout << fmt::format(
            "    {:<14} pinned (the model's root): always in contact, not a contact of the model\n", c);
      std::cout << "  parameters (runtime ones settable with --param NAME=VALUE):\n";
      for (const auto& p : m->parameters()) {
        std::string value = p.baked || std::isnan(p.value) ? p.value_text : fmt::format("{}", p.value);
        if (!p.baked && !p.value_text.empty() && !is_number(p.value_text)) value += " (" + p.value_text + ")";
        std::cout << fmt::format("    {:<10} = {:<12} {:<8} {}\n", p.name, value, p.baked ? "baked" : "runtime", p.doc);
      }
    }
    return exit_ok;
  }

 private:
  CLI::App* app_ = nullptr;
  bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_list_command(CLI::App& parent) { return std::make_unique<ListCommand>(parent); }

}  // namespace tripodyn::cli
