// The generated header: what made it (model file, parameters, operation
// counts), then the model's struct: sizes and names, Params, baked,
// Constants, Trig, and one declaration per function.

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "emit_plan.hpp"
#include "tripodyn/gen/frame_poses.hpp"
#include "tripodyn/gen/text_files.hpp"

namespace tripodyn::gen::detail {

namespace {

// What made the file: the model, its coordinates, parameters and contacts, the operation counts.
void write_comment(std::ostringstream& h, const EmitPlan& plan) {
  const ModelSpec& spec = plan.spec;
  const SymbolicTree& tree = plan.tree;
  const std::string& name = plan.name;
  const int nq = plan.nq;
  h << plan.banner << "//\n// Model: " << name << (spec.description.empty() ? "" : " - " + comment_safe(spec.description)) << "\n//\n";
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
  if (plan.uses_lanes()) {
    h << "// Repeated legs (docs/legs-as-lanes.md): " << joined(plan.model.legs.frames, ", ") << " are the same leg, computed\n"
      << "// once, in the lanes of one vector, by the functions marked *; there an operation\n"
      << "// on a vector counts once below. (tripodyn-gen --no-lanes: leg by leg.)\n";
  }
  h << "// Operation counts per call, after common-subexpression elimination:\n";
  h << fmt::format("//   {:<36} {:>6} {:>6} {:>5} {:>8} {:>5}\n", "function", "add", "mul", "div", "sin/cos", "sqrt");
  for (const auto& f : plan.functions) {
    const auto& c = plan.counts.at(f.spec->name);
    const std::string label = f.spec->name + (f.code.vector_statements > 0 ? " *" : "");
    h << fmt::format("//   {:<36} {:>6} {:>6} {:>5} {:>8} {:>5}\n", label, c.adds, c.muls, c.divs, c.trig, c.sqrts);
  }
  if (plan.ltdl) {
    for (const char* f : {"mass_matrix_factorize", "mass_matrix_solve", "mass_matrix_half_solve", "mass_matrix_finish_solve"}) {
      const auto& c = plan.counts.at(f);
      h << fmt::format("//   {:<36} {:>6} {:>6} {:>5} {:>8} {:>5}\n", f, c.adds, c.muls, c.divs, c.trig, c.sqrts);
    }
    if (plan.ltdl->width > 0)
      h << "// (mass_matrix_factorize and the solves: the repeated branches of the coordinate tree side\n"
        << "// by side, in vectors of " << plan.ltdl->width << " doubles; an operation on a vector counts once.)\n";
  }
  h << fmt::format("//   {:<36} {:>6} {:>6} {:>5} {:>8} {:>5}\n", "trig (once per q, shared)", 0, 0, 0, 2 * tree.in.s.size(), 0);
  {
    const auto& c = plan.counts.at("constants");
    h << fmt::format("//   {:<36} {:>6} {:>6} {:>5} {:>8} {:>5}\n", "constants (once per Params)", c.adds, c.muls, c.divs, c.trig, c.sqrts);
  }
}

// The model file's legs, for the analyses that address a leg by index.
void write_legs(std::ostringstream& h, const ModelSpec& spec) {
  h << "  /// The model file's legs: the foot (an index into contact_names), the coordinates\n"
       "  /// first_coordinate .. first_coordinate + n_coordinates - 1 that move it from the mount,\n"
       "  /// and the mount's turn about z in its parent frame (rad).\n";
  h << "  struct Leg {\n    const char* name;\n    int contact;\n    int first_coordinate;\n    int n_coordinates;\n"
       "    double mount_angle;\n  };\n";
  h << "  static constexpr std::array<Leg, " << spec.legs.size() << "> legs{" << (spec.legs.empty() ? "" : "{");
  for (const auto& l : spec.legs)
    h << "\n      {" << literal(l.name) << ", " << l.contact_index << ", " << l.first_coordinate << ", " << l.n_coordinates << ", "
      << format_double(l.mount_angle) << "},";
  h << (spec.legs.empty() ? "};\n\n" : "\n  }};\n\n");
}

// The model's sizes and names, its tree, layout, contacts, passive coordinates and posture.
void write_facts(std::ostringstream& h, const EmitPlan& plan) {
  const ModelSpec& spec = plan.spec;
  const SymbolicTree& tree = plan.tree;
  const std::string& name = plan.name;
  const int nq = plan.nq;
  h << "struct " << name << " {\n";
  h << "  static constexpr const char* name = \"" << name << "\";\n";
  h << "  /// The model file this code was generated from, as given to tripodyn-gen.\n";
  h << "  static constexpr const char* model_file = " << literal(plan.model_file_label) << ";\n";
  h << "  static constexpr int nq = " << nq << ";\n";
  h << "  static constexpr int n_trig = " << tree.in.s.size() << ";\n";
  h << "  static constexpr int n_contacts = " << tree.contacts.size() << ";\n";
  h << "  static constexpr int n_params = " << tree.in.params.size() << ";\n\n";
  std::vector<std::string> coord_names, contact_names, parents;
  for (const auto& c : spec.coordinates) coord_names.push_back(c.name);
  for (const auto& c : tree.contacts) contact_names.push_back(c.name);
  for (int p : tree.coordinate_parent) parents.push_back(std::to_string(p));
  h << "  static constexpr std::array<const char*, nq> coordinate_names{" << quoted_list(coord_names) << "};\n";
  h << "  /// parent[k]: coordinate of the nearest joint above coordinate k's joint, -1 at the root\n";
  h << "  static constexpr std::array<int, nq> parent{" << joined(parents, ", ") << "};\n";
  h << "  static constexpr bool has_tree_parents = " << (tree.has_tree_parents ? "true" : "false") << ";\n";
  h << "  static constexpr std::array<const char*, n_contacts> contact_names{" << quoted_list(contact_names) << "};\n";
  emit_frame_names(h, spec);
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
    h << "  static constexpr std::array<double, nq> posture{" << joined(posture, ", ") << "};\n";
  }
  write_legs(h, spec);
}

// Every parameter by name, as C++: a misspelt name does not compile.
void write_typed_parameters(std::ostringstream& h, const ModelSpec& spec) {
  h << "  /// Every parameter, typed: param::name(params) is the runtime field for a runtime\n"
       "  /// parameter, the baked value otherwise.\n  struct param {\n";
  for (const auto& p : spec.parameters) {
    if (p.runtime)
      h << "    static constexpr double " << p.name << "(const Params& params) noexcept { return params." << p.name << "; }\n";
    else
      h << "    static constexpr double " << p.name << "(const Params&) noexcept { return baked::" << p.name << "; }\n";
  }
  h << "  };\n\n";
}

// Params, baked and the list of every parameter.
void write_parameters(std::ostringstream& h, const EmitPlan& plan) {
  const ModelSpec& spec = plan.spec;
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
  std::vector<std::string> param_names, members;
  for (const auto& p : spec.parameters)
    if (p.runtime) {
      param_names.push_back(p.name);
      members.push_back("&Params::" + p.name);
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
  h << "  }};\n";
  write_typed_parameters(h, spec);
}

// MassMatrixFactor, mass_matrix_factorize, mass_matrix_solve and its halves (ltdl_code.hpp).
void write_factorization_declarations(std::ostringstream& h, const EmitPlan& plan) {
  h << "\n  /// D(q) = L^T diag(d) L, L unit lower triangular with the sparsity of the coordinate tree\n"
       "  /// (Featherstone's sparse LTDL), as mass_matrix_factorize leaves it for mass_matrix_solve:\n"
       "  /// `entries` in an order of their own, and what the pivot test found.\n";
  h << "  struct MassMatrixFactor {\n"
       "    double min_pivot_ratio = 1.0;  ///< min over the pivots computed of d_k / D_kk (and D_kk / reference[k])\n"
       "    double pivot = 0.0;            ///< d_k of the singular pivot, if one was found\n"
    << "    " << (plan.ltdl->width > 0 ? fmt::format("alignas({}) ", 8 * plan.ltdl->width) : std::string())
    << "double entries[" << plan.ltdl->entries << "] = {};\n  };\n";
  h << "  /// Factorises D(q) into f, each pivot tested against its own diagonal entry: d_k <= tolerance D_kk,\n"
       "  /// D_kk <= 0, or (reference non-null, nq values) D_kk <= tolerance reference[k] is singular.\n"
       "  /// Returns -1, or the coordinate of the first singular pivot (from the last coordinate down).\n";
  h << "  static int mass_matrix_factorize(const Trig& t, const double* q, const Constants& k, double tolerance,\n"
       "                                   const double* reference, MassMatrixFactor& f);\n";
  h << "  /// x := D^-1 x, f from a successful mass_matrix_factorize\n";
  h << "  static void mass_matrix_solve(const MassMatrixFactor& f, double* x);\n";
  h << "  /// The solve's halves, D^-1 = L^-1 diag(1/d) L^-T: x := L^-T x, then x := L^-1 diag(1/d) x (the solve's\n"
       "  /// statements: the two in turn give its bits); b^T D^-1 c = (L^-T b)^T diag(1/d) (L^-T c).\n";
  h << "  static void mass_matrix_half_solve(const MassMatrixFactor& f, double* x);\n";
  h << "  static void mass_matrix_finish_solve(const MassMatrixFactor& f, double* x);\n";
  h << "  /// inv_d[k] := 1 / d_k (nq values), the pivots' inverses the solves multiply by\n";
  h << "  static void mass_matrix_inverse_pivots(const MassMatrixFactor& f, double* inv_d);\n";
}

// Constants, Trig, one declaration per function, the operation counts and the contact dispatchers.
void write_functions(std::ostringstream& h, const EmitPlan& plan) {
  const ModelSpec& spec = plan.spec;
  h << "  /// The runtime parameters and every term of the functions that depends on them\n"
       "  /// only: computed once per Params by constants(), not per call.\n  struct Constants {\n";
  for (const auto& p : spec.parameters)
    if (p.runtime) h << "    double " << p.name << " = " << param_default(p) << ";\n";
  // hoisted terms default to their value at the default parameters: Constants{} == constants(Params{})
  std::map<std::string, double> defaults;
  for (const auto& p : spec.parameters) defaults[p.name] = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(p.value)).to_double();
  for (const auto& e : plan.pool.runtime())
    h << "    double " << e.name << " = " << format_double(e.graph->evaluate(e.node, defaults)) << ";\n";
  h << "  };\n  static Constants constants(const Params& p);\n\n";
  h << "  /// s[i], c[i]: sin and cos of q[i] for every revolute coordinate i (0 for the others),\n"
       "  /// computed once per q and shared by every function.\n";
  h << "  struct Trig {\n    std::array<double, nq> s{}, c{};\n  };\n";
  h << "  static void trig(const double* q, Trig& t);\n\n";
  const auto declare = [&h](const FunctionSpec& f) {
    h << "  /// " << f.doc << "\n  static " << (f.returns_scalar ? "double " : "void ") << f.name << "(" << joined(f.params, ", ") << ");\n";
  };
  for (const auto& f : plan.model.functions)
    if (!f.internal) declare(f);
  if (plan.ltdl) write_factorization_declarations(h, plan);
  h << "\n  /// Operation counts per call (the table above), for benchmarks and reports.\n";
  h << "  struct OperationCount {\n    const char* function;\n    int adds, muls, divs, trig, sqrts;\n  };\n";
  std::vector<std::string> counted;
  for (const auto& f : plan.model.functions) counted.push_back(f.name);
  if (plan.ltdl)
    counted.insert(counted.end(), {"mass_matrix_factorize", "mass_matrix_solve", "mass_matrix_half_solve", "mass_matrix_finish_solve"});
  h << "  static constexpr std::array<OperationCount, " << counted.size() << "> operation_counts{{\n";
  for (const auto& f : counted) {
    const auto& c = plan.counts.at(f);
    h << fmt::format("      {{\"{}\", {}, {}, {}, {}, {}}},\n", f, c.adds, c.muls, c.divs, c.trig, c.sqrts);
  }
  h << "  }};\n";
  if (!plan.dispatchers.empty())
    h << "\n  /// Contact `contact` (index into contact_names): position (3), Jacobian (3 x nq, column-major), Jdot qd (3).\n";
  for (const auto& d : plan.dispatchers) h << "  static void contact_" << d.what << "(int contact, " << d.params << ");\n";
  if (std::any_of(plan.model.functions.begin(), plan.model.functions.end(), [](const FunctionSpec& f) { return f.internal; })) {
    h << "\n private:\n  // Internal to the generated code, in a layout of its own.\n";
    for (const auto& f : plan.model.functions)
      if (f.internal) declare(f);
  }
}

}  // namespace

std::string emit_header(const EmitPlan& plan) {
  std::ostringstream h;
  write_comment(h, plan);
  h << "\n#pragma once\n\n#include <array>\n\nnamespace tripodyn::models {\n\n";
  write_facts(h, plan);
  write_parameters(h, plan);
  write_functions(h, plan);
  h << "};\n\n}  // namespace tripodyn::models\n";
  return h.str();
}

}  // namespace tripodyn::gen::detail
