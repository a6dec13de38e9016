// The generated source: the baked constants, trig() (by the sincos kernel
// of its folder, tripodyn_sincos.hpp), constants(), then one function per
// quantity, the factorisation (by the helpers of its folder's
// tripodyn_factorization_support.hpp) (grouped, commented by tree node) and the contact dispatchers.

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "emit_plan.hpp"
#include "split_function.hpp"
#include "tripodyn/gen/support_headers.hpp"

namespace tripodyn::gen::detail {

namespace {

// Every emitted function (not trig, which dispatches its kernel itself) is
// compiled twice, for the build's baseline and for AVX2, and the loader picks
// one by the CPU. AVX2 without FMA does the same IEEE operations in the same
// order, so both give the same bits; its three-operand instructions save the
// register copies of SSE2's two-operand ones (tripod15: inverse dynamics
// 1 927 -> 1 397 instructions, mass matrix 1 906 -> 1 530).
constexpr const char* kTargetClones = R"(// Each function below exists for the baseline ISA and for AVX2, chosen when
// the program loads (GNU ifunc); both give the same bits (no FMA: nothing is
// contracted). g++ on x86-64 ELF only; define TRIPODYN_NO_TARGET_CLONES to
// keep the baseline alone.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__) && \
    !defined(TRIPODYN_NO_TARGET_CLONES)
#define TRIPODYN_EMITTED __attribute__((target_clones("avx2", "default")))
#else
#define TRIPODYN_EMITTED
#endif
)";

// The parameters of a function on the number type: `double` becomes T and
// Trig its TrigOf<T> (their spelling in FunctionSpec::params).
std::vector<std::string> typed_params(const std::vector<std::string>& params, const EmitPlan::NumberType& type) {
  if (type.name.empty()) return params;
  std::vector<std::string> out;
  for (std::string p : params) {
    if (const auto at = p.find("Trig&"); at != std::string::npos) p.replace(at, 5, "TrigOf<" + type.name + ">&");
    if (const auto at = p.find("double*"); at != std::string::npos) p.replace(at, 7, type.name + "*");
    out.push_back(p);
  }
  return out;
}

// `void leg3::mass_matrix(...) {` in the source; a static member template of
// the templated header's struct on a number type.
std::string opening(const std::string& scope, const FunctionSpec& f, const std::vector<std::string>& params,
                    const EmitPlan::NumberType& type) {
  const std::string result = f.returns_scalar ? (type.name.empty() ? "double " : type.name + " ") : "void ";
  const std::string head = type.name.empty() ? result + scope : "template <class " + type.name + ">\nstatic " + result;
  return head + f.name + "(" + joined(params, ", ") + ") {\n";
}

// A number the code writes into an output, on the number type.
std::string number(const std::string& text, const EmitPlan::NumberType& type) {
  return type.from_double.empty() ? text : type.from_double + "(" + text + ")";
}

// A mirror's comment and signature (FunctionSpec::mirrors); returns its
// arguments by name, the last one the matrix (it passes all of them on).
std::vector<std::string> write_mirror_opening(std::ostringstream& out, const std::string& scope, const FunctionSpec& f,
                                              const ExpressionGraph::Emitted& code, const EmitPlan::NumberType& type) {
  std::vector<std::string> args;
  for (const auto& p : f.params) args.push_back(p.substr(p.find_last_of(' ') + 1));
  out << "\n// " << f.doc << "\n// " << code.count.summary() << " (in " << f.mirrors << ")\n"
      << opening(scope, f, typed_params(f.params, type), type);
  return args;
}

// A symmetric matrix from the function that writes its lower triangle: one
// copy of the expressions in the generated code (FunctionSpec::mirrors).
// Each entry above the diagonal is written by its own statement, a zero as
// such: tripod15's mass matrix takes as long as when it was emitted in full
// (a loop over the triangle took 15 % longer). The arguments are the
// parameters' names, the last one the matrix.
void write_mirror(std::ostringstream& out, const std::string& scope, const FunctionSpec& f, int nq,
                  const ExpressionGraph::Emitted& code, const EmitPlan::NumberType& type) {
  const std::vector<std::string> args = write_mirror_opening(out, scope, f, code, type);
  const std::string& matrix = args.back();
  out << "  " << f.mirrors << "(" << joined(args, ", ") << ");  // on and below the diagonal; above it by symmetry:\n";
  for (int j = 0; j < nq; ++j)
    for (int i = 0; i < j; ++i) {  // (i, j) above the diagonal, from (j, i); outputs are column-major, in order
      const int above = i + nq * j, below = j + nq * i;
      const std::string target = matrix + "[" + std::to_string(above) + "]";
      const bool zero = f.outputs[static_cast<std::size_t>(below)].second.is_zero();
      out << "  " << target << " = " << (zero ? number("0.0", type) : matrix + "[" + std::to_string(below) + "]") << ";  // "
          << matrix_entry(target, nq) << "\n";
    }
  out << "}\n";
}

// The lower triangle from the function that writes it with the legs' rows
// as lanes (FunctionSpec::mirrors, mass_matrix_lower from
// mass_matrix_lanes): the trunk's rows as they are, each leg's entry out of
// its lane, an entry between two legs (zero) as such; column by column.
void write_unpack(std::ostringstream& out, const std::string& scope, const FunctionSpec& f, int nq,
                  const BranchLaneLayout& b, const ExpressionGraph::Emitted& code, const EmitPlan::NumberType& type) {
  const std::vector<std::string> args = write_mirror_opening(out, scope, f, code, type);
  const std::string& matrix = args.back();
  out << "  alignas(32) " << (type.name.empty() ? "double" : type.name) << " lanes[" << b.width * b.slots()
      << "];  // the legs' rows, a vector of the legs per entry\n"
      << "  " << f.mirrors << "(" << joined(args, ", ") << ", lanes);  // the trunk's rows into " << matrix
      << "; the legs' rows out of their lanes:\n";
  for (int j = 0; j < nq; ++j)
    for (int i = std::max(j, b.trunk); i < nq; ++i) {
      const std::string target = matrix + "[" + std::to_string(i + nq * j) + "]";
      const int packed = i - j + j * nq - j * (j - 1) / 2;  // (i, j) in f.outputs: the lower triangle, column by column
      std::string value;
      if (const int index = b.lane_index(i, j); index >= 0) {
        value = "lanes[" + std::to_string(index) + "]";
      } else if (f.outputs[static_cast<std::size_t>(packed)].second.is_zero()) {
        value = number("0.0", type);  // between two legs
      } else {
        throw std::logic_error("emit: " + matrix_entry(target, nq) + " joins two legs and is not zero");
      }
      out << "  " << target << " = " << value << ";  // " << matrix_entry(target, nq) << "\n";
    }
  out << "}\n";
}

void write_function(std::ostringstream& out, const std::string& scope, const FunctionSpec& f,
                    const ExpressionGraph::Emitted& code, const EmitPlan::NumberType& type, const SplitLimits* split) {
  const std::vector<std::string> params = parameters_used_by(typed_params(f.params, type), code.lines);
  if (split != nullptr && type.name.empty() && write_split_function(out, scope, f, params, code, *split)) return;
  out << "\n// " << f.doc << "\n// " << code.count.summary();
  if (code.vector_statements > 0)
    out << "\n// The repeated legs are computed once, leg l in lane l of " << code.vector_statements
        << " vector temporaries;\n// an operation on a vector counts once above.";
  out << "\n" << (type.name.empty() ? "TRIPODYN_EMITTED\n" : "") << opening(scope, f, params, type);
  for (const auto& line : code.lines) out << "  " << line << "\n";
  if (f.returns_scalar) out << "  return result;\n";
  out << "}\n";
}

void write_dispatcher(std::ostringstream& out, const std::string& model, const SymbolicTree& tree,
                      const ContactDispatcher& d) {
  const std::string out_name = d.what == "position" ? "pos" : d.what == "jacobian" ? "J" : "out";
  out << "\nvoid " << model << "::contact_" << d.what << "(int contact, " << d.params << ") {\n  switch (contact) {\n";
  for (std::size_t k = 0; k < tree.contacts.size(); ++k)
    out << "    case " << k << ": contact_" << tree.contacts[k].name << "_" << d.what << "(" << d.args << "); return;\n";
  out << "    default:\n      static_cast<void>(t); static_cast<void>(q); static_cast<void>(k);\n";
  if (d.what == "jdot_qd") out << "      static_cast<void>(qd);\n";
  out << "      for (int i = 0; i < " << d.size << "; ++i) " << out_name << "[i] = std::nan(\"\");  // no such contact\n  }\n}\n";
}

// trig(): the sincos kernel (tripodyn_sincos.hpp beside the source) over the revolute coordinates.
// When they are consecutive (all bundled models) the kernel reads q and writes t in place: gathering them
// into a local array first costs more than the kernel's arithmetic, since the kernel's vector loads must
// then wait for the scalar stores to retire (tripod15: 41 ns instead of 25).
void write_trig(std::ostringstream& out, const std::string& model, const SymbolicTree& tree, int nq) {
  std::vector<int> revolute;
  for (int k = 0; k < nq; ++k)
    if (tree.in.trig_of_coordinate[static_cast<std::size_t>(k)] >= 0) revolute.push_back(k);
  std::vector<std::string> body;
  const std::size_t n = revolute.size();
  if (n > 0 && revolute.back() - revolute.front() + 1 == static_cast<int>(n)) {
    body.push_back(fmt::format("tripodyn_sincos_widest<{0}>(q + {1}, t.s.data() + {1}, t.c.data() + {1});  // q[{1}..{2}]", n,
                               revolute.front(), revolute.back()));
  } else if (n > 0) {
    std::vector<std::string> angles;
    for (int k : revolute) angles.push_back(fmt::format("q[{}]", k));
    body.push_back(fmt::format("const double angle[{}] = {{{}}};", n, joined(angles, ", ")));
    body.push_back(fmt::format("double s[{0}], c[{0}];", n));
    body.push_back(fmt::format("tripodyn_sincos_widest<{}>(angle, s, c);", n));
    for (std::size_t i = 0; i < n; ++i) {
      body.push_back(fmt::format("t.s[{}] = s[{}];", revolute[i], i));
      body.push_back(fmt::format("t.c[{}] = c[{}];", revolute[i], i));
    }
  }
  out << "void " << model << "::trig(" << joined(parameters_used_by({"const double* q", "Trig& t"}, body), ", ") << ") {\n";
  for (const auto& line : body) out << "  " << line << "\n";
  out << "}\n";
}

// mass_matrix_factorize: D's lower triangle (mass_matrix_lower, or the
// trunk's rows and the legs' lanes), then the factorisation; the solve, its
// two halves and the inverse pivots.
void write_factorization(std::ostringstream& out, const EmitPlan& plan) {
  const LtdlCode& code = *plan.ltdl;
  const std::string& name = plan.name;
  const int nq = plan.nq;
  const std::string lanes_param = code.reads_lanes ? "const double* lanes, " : "";
  if (code.width > 0) {
    out << "\nnamespace {\n// mass_matrix_factorize branch after branch: where a pivot of the lanes is singular, this finds\n"
           "// the first (from the last coordinate down) and reports it with what was computed before it\n"
        << "TRIPODYN_COLD int tripodyn_factorize_branch_by_branch(const double* D, " << lanes_param
        << "double tolerance, const double* reference,\n                                                  " << name
        << "::MassMatrixFactor& f) {\n";
    for (const auto& line : code.branch_by_branch) out << "  " << line << "\n";
    out << "}\n}  // namespace\n";
  }
  out << "\n// D(q) = L^T diag(d) L over the coordinate tree (Featherstone's sparse LTDL, left-looking)\n// "
      << plan.counts.at("mass_matrix_factorize").summary() << " (with mass_matrix_lower's)\nTRIPODYN_EMITTED\nint " << name
      << "::mass_matrix_factorize(const Trig& t, const double* q, const Constants& k, double tolerance, const double* reference,\n"
      << std::string(name.size() + 27, ' ') << "MassMatrixFactor& f) {\n";
  out << "  double D[" << nq * nq << "];  // D's lower triangle: all the factorisation reads\n";
  if (code.reads_lanes) {
    out << "  alignas(32) double lanes[" << plan.model.branch_lanes.width * plan.model.branch_lanes.slots()
        << "];  // the legs' rows of D, a vector of the legs per entry\n  mass_matrix_lanes(t, q, k, D, lanes);  // the trunk's rows into D\n";
  } else {
    out << "  mass_matrix_lower(t, q, k, D);\n";
  }
  for (const auto& line : code.factorize) out << "  " << line << "\n";
  out << "}\n";
  out << "\n// x := D^-1 x: L^T, D and L sweeps\n// " << code.solve_count.summary() << "\nTRIPODYN_EMITTED\nvoid " << name
      << "::mass_matrix_solve(const MassMatrixFactor& f, double* x) {\n";
  for (const auto& line : code.solve) out << "  " << line << "\n";
  out << "}\n";
  out << "\n// x := L^-T x: mass_matrix_solve's L^T sweep\n// " << code.half_solve_count.summary() << "\nTRIPODYN_EMITTED\nvoid " << name
      << "::mass_matrix_half_solve(const MassMatrixFactor& f, double* x) {\n";
  for (const auto& line : code.half_solve) out << "  " << line << "\n";
  out << "}\n";
  out << "\n// x := L^-1 diag(1/d) x: mass_matrix_solve's D and L sweeps\n// " << code.finish_solve_count.summary()
      << "\nTRIPODYN_EMITTED\nvoid " << name << "::mass_matrix_finish_solve(const MassMatrixFactor& f, double* x) {\n";
  for (const auto& line : code.finish_solve) out << "  " << line << "\n";
  out << "}\n";
  out << "\n// inv_d[k] := 1 / d_k\nvoid " << name << "::mass_matrix_inverse_pivots(const MassMatrixFactor& f, double* inv_d) {\n";
  for (const auto& line : code.inverse_pivots) out << "  " << line << "\n";
  out << "}\n";
}

}  // namespace

void write_definition(std::ostringstream& out, const EmitPlan& plan, const FunctionSpec& f, const ExpressionGraph::Emitted& code,
                      const std::string& scope, const EmitPlan::NumberType& type, const SplitLimits* split) {
  if (f.mirrors.empty()) {
    write_function(out, scope, f, code, type, split);
  } else if (plan.model.function(f.mirrors).lane_groups_from >= 0) {  // out of the lanes
    write_unpack(out, scope, f, plan.nq, plan.model.branch_lanes, code, type);
  } else {
    write_mirror(out, scope, f, plan.nq, code, type);
  }
}

std::string emit_source(const EmitPlan& plan, const SplitLimits& split) {
  const std::string& name = plan.name;
  std::ostringstream src;
  src << plan.banner << "\n#include \"" << plan.header_name << "\"\n\n#include <cmath>\n\n#include \"" << kSincosKernelHeader
      << "\"  // beside this file\n";
  if (plan.ltdl) src << "#include \"" << kFactorizationSupportHeader << "\"  // beside this file\n";
  src << "\n" << kTargetClones << "\nnamespace tripodyn::models {\n\n";
  if (plan.uses_lanes()) src << "namespace {\n\n" << lane_type_definition(plan.lane_plan) << "\n}  // namespace\n\n";
  if (plan.ltdl && plan.ltdl->width > 0) src << "namespace {\n\n" << ltdl_lane_types(plan.ltdl->width) << "\n}  // namespace\n\n";
  if (!plan.baked_constants.lines.empty()) {
    src << "namespace {\n// The parameter-only terms of every function, from the baked parameters:\n"
           "// folded by the compiler, never computed at run time.\nusing baked = " << name << "::baked;\n";
    for (const auto& line : plan.baked_constants.lines) src << line << "\n";
    src << "}  // namespace\n\n";
  }
  write_trig(src, name, plan.tree, plan.nq);
  std::vector<std::string> constants{"Constants k;"};
  for (const auto& p : plan.spec.parameters)
    if (p.runtime) constants.push_back("k." + p.name + " = p." + p.name + ";");
  constants.insert(constants.end(), plan.runtime_constants.lines.begin(), plan.runtime_constants.lines.end());
  constants.push_back("return k;");
  src << "\n// The parameter-only terms of every function, once per Params\n// " << plan.runtime_constants.count.summary()
      << "\n" << name << "::Constants " << name << "::constants(" << parameters_used_by({"const Params& p"}, constants)[0]
      << ") {\n";
  for (const auto& line : constants) src << "  " << line << "\n";
  src << "}\n";
  for (const auto& f : plan.functions) write_definition(src, plan, *f.spec, f.code, name + "::", {}, &split);
  if (plan.ltdl) write_factorization(src, plan);
  for (const auto& d : plan.dispatchers) write_dispatcher(src, name, plan.tree, d);
  src << "\n}  // namespace tripodyn::models\n";
  return src.str();
}

}  // namespace tripodyn::gen::detail
