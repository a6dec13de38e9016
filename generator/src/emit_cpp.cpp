// Emission of the generated header and source (RobCoGen-style readable code:
// a header that says what made it, one function per quantity, op counts).

#include "tripodyn/gen/emit_cpp.hpp"
#include "tripodyn/gen/text_files.hpp"
#include "tripodyn/gen/sincos_kernel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <sstream>

namespace tripodyn::gen {

using GiNaC::ex;

namespace {

std::string param_default(const Parameter& p) {
  return format_double(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(p.value)).to_double());
}

std::map<ex, GraphInput, GiNaC::ex_is_less> graph_inputs(const ModelSpec& spec, const SymbolicTree& tree) {
  std::map<ex, GraphInput, GiNaC::ex_is_less> in;
  for (std::size_t k = 0; k < tree.in.q.size(); ++k) {
    in[tree.in.q[k]] = {fmt::format("q[{}]", k)};
    in[tree.in.qd[k]] = {fmt::format("qd[{}]", k)};
    in[tree.in.qdd[k]] = {fmt::format("qdd[{}]", k)};
  }
  for (std::size_t k = 0; k < tree.in.q.size(); ++k) {  // Trig is indexed by coordinate
    const int ti = tree.in.trig_of_coordinate[k];
    if (ti < 0) continue;
    in[tree.in.s[static_cast<std::size_t>(ti)]] = {fmt::format("t.s[{}]", k)};
    in[tree.in.c[static_cast<std::size_t>(ti)]] = {fmt::format("t.c[{}]", k)};
  }
  for (const auto& p : spec.parameters)
    in[p.symbol] = {p.name, p.runtime ? InputKind::RuntimeParameter : InputKind::BakedParameter};
  return in;
}

std::string joined(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

/// A C++ string literal for `text` (the parser rejects newlines in docs).
std::string literal(const std::string& raw) {
  const std::string text = comment_safe(raw);  // no control character, no trailing backslash
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '\\' || ch == '"') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string quoted_list(const std::vector<std::string>& v) {
  std::vector<std::string> q;
  for (const auto& s : v) q.push_back(literal(s));
  return joined(q, ", ");
}

/// "D(2,7)" for the target "D[107]" of a column-major matrix output (D, C:
/// nq x nq; J: 3 x nq); empty for a vector entry.
std::string matrix_entry(const std::string& target, int nq) {
  const auto open = target.find('[');
  if (open == std::string::npos) return "";
  const std::string name = target.substr(0, open);
  const int rows = name == "D" || name == "C" ? nq : name == "J" ? 3 : 0;
  if (rows == 0) return "";
  const int index = std::stoi(target.substr(open + 1));
  return fmt::format("{}({},{})", name, index % rows, index / rows);
}

double seconds_since(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

}  // namespace

EmittedModel emit_cpp(const DerivedModel& model, const std::string& model_file_label, const Progress& progress) {
  const ModelSpec& spec = model.spec;
  const SymbolicTree& tree = model.tree;
  const std::string& name = spec.name;
  const int nq = tree.nq();
  EmittedModel out;
  out.header_name = name + ".hpp";
  out.source_name = name + ".cpp";

  // ---- source: one function per quantity --------------------------------
  // Common subexpressions: every output of every function into one hash-consed graph.
  auto clock = std::chrono::steady_clock::now();
  ExpressionGraph graph(model.program, graph_inputs(spec, tree));
  // Parameter-only terms are hoisted out of the per-call code into the pool;
  // one that is a derived parameter of the model file keeps its name.
  ConstantPool pool;
  std::map<std::string, std::string> group_comments;  // tree node -> "A_thigh (q8, leg A hip pitch)"
  for (const auto& n : tree.nodes) group_comments.emplace(n.code_name, n.comment);
  for (const auto& d : spec.derived) pool.name_node(graph.add(d.value), d.name);
  std::vector<std::vector<std::pair<std::string, int>>> function_outputs;
  std::vector<std::vector<std::string>> function_comments;  // "D(7,7)" for the entries of a matrix
  for (const auto& f : model.functions) {
    auto& outputs = function_outputs.emplace_back();
    auto& comments = function_comments.emplace_back();
    for (const auto& o : f.outputs) comments.push_back(matrix_entry(o.first, nq));
    for (const auto& [target, e] : f.outputs) outputs.push_back({f.returns_scalar ? "const double result" : target, graph.add(e)});
  }
  if (progress) progress("common subexpressions (expression graph)", seconds_since(clock));

  std::ostringstream src;
  std::ostringstream bodies;
  for (std::size_t fi = 0; fi < model.functions.size(); ++fi) {
    const auto& f = model.functions[fi];
    const auto emitted = graph.emit(function_outputs[fi], {&pool, "x", "const double ", &group_comments, &function_comments[fi]});
    out.counts[f.name] = emitted.count;
    std::vector<std::string> params;
    for (const auto& p : f.params) params.push_back("[[maybe_unused]] " + p);
    bodies << "\n// " << f.doc << "\n// " << emitted.count.summary() << "\n"
           << (f.returns_scalar ? "double " : "void ") << name << "::" << f.name << "(" << joined(params, ", ") << ") {\n";
    for (const auto& line : emitted.lines) bodies << "  " << line << "\n";
    if (f.returns_scalar) bodies << "  return result;\n";
    bodies << "}\n";
  }
  // dispatch by contact index
  std::vector<std::tuple<std::string, std::string, std::string, int>> dispatch = {
      {"position", "const Trig& t, const double* q, const Constants& k, double* pos", "t, q, k, pos", 3},
      {"jacobian", "const Trig& t, const double* q, const Constants& k, double* J", "t, q, k, J", 3 * nq},
      {"jdot_qd", "const Trig& t, const double* q, const double* qd, const Constants& k, double* out", "t, q, qd, k, out", 3}};
  std::erase_if(dispatch, [&](const auto& d) { return !spec.wants("contact_" + std::get<0>(d)); });
  for (const auto& [what, params, args, size] : dispatch) {
    const std::string out_name = what == "position" ? "pos" : what == "jacobian" ? "J" : "out";
    bodies << "\nvoid " << name << "::contact_" << what << "(int contact, " << params << ") {\n  switch (contact) {\n";
    for (std::size_t k = 0; k < tree.contacts.size(); ++k)
      bodies << "    case " << k << ": contact_" << tree.contacts[k].name << "_" << what << "(" << args << "); return;\n";
    bodies << "    default:\n      static_cast<void>(t); static_cast<void>(q); static_cast<void>(k);\n";
    if (what == "jdot_qd") bodies << "      static_cast<void>(qd);\n";
    bodies << "      for (int i = 0; i < " << size << "; ++i) " << out_name << "[i] = std::nan(\"\");  // no such contact\n  }\n}\n";
  }

  // The hoisted terms: runtime ones are computed by constants(), baked ones are
  // constants of the source file.
  std::vector<std::pair<std::string, int>> runtime_outputs, baked_outputs;
  for (const auto& e : pool.runtime()) runtime_outputs.push_back({"k." + e.name, e.node});
  const auto runtime_constants = graph.emit(runtime_outputs, {nullptr, "x", "const double "});
  OperationCount constants_count = runtime_constants.count;
  for (const auto& e : pool.baked()) baked_outputs.push_back({"constexpr double k_" + e.name, e.node});
  auto baked_constants = graph.emit(baked_outputs, {nullptr, "k_x", "constexpr double "});
  // std::sqrt and friends are not constexpr in standard C++: then the values are plain consts
  bool calls = false;
  for (const auto& line : baked_constants.lines) calls = calls || line.find("std::") != std::string::npos;
  if (calls)
    for (auto& line : baked_constants.lines) line.replace(0, 9, "const");  // "constexpr" -> "const"
  out.counts["constants"] = constants_count;

  std::ostringstream banner;
  banner << "// Generated by " << kGeneratorVersion << " from " << comment_safe(model_file_label) << ". Do not edit: change the\n"
         << "// model file and regenerate (the build does it; CI checks it with tripodyn-gen --check).\n";

  // trig: the sincos kernel (generator/data/tripodyn_sincos.inc, verbatim) over the revolute coordinates
  std::vector<int> revolute;
  for (int k = 0; k < nq; ++k)
    if (tree.in.trig_of_coordinate[static_cast<std::size_t>(k)] >= 0) revolute.push_back(k);
  const std::size_t lanes = (revolute.size() + 3) / 4 * 4;  // whole vectors of 4 angles, padded with zeros
  src << banner.str() << "\n#include \"" << out.header_name << "\"\n\n#include <bit>\n#include <cmath>\n#include <cstdint>\n\n"
      << "namespace tripodyn::models {\n\nnamespace {\n\n" << kSincosKernelSource << "\n}  // namespace\n\n";
  if (!baked_constants.lines.empty()) {
    src << "namespace {\n// The parameter-only terms of every function, from the baked parameters:\n"
           "// folded by the compiler, never computed at run time.\nusing baked = " << name << "::baked;\n";
    for (const auto& line : baked_constants.lines) src << line << "\n";
    src << "}  // namespace\n\n";
  }
  src
      << "void " << name << "::trig([[maybe_unused]] const double* q, [[maybe_unused]] Trig& t) {\n";
  if (!revolute.empty()) {
    std::vector<std::string> angles;
    for (std::size_t i = 0; i < lanes; ++i)
      angles.push_back(i < revolute.size() ? fmt::format("q[{}]", revolute[i]) : std::string("0.0"));
    src << fmt::format("  const double angle[{}] = {{{}}};\n  double s[{}], c[{}];\n  tripodyn_sincos<{}>(angle, s, c);\n",
                       lanes, joined(angles, ", "), lanes, lanes, lanes);
    for (std::size_t i = 0; i < revolute.size(); ++i)
      src << fmt::format("  t.s[{0}] = s[{1}];\n  t.c[{0}] = c[{1}];\n", revolute[i], i);
  }
  src << "}\n";
  src << "\n// The parameter-only terms of every function, once per Params\n// " << constants_count.summary() << "\n"
      << name << "::Constants " << name << "::constants([[maybe_unused]] const Params& p) {\n  Constants k;\n";
  for (const auto& p : spec.parameters)
    if (p.runtime) src << "  k." << p.name << " = p." << p.name << ";\n";
  for (const auto& line : runtime_constants.lines) src << "  " << line << "\n";
  src << "  return k;\n}\n" << bodies.str() << "\n}  // namespace tripodyn::models\n";
  out.source = src.str();

  // ---- header ------------------------------------------------------------
  std::ostringstream h;
  h << banner.str() << "//\n// Model: " << name << (spec.description.empty() ? "" : " - " + comment_safe(spec.description)) << "\n//\n";
  h << "// Coordinates:\n";
  for (int k = 0; k < nq; ++k) {
    const auto& c = spec.coordinates[static_cast<std::size_t>(k)];
    h << fmt::format("//   q[{}] = {}{}\n", k, c.name, c.doc.empty() ? "" : " (" + comment_safe(c.doc) + ")");
  }
  h << "// Parameters (runtime: a field of Params; baked: a constexpr of struct baked):\n";
  for (const auto& p : spec.parameters)
    h << fmt::format("//   {:<10} = {:<22} {:<8}{}\n", p.name, p.value_text, p.runtime ? "runtime" : "baked", comment_safe(p.doc));
  // values given at generation time (tripodyn-gen --set), not in the model file
  if (!spec.overrides.empty()) {
    h << "// Overridden at generation time (tripodyn-gen --set):";
    for (const auto& o : spec.overrides) h << " " << o.name << "=" << comment_safe(o.value);
    h << "\n";
  }
  if (!spec.derived.empty()) {
    h << "// Derived parameters:\n";
    for (const auto& d : spec.derived) h << fmt::format("//   {} = {}\n", d.name, d.text);
  }
  if (!spec.contacts.empty()) {
    h << "// Contacts:\n";
    for (std::size_t k = 0; k < spec.contacts.size(); ++k) {
      const auto& c = spec.contacts[k];
      h << fmt::format("//   {} {}: a point of frame {}\n", k, c.name, c.frame);
    }
  }
  h << "// Operation counts per call, after common-subexpression elimination:\n";
  h << fmt::format("//   {:<36} {:>6} {:>6} {:>5} {:>8} {:>5}\n", "function", "add", "mul", "div", "sin/cos", "sqrt");
  for (const auto& f : model.functions) {
    const auto& c = out.counts.at(f.name);
    h << fmt::format("//   {:<36} {:>6} {:>6} {:>5} {:>8} {:>5}\n", f.name, c.adds, c.muls, c.divs, c.trig, c.sqrts);
  }
  h << fmt::format("//   {:<36} {:>6} {:>6} {:>5} {:>8} {:>5}\n", "trig (once per q, shared)", 0, 0, 0, 2 * tree.in.s.size(), 0);
  {
    const auto& c = out.counts.at("constants");
    h << fmt::format("//   {:<36} {:>6} {:>6} {:>5} {:>8} {:>5}\n", "constants (once per Params)", c.adds, c.muls, c.divs, c.trig, c.sqrts);
  }
  h << "\n#pragma once\n\n#include <array>\n\nnamespace tripodyn::models {\n\n";
  h << "struct " << name << " {\n";
  h << "  static constexpr const char* name = \"" << name << "\";\n";
  h << "  /// The model file this code was generated from, as given to tripodyn-gen.\n";
  h << "  static constexpr const char* model_file = " << literal(model_file_label) << ";\n";
  h << "  static constexpr int nq = " << nq << ";\n";
  h << "  static constexpr int n_trig = " << tree.in.s.size() << ";\n";
  h << "  static constexpr int n_contacts = " << tree.contacts.size() << ";\n";
  h << "  static constexpr int n_params = " << tree.in.params.size() << ";\n\n";
  std::vector<std::string> coord_names, contact_names, param_names, members, parents;
  for (const auto& c : spec.coordinates) coord_names.push_back(c.name);
  for (const auto& c : tree.contacts) contact_names.push_back(c.name);
  for (int p : tree.coordinate_parent) parents.push_back(std::to_string(p));
  for (const auto& p : spec.parameters)
    if (p.runtime) {
      param_names.push_back(p.name);
      members.push_back("&Params::" + p.name);
    }
  h << "  static constexpr std::array<const char*, nq> coordinate_names{" << quoted_list(coord_names) << "};\n";
  h << "  /// parent[k]: coordinate of the nearest joint above coordinate k's joint, -1 at the root\n";
  h << "  static constexpr std::array<int, nq> parent{" << joined(parents, ", ") << "};\n";
  h << "  static constexpr bool has_tree_parents = " << (tree.has_tree_parents ? "true" : "false") << ";\n";
  h << "  static constexpr std::array<const char*, n_contacts> contact_names{" << quoted_list(contact_names) << "};\n";
  std::vector<std::string> coord_docs;
  for (const auto& c : spec.coordinates) coord_docs.push_back(c.doc);
  h << "  static constexpr const char* description = " << literal(spec.description) << ";\n";
  h << "  static constexpr std::array<const char*, nq> coordinate_docs{" << quoted_list(coord_docs) << "};\n";
  h << "  /// Feet always on the ground that are not contacts of the model (a pinned root foot).\n";
  h << "  static constexpr std::array<const char*, " << spec.pinned_contacts.size() << "> pinned_contacts{"
    << quoted_list(spec.pinned_contacts) << "};\n";
  {
    std::vector<std::string> passive;
    for (int i : spec.passive) passive.push_back(std::to_string(i));
    h << "  /// Coordinates no actuator drives (the model file's passive), ascending.\n";
    h << "  static constexpr std::array<int, " << spec.passive.size() << "> passive_coordinates{" << joined(passive, ", ")
      << "};\n";
    std::vector<std::string> posture;
    for (std::size_t i = 0; i < spec.coordinates.size(); ++i)
      posture.push_back(format_double(i < spec.posture.size() ? spec.posture[i] : 0.0));
    h << "  /// A reference posture the analyses start from (the model file's posture, at the default parameters).\n";
    h << "  static constexpr std::array<double, nq> posture{" << joined(posture, ", ") << "};\n\n";
  }
  h << "  /// Runtime parameters, with the model file's defaults.\n  struct Params {\n";
  for (const auto& p : spec.parameters)
    if (p.runtime) h << "    double " << p.name << " = " << param_default(p) << ";" << (p.doc.empty() ? "" : "  ///< " + comment_safe(p.doc)) << "\n";
  h << "  };\n";
  if (std::any_of(spec.parameters.begin(), spec.parameters.end(), [](const Parameter& p) { return !p.runtime; })) {
    h << "  /// Baked parameters: fixed when the code was generated (change the model file to change them).\n  struct baked {\n";
    for (const auto& p : spec.parameters)
      if (!p.runtime)
        h << "    static constexpr double " << p.name << " = " << param_default(p) << ";" << (p.doc.empty() ? "" : "  ///< " + comment_safe(p.doc))
          << "\n";
    h << "  };\n";
  }
  h << "  static constexpr std::array<const char*, n_params> param_names{" << quoted_list(param_names) << "};\n";
  h << "  static constexpr std::array<double Params::*, n_params> param_members{" << joined(members, ", ") << "};\n";
  h << "  /// Every parameter of the model file, runtime or baked, with its default as written there.\n";
  h << "  struct ParameterInfo {\n    const char* name;\n    const char* value_text;\n    double value;\n    bool baked;\n"
       "    const char* doc;\n  };\n";
  h << "  static constexpr std::array<ParameterInfo, " << spec.parameters.size() << "> parameters{{\n";
  for (const auto& p : spec.parameters)
    h << "      {" << literal(p.name) << ", " << literal(p.value_text) << ", " << param_default(p) << ", "
      << (p.runtime ? "false" : "true") << ", " << literal(p.doc) << "},\n";
  h << "  }};\n\n";
  h << "  /// The runtime parameters and every term of the functions that depends on them\n"
       "  /// only: computed once per Params by constants(), not per call.\n  struct Constants {\n";
  for (const auto& p : spec.parameters)
    if (p.runtime) h << "    double " << p.name << " = " << param_default(p) << ";\n";
  // hoisted terms default to their value at the default parameters: Constants{} == constants(Params{})
  std::map<std::string, double> defaults;
  for (const auto& p : spec.parameters) defaults[p.name] = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(p.value)).to_double();
  for (const auto& e : pool.runtime())
    h << "    double " << e.name << " = " << format_double(graph.evaluate(e.node, defaults)) << ";\n";
  h << "  };\n  static Constants constants(const Params& p);\n\n";
  h << "  /// s[i], c[i]: sin and cos of q[i] for every revolute coordinate i (0 for the others),\n"
       "  /// computed once per q and shared by every function.\n";
  h << "  struct Trig {\n    std::array<double, nq> s{}, c{};\n  };\n";
  h << "  static void trig(const double* q, Trig& t);\n\n";
  for (const auto& f : model.functions) {
    h << "  /// " << f.doc << "\n  static " << (f.returns_scalar ? "double " : "void ") << f.name << "(" << joined(f.params, ", ") << ");\n";
  }
  h << "\n  /// Operation counts per call (the table above), for benchmarks and reports.\n";
  h << "  struct OperationCount {\n    const char* function;\n    int adds, muls, divs, trig, sqrts;\n  };\n";
  h << "  static constexpr std::array<OperationCount, " << model.functions.size() << "> operation_counts{{\n";
  for (const auto& f : model.functions) {
    const auto& c = out.counts.at(f.name);
    h << fmt::format("      {{\"{}\", {}, {}, {}, {}, {}}},\n", f.name, c.adds, c.muls, c.divs, c.trig, c.sqrts);
  }
  h << "  }};\n";
  if (!dispatch.empty())
    h << "\n  /// Contact `contact` (index into contact_names): position (3), Jacobian (3 x nq, column-major), Jdot qd (3).\n";
  for (const auto& [what, params, args, size] : dispatch) {
    (void)args;
    (void)size;
    h << "  static void contact_" << what << "(int contact, " << params << ");\n";
  }
  h << "};\n\n}  // namespace tripodyn::models\n";
  out.header = h.str();
  if (progress) progress("emission", seconds_since(clock));
  return out;
}

}  // namespace tripodyn::gen
