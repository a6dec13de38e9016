// Emission of the generated header and source (RobCoGen-style readable code:
// a header that says what made it, one function per quantity, op counts).
// This file builds the EmitPlan both are written from; emit_header.cpp and
// emit_source.cpp write them.

#include "tripodyn/gen/emit_cpp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <sstream>

#include "emit_plan.hpp"
#include "tripodyn/gen/text_files.hpp"

namespace tripodyn::gen {

using GiNaC::ex;

namespace detail {

std::string param_default(const Parameter& p) {
  return format_double(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(p.value)).to_double());
}

std::string joined(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string literal(const std::string& raw) {
  const std::string text = comment_safe(raw);  // no control character, no trailing backslash
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '\\' || ch == '"') out += '\\';
    out += ch;
  }
  return out + "\"";
}

namespace {
// Whether a line of code (up to its comment) names `name` as a whole word.
bool names(const std::string& line, const std::string& name) {
  const std::string code = line.substr(0, line.find("//"));
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (auto at = code.find(name); at != std::string::npos; at = code.find(name, at + 1))
    if ((at == 0 || !word(code[at - 1])) && (at + name.size() == code.size() || !word(code[at + name.size()]))) return true;
  return false;
}
}  // namespace

std::vector<std::string> parameters_used_by(const std::vector<std::string>& params, const std::vector<std::string>& body) {
  std::vector<std::string> out;
  for (const auto& p : params) {
    const auto space = p.find_last_of(' ');
    const std::string name = p.substr(space + 1);
    const bool used = std::any_of(body.begin(), body.end(), [&](const std::string& l) { return names(l, name); });
    out.push_back(used ? p : p.substr(0, space + 1) + "/*" + name + "*/");
  }
  return out;
}

std::string quoted_list(const std::vector<std::string>& v) {
  std::vector<std::string> q;
  for (const auto& s : v) q.push_back(literal(s));
  return joined(q, ", ");
}

std::string matrix_entry(const std::string& target, int nq) {
  const auto open = target.find('[');
  if (open == std::string::npos) return "";
  const std::string name = target.substr(0, open);
  const int rows = name == "D" || name == "C" ? nq : name == "J" ? 3 : 0;
  if (rows == 0) return "";
  const int index = std::stoi(target.substr(open + 1));
  return fmt::format("{}({},{})", name, index % rows, index / rows);
}

namespace {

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

/// Repeated legs: leg l's coordinates and mount carry lane l and a role that
/// names the same joint in every leg (lane_plan.hpp).
void mark_leg_inputs(std::map<ex, GraphInput, GiNaC::ex_is_less>& in, const SymbolicTree& tree, const LegLanes& legs) {
  for (int l = 0; l < legs.lanes(); ++l) {
    const auto& coordinates = legs.coordinates[static_cast<std::size_t>(l)];
    for (std::size_t j = 0; j < coordinates.size(); ++j) {
      const auto k = static_cast<std::size_t>(coordinates[j]);
      const auto mark = [&](const ex& symbol, const std::string& what) {
        auto& input = in.at(symbol);
        input.role = fmt::format("leg.{}[{}]", what, j);
        input.lane = l;
      };
      mark(tree.in.q[k], "q");
      mark(tree.in.qd[k], "qd");
      mark(tree.in.qdd[k], "qdd");
      if (const int t = tree.in.trig_of_coordinate[k]; t >= 0) {
        mark(tree.in.s[static_cast<std::size_t>(t)], "s");
        mark(tree.in.c[static_cast<std::size_t>(t)], "c");
      }
    }
    const auto lu = static_cast<std::size_t>(l);
    in[legs.mount_sin[lu]] = {format_double(legs.mount_sin_value[lu]), InputKind::BakedLiteral, "leg.mount_s", l};
    in[legs.mount_cos[lu]] = {format_double(legs.mount_cos_value[lu]), InputKind::BakedLiteral, "leg.mount_c", l};
  }
}


double seconds_since(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

}  // namespace

EmitPlan::EmitPlan(const DerivedModel& m, std::string label, const Progress& progress)
    : model(m), spec(m.spec), tree(m.tree), name(m.spec.name), nq(m.tree.nq()), model_file_label(std::move(label)),
      graph(m.program, graph_inputs(m.spec, m.tree)) {
  header_name = name + ".hpp";
  source_name = name + ".cpp";
  banner = "// Generated by " + std::string(kGeneratorVersion) + " from " + comment_safe(model_file_label) +
           ". Do not edit: change the\n// model file and regenerate (the build does it; CI checks it with tripodyn-gen --check).\n";
  auto clock = std::chrono::steady_clock::now();
  add_outputs_to_graphs();
  if (progress) progress("common subexpressions (expression graph)", seconds_since(clock));
  // The functions first: the pool names its entries in the order of first use.
  emit_functions();
  // dispatch by contact index, for the contact functions the model file asks for
  dispatchers = {
      {"position", "const Trig& t, const double* q, const Constants& k, double* pos", "t, q, k, pos", 3},
      {"jacobian", "const Trig& t, const double* q, const Constants& k, double* J", "t, q, k, J", 3 * nq},
      {"jdot_qd", "const Trig& t, const double* q, const double* qd, const Constants& k, double* out", "t, q, qd, k, out", 3}};
  std::erase_if(dispatchers, [&](const ContactDispatcher& d) { return !spec.wants("contact_" + d.what); });
  emit_constants();
  counts["constants"] = runtime_constants.count;
  if (spec.wants("mass_matrix")) {
    std::vector<int> parent = tree.coordinate_parent;
    if (!tree.has_tree_parents)  // the chain k - 1: the dense L^T D L
      for (int k = 0; k < nq; ++k) parent[static_cast<std::size_t>(k)] = k - 1;
    ltdl = ltdl_code(parent, model.branch_lanes);
    OperationCount factorize = counts.at("mass_matrix_lower");  // D's lower triangle, then the factorisation
    factorize += ltdl->factorize_count;
    counts["mass_matrix_factorize"] = factorize;
    counts["mass_matrix_solve"] = ltdl->solve_count;
    counts["mass_matrix_half_solve"] = ltdl->half_solve_count;
    counts["mass_matrix_finish_solve"] = ltdl->finish_solve_count;
  }
  if (progress) progress("emission of the functions", seconds_since(clock));
}

// Common subexpressions: every output of every function into one hash-consed graph.
void EmitPlan::add_outputs_to_graphs() {
  // Parameter-only terms are hoisted out of the per-call code into the pool;
  // one that is a derived parameter of the model file keeps its name.
  for (const auto& n : tree.nodes) group_comments.emplace(n.code_name, n.comment);
  for (const auto& p : spec.parameters) pool.reserve(p.name);  // Constants has a field of each runtime one
  for (const auto& d : spec.derived) pool.name_node(graph, graph.add(d.value), d.name);
  if (!model.legs.empty()) {  // the functions with the legs in lanes: a graph of their own
    auto in = graph_inputs(model.spec, model.lane_tree);
    mark_leg_inputs(in, model.lane_tree, model.legs);
    lane_graph.emplace(model.program, std::move(in));
    for (const auto& n : model.lane_tree.nodes) group_comments.emplace(n.code_name, n.comment);
    for (const auto& d : spec.derived) pool.name_node(*lane_graph, lane_graph->add(d.value), d.name);
  }
  for (const auto& f : model.functions) {
    auto& outputs = function_outputs.emplace_back();
    auto& comments = function_comments.emplace_back();
    if (!f.mirrors.empty()) continue;  // its expressions are the mirrored function's
    if (!f.output_comments.empty()) {
      comments = f.output_comments;
    } else {
      for (const auto& o : f.outputs) comments.push_back(matrix_entry(o.first, nq));
    }
    ExpressionGraph& g = f.legs_in_lanes ? *lane_graph : graph;
    for (const auto& [target, e] : f.outputs) outputs.push_back({f.returns_scalar ? "const double result" : target, g.add(e)});
  }
  if (lane_graph) lane_plan = plan_lanes(*lane_graph, model.legs.lanes());
}

void EmitPlan::emit_functions() {
  for (std::size_t fi = 0; fi < model.functions.size(); ++fi) {
    const auto& f = model.functions[fi];
    if (!f.mirrors.empty()) {
      functions.push_back({&f, {}});
      continue;
    }
    functions.push_back({&f, emit_function(fi, pool, {})});
    counts[f.name] = functions.back().code.count;
  }
  // A mirror does the mirrored function's arithmetic (and copies): its counts
  // and lanes, through a chain of mirrors (mass_matrix -> mass_matrix_lower
  // -> mass_matrix_lanes).
  for (auto& fn : functions) {
    if (fn.spec->mirrors.empty()) continue;
    auto mirrored = functions.begin();
    for (std::string name = fn.spec->mirrors; !name.empty(); name = mirrored->spec->mirrors)
      mirrored = std::find_if(functions.begin(), functions.end(),
                              [&](const Function& g) { return g.spec->name == name; });
    fn.code.count = mirrored->code.count;
    fn.code.vector_statements = mirrored->code.vector_statements;
    counts[fn.spec->name] = fn.code.count;
  }
}

// The hoisted terms: runtime ones are computed by constants(), baked ones are
// constants of the source file.
void EmitPlan::emit_constants() {
  // Each graph's entries are written by that graph, with temporaries of their own names.
  for (const ExpressionGraph* g : {&graph, lane_graph ? &*lane_graph : nullptr}) {
    if (g == nullptr) continue;
    std::vector<std::pair<std::string, int>> runtime_outputs, baked_outputs;
    for (const auto& e : pool.runtime())
      if (e.graph == g) runtime_outputs.push_back({"k." + e.name, e.node});
    for (const auto& e : pool.baked())
      if (e.graph == g) baked_outputs.push_back({"constexpr double k_" + e.name, e.node});
    const std::string temps = g == &graph ? "x" : "y";
    const auto runtime = g->emit(runtime_outputs, {nullptr, temps, "const double "});
    // the baked terms' temporaries are constants of the source file too: named after what they are
    ExpressionGraph::EmitContext baked_context{nullptr, "k_" + temps + "_", "constexpr double "};
    baked_context.terms_named = true;
    const auto baked = g->emit(baked_outputs, baked_context);
    runtime_constants.lines.insert(runtime_constants.lines.end(), runtime.lines.begin(), runtime.lines.end());
    runtime_constants.count += runtime.count;
    baked_constants.lines.insert(baked_constants.lines.end(), baked.lines.begin(), baked.lines.end());
    baked_constants.count += baked.count;
  }
  // std::sqrt and friends are not constexpr in standard C++: then the values are plain consts
  bool calls = false;
  for (const auto& line : baked_constants.lines) calls = calls || line.find("std::") != std::string::npos;
  if (calls)
    for (auto& line : baked_constants.lines) line.replace(0, 9, "const");  // "constexpr" -> "const"
}

ExpressionGraph::Emitted EmitPlan::emit_function(std::size_t fi, ConstantPool& names, const NumberType& type) const {
  const FunctionSpec& f = model.functions[fi];
  const ExpressionGraph& g = f.legs_in_lanes ? *lane_graph : graph;
  ExpressionGraph::EmitContext ctx{&names, "x", "const double ", &group_comments, &function_comments[fi],
                                   f.legs_in_lanes ? &lane_plan : nullptr, f.lane_groups_from};
  if (!type.name.empty()) {
    ctx.temp_decl = "const " + type.name + " ";
    ctx.vector_type = type.lanes;
    ctx.from_double = type.from_double;
  }
  std::vector<std::pair<std::string, int>> outputs = function_outputs[fi];
  if (f.returns_scalar && !type.name.empty()) outputs.front().first = "const " + type.name + " result";
  return g.emit(outputs, ctx);
}

}  // namespace detail

EmittedModel emit_cpp(const DerivedModel& model, const std::string& model_file_label, const Progress& progress,
                      bool templated, const SplitLimits& split) {
  const detail::EmitPlan plan(model, model_file_label, progress);  // reports CSE and emission
  auto clock = std::chrono::steady_clock::now();
  EmittedModel out;
  out.header_name = plan.header_name;
  out.source_name = plan.source_name;
  out.source = detail::emit_source(plan, split);
  out.header = detail::emit_header(plan);
  if (templated) {
    out.templated_name = plan.name + "_templated.hpp";
    out.templated = detail::emit_templated(plan);
  }
  out.counts = plan.counts;
  if (progress) progress("emission of the files", detail::seconds_since(clock));
  return out;
}

}  // namespace tripodyn::gen
