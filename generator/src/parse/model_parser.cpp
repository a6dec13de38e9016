// Model file parser: YAML (yaml-cpp) -> ModelSpec, with every mistake
// reported as file:line:column. Validation that needs the whole file (cycles
// in the parents, coordinates used twice or never) runs after the reading.
// The work is split (model_reader.hpp lists the files); this file runs the
// stages in order and holds the public entry points.

#include "tripodyn/gen/model_parser.hpp"
#include "tripodyn/gen/text_files.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <tuple>

#include "model_reader.hpp"

namespace tripodyn::gen {
namespace detail {

ParseResult ModelReader::run(const std::string& text) {
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines_.push_back(l.empty() || l.back() != '\r' ? l : l.substr(0, l.size() - 1));
  }
  if (auto d = yaml_limits(text)) return {std::nullopt, {*d}};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    if (auto d = unclosed_flow(e.mark, e.msg)) {
      diags_.push_back(*d);
    } else {
      // yaml-cpp's words, with a hint for the usual causes
      std::string hint;
      if (e.msg == "end of map not found" || e.msg == "end of sequence not found")
        hint = " (is this line indented like the lines before it?)";
      if (e.msg == "illegal map value") hint = " (a ':' that is not a key's; quote a value holding ': ')";
      YAML::Mark m = e.mark;
      if (e.msg == "end of map flow not found" || e.msg == "end of sequence flow not found") {
        hint = " (is a ',' missing before this?)";
        // `{a: 1 b: 2}` stops at the second ':'; the ',' is missing before its key
        const std::string* l = m.line >= 0 && static_cast<std::size_t>(m.line) < lines_.size() ? &lines_[static_cast<std::size_t>(m.line)] : nullptr;
        if (l && m.column >= 0 && static_cast<std::size_t>(m.column) < l->size() && (*l)[static_cast<std::size_t>(m.column)] == ':')
          while (m.column > 0 && std::string(" \t,{[").find((*l)[static_cast<std::size_t>(m.column) - 1]) == std::string::npos) --m.column;
      }
      diags_.push_back({file_, m.is_null() ? 1 : m.line + 1, m.is_null() ? 1 : m.column + 1, "YAML syntax: " + e.msg + hint});
    }
    return {std::nullopt, diags_};
  }
  if (!root.IsMap()) {
    diags_.push_back({file_, 1, 1, "a model file is a YAML mapping (model:, parameters:, coordinates:, frames:, ...)"});
    return {std::nullopt, diags_};
  }
  try {
    note_null_values(root);
    check_keys(root, {"model", "description", "parameters", "derived", "coordinates", "gravity", "frames", "bodies", "contacts",
                      "pinned_contacts", "legs", "passive", "posture", "functions"},
               "the model file");
    spec_.file = file_;
    if (!root["model"]) {
      error(SourceLocation{1, 1}, "missing 'model' (the model's name)");
    } else if (auto name = name_field(root, "model", "model")) {
      spec_.name = *name;
      spec_.name_where = at(root["model"]);
    }
    spec_.description = text_field(root["description"], "description");
    table_["pi"] = GiNaC::Pi;
    // a wrong --set would make every use of its parameter an error: only it is reported
    if (check_overrides(root["parameters"])) {
      read_parameters(root["parameters"]);
      read_derived(root["derived"]);
      read_coordinates(root["coordinates"]);
      read_gravity(root);
      read_frames(root["frames"]);
      read_bodies(root["bodies"]);
      read_contacts(root["contacts"]);
      read_pinned_contacts(root["pinned_contacts"]);
      read_legs(root["legs"]);
      read_passive(root["passive"]);
      read_posture(root["posture"]);
      read_functions(root["functions"]);
      if (diags_.empty()) check_tree();
      if (diags_.empty() && spec_.bodies.empty()) {
        const YAML::Node bodies = root["bodies"];
        error(bodies ? at(bodies) : SourceLocation{1, 1}, "the model has no body");
      }
      if (diags_.empty()) check_motion();
      if (diags_.empty()) check_legs();
    }
  } catch (const std::exception& e) {  // a bug of this parser: still a diagnostic, never a crash
    error(SourceLocation{1, 1}, std::string("internal error while reading the model: ") + e.what());
  }
  if (!diags_.empty()) {
    std::stable_sort(diags_.begin(), diags_.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return std::tie(a.line, a.column) < std::tie(b.line, b.column);
    });
    return {std::nullopt, diags_};
  }
  return {std::move(spec_), {}};
}

}  // namespace detail

bool ModelSpec::wants(std::string_view function) const {
  return functions.empty() || std::find(functions.begin(), functions.end(), function) != functions.end();
}

GiNaC::exmap ModelSpec::default_values() const {
  GiNaC::exmap m;
  for (const auto& p : parameters) m[p.symbol] = p.value;
  return m;
}

std::string Diagnostic::format() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + (warning ? ": warning: " : ": error: ") + message;
}

ParseResult parse_model_text(const std::string& text, const std::string& display_name,
                             const std::vector<ParameterOverride>& overrides) {
  return detail::ModelReader(display_name, overrides).run(text);
}

ParseResult parse_model_file(const std::string& path, const std::string& display_name,
                             const std::vector<ParameterOverride>& overrides) {
  const std::string shown = display_name.empty() ? path : display_name;
  const BoundedRead read = read_bounded_file(path, detail::kMaxFileBytes, "a model file");
  if (!read.text) {
    const int at = read.problem == "cannot open the file" ? 0 : 1;  // a file too large: its first line
    return {std::nullopt, {{shown, at, at, read.problem}}};
  }
  return parse_model_text(*read.text, shown, overrides);
}

}  // namespace tripodyn::gen
