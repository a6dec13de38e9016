// The generated source: the sincos kernel, the baked constants, trig(),
// constants(), then one function per quantity (grouped, commented by tree
// node) and the contact dispatchers.

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "emit_plan.hpp"
#include "tripodyn/gen/sincos_kernel.hpp"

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

// A mirror's comment and signature (FunctionSpec::mirrors); returns its
// arguments by name, the last one the matrix.
std::vector<std::string> write_mirror_opening(std::ostringstream& out, const std::string& model, const FunctionSpec& f,
                                              const ExpressionGraph::Emitted& code) {
  std::vector<std::string> params, args;
  for (const auto& p : f.params) {
    params.push_back("[[maybe_unused]] " + p);
    args.push_back(p.substr(p.find_last_of(' ') + 1));
  }
  out << "\n// " << f.doc << "\n// " << code.count.summary() << " (in " << f.mirrors << ")\n"
      << "void " << model << "::" << f.name << "(" << joined(params, ", ") << ") {\n";
  return args;
}

// A symmetric matrix from the function that writes its lower triangle: one
// copy of the expressions in the generated code (FunctionSpec::mirrors).
// Each entry above the diagonal is written by its own statement, a zero as
// such: tripod15's mass matrix takes as long as when it was emitted in full
// (a loop over the triangle took 15 % longer). The arguments are the
// parameters' names, the last one the matrix.
void write_mirror(std::ostringstream& out, const std::string& model, const FunctionSpec& f, int nq,
                  const ExpressionGraph::Emitted& code) {
  const std::vector<std::string> args = write_mirror_opening(out, model, f, code);
  const std::string& matrix = args.back();
  out << "  " << f.mirrors << "(" << joined(args, ", ") << ");  // on and below the diagonal; above it by symmetry:\n";
  for (int j = 0; j < nq; ++j)
    for (int i = 0; i < j; ++i) {  // (i, j) above the diagonal, from (j, i); outputs are column-major, in order
      const int above = i + nq * j, below = j + nq * i;
      const std::string target = matrix + "[" + std::to_string(above) + "]";
      const bool zero = f.outputs[static_cast<std::size_t>(below)].second.is_zero();
      out << "  " << target << " = " << (zero ? "0.0" : matrix + "[" + std::to_string(below) + "]") << ";  // "
          << matrix_entry(target, nq) << "\n";
    }
  out << "}\n";
}

// The lower triangle from the function that writes it with the legs' rows
// as lanes (FunctionSpec::mirrors, mass_matrix_lower from
// mass_matrix_lanes): the trunk's rows as they are, each leg's entry out of
// its lane, an entry between two legs (zero) as such; column by column.
void write_unpack(std::ostringstream& out, const std::string& model, const FunctionSpec& f, int nq,
                  const BranchLaneLayout& b, const ExpressionGraph::Emitted& code) {
  const std::vector<std::string> args = write_mirror_opening(out, model, f, code);
  const std::string& matrix = args.back();
  out << "  alignas(32) double lanes[" << b.width * b.slots() << "];  // the legs' rows, a vector of the legs per entry\n"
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
        value = "0.0";  // between two legs
      } else {
        throw std::logic_error("emit: " + matrix_entry(target, nq) + " joins two legs and is not zero");
      }
      out << "  " << target << " = " << value << ";  // " << matrix_entry(target, nq) << "\n";
    }
  out << "}\n";
}

void write_function(std::ostringstream& out, const std::string& model, const FunctionSpec& f,
                    const ExpressionGraph::Emitted& code) {
  std::vector<std::string> params;
  for (const auto& p : f.params) params.push_back("[[maybe_unused]] " + p);
  out << "\n// " << f.doc << "\n// " << code.count.summary();
  if (code.vector_statements > 0)
    out << "\n// The repeated legs are computed once, leg l in lane l of " << code.vector_statements
        << " vector temporaries;\n// an operation on a vector counts once above.";
  out << "\nTRIPODYN_EMITTED\n"
      << (f.returns_scalar ? "double " : "void ") << model << "::" << f.name << "(" << joined(params, ", ") << ") {\n";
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

// trig(): the sincos kernel (generator/data/tripodyn_sincos.inc, verbatim) over the revolute coordinates.
// When they are consecutive (all bundled models) the kernel reads q and writes t in place: gathering them
// into a local array first costs more than the kernel's arithmetic, since the kernel's vector loads must
// then wait for the scalar stores to retire (tripod15: 41 ns instead of 25).
void write_trig(std::ostringstream& out, const std::string& model, const SymbolicTree& tree, int nq) {
  std::vector<int> revolute;
  for (int k = 0; k < nq; ++k)
    if (tree.in.trig_of_coordinate[static_cast<std::size_t>(k)] >= 0) revolute.push_back(k);
  out << "void " << model << "::trig([[maybe_unused]] const double* q, [[maybe_unused]] Trig& t) {\n";
  const std::size_t n = revolute.size();
  if (n > 0 && revolute.back() - revolute.front() + 1 == static_cast<int>(n)) {
    out << fmt::format("  tripodyn_sincos_widest<{0}>(q + {1}, t.s.data() + {1}, t.c.data() + {1});  // q[{1}..{2}]\n", n,
                       revolute.front(), revolute.back());
  } else if (n > 0) {
    std::vector<std::string> angles;
    for (int k : revolute) angles.push_back(fmt::format("q[{}]", k));
    out << fmt::format("  const double angle[{0}] = {{{1}}};\n  double s[{0}], c[{0}];\n  tripodyn_sincos_widest<{0}>(angle, s, c);\n",
                       n, joined(angles, ", "));
    for (std::size_t i = 0; i < n; ++i) out << fmt::format("  t.s[{0}] = s[{1}];\n  t.c[{0}] = c[{1}];\n", revolute[i], i);
  }
  out << "}\n";
}

}  // namespace

std::string emit_source(const EmitPlan& plan) {
  const std::string& name = plan.name;
  std::ostringstream src;
  src << plan.banner << "\n#include \"" << plan.header_name << "\"\n\n#include <bit>\n#include <cmath>\n#include <cstdint>\n\n"
      << kTargetClones << "\nnamespace tripodyn::models {\n\nnamespace {\n\n" << kSincosKernelSource << "\n";
  if (plan.uses_lanes()) src << lane_type_definition(plan.lane_plan) << "\n";
  src << "}  // namespace\n\n";
  if (!plan.baked_constants.lines.empty()) {
    src << "namespace {\n// The parameter-only terms of every function, from the baked parameters:\n"
           "// folded by the compiler, never computed at run time.\nusing baked = " << name << "::baked;\n";
    for (const auto& line : plan.baked_constants.lines) src << line << "\n";
    src << "}  // namespace\n\n";
  }
  write_trig(src, name, plan.tree, plan.nq);
  src << "\n// The parameter-only terms of every function, once per Params\n// " << plan.runtime_constants.count.summary()
      << "\n" << name << "::Constants " << name << "::constants([[maybe_unused]] const Params& p) {\n  Constants k;\n";
  for (const auto& p : plan.spec.parameters)
    if (p.runtime) src << "  k." << p.name << " = p." << p.name << ";\n";
  for (const auto& line : plan.runtime_constants.lines) src << "  " << line << "\n";
  src << "  return k;\n}\n";
  for (const auto& f : plan.functions) {
    if (f.spec->mirrors.empty()) {
      write_function(src, name, *f.spec, f.code);
    } else if (plan.model.function(f.spec->mirrors).lane_groups_from >= 0) {  // out of the lanes
      write_unpack(src, name, *f.spec, plan.nq, plan.model.branch_lanes, f.code);
    } else {
      write_mirror(src, name, *f.spec, plan.nq, f.code);
    }
  }
  for (const auto& d : plan.dispatchers) write_dispatcher(src, name, plan.tree, d);
  src << "\n}  // namespace tripodyn::models\n";
  return src.str();
}

}  // namespace tripodyn::gen::detail
