#pragma once
// What the generated header and source are written from: the expression
// graph of every output (common subexpressions found once), the hoisted
// constants, and each function's straight-line code. emit_cpp() builds one
// plan; emit_header.cpp and emit_source.cpp each write one file from it.
// Internal to the generator (not installed).

#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/emit_cpp.hpp"
#include "tripodyn/gen/expression_graph.hpp"
#include "tripodyn/gen/lane_plan.hpp"
#include "ltdl_code.hpp"

namespace tripodyn::gen::detail {

/// contact_<what>(int contact, ...): a switch over the model's contacts.
struct ContactDispatcher {
  std::string what;    ///< "position", "jacobian", "jdot_qd"
  std::string params;  ///< after `int contact, `
  std::string args;    ///< passed on to contact_<name>_<what>
  int size;            ///< entries written (NaN for an unknown contact)
};

struct EmitPlan {
  /// Builds the graph (progress: the CSE stage) and emits every function
  /// and the constants, in the order that names the pool's entries.
  EmitPlan(const DerivedModel& model, std::string model_file_label, const Progress& progress);

  const DerivedModel& model;
  const ModelSpec& spec;
  const SymbolicTree& tree;
  const std::string& name;
  const int nq;
  const std::string model_file_label;
  std::string header_name, source_name;
  std::string banner;  ///< the two lines that open both files

  ExpressionGraph graph;
  ConstantPool pool;
  /// The functions with the repeated legs in lanes (DerivedModel::legs): a
  /// graph of their own over the same program (their inputs carry lanes), and its packs.
  std::optional<ExpressionGraph> lane_graph;
  LanePlan lane_plan;
  /// Some function computes the legs in lanes: the source defines the lane type, the header says which legs.
  bool uses_lanes() const {
    for (const auto& f : functions)
      if (f.code.vector_statements > 0) return true;
    return false;
  }
  struct Function {
    const FunctionSpec* spec;
    ExpressionGraph::Emitted code;
  };
  std::vector<Function> functions;  ///< model.functions, in order
  /// Per function of model.functions: its outputs (target -> node of its
  /// graph; none for a mirror) and their comments ("D(7,7)").
  std::vector<std::vector<std::pair<std::string, int>>> function_outputs;
  std::vector<std::vector<std::string>> function_comments;
  std::map<std::string, std::string> group_comments;  ///< tree node -> "A_thigh (q8, leg A hip pitch)"
  /// The number type code is emitted on: double (name empty), or a template
  /// parameter (emit_templated.cpp).
  struct NumberType {
    std::string name;         ///< "T"
    std::string lanes;        ///< the legs' lanes of T: "LanesOf<T, 4>"
    std::string from_double;  ///< wraps an output that is a double: "as_number<T>"
  };
  /// Function fi's code on `type`, its hoisted terms named by `names`.
  ExpressionGraph::Emitted emit_function(std::size_t fi, ConstantPool& names, const NumberType& type) const;
  std::vector<ContactDispatcher> dispatchers;
  ExpressionGraph::Emitted runtime_constants;  ///< body of constants(): `k.c3 = ...`
  ExpressionGraph::Emitted baked_constants;    ///< `constexpr double k_c3 = ...` (or const)
  std::map<std::string, OperationCount> counts;  ///< per function, and "constants"
  /// mass_matrix_factorize and mass_matrix_solve (ltdl_code.hpp), emitted
  /// with mass_matrix_lower: the runtime's factorisation of D is the model's.
  std::optional<LtdlCode> ltdl;

 private:
  void add_outputs_to_graphs();  ///< every function's outputs into its graph, the lanes planned
  void emit_functions();         ///< functions and counts (a mirror: the mirrored function's)
  void emit_constants();         ///< runtime_constants and baked_constants, graph by graph
};

std::string emit_source(const EmitPlan& plan, const SplitLimits& split);
std::string emit_header(const EmitPlan& plan);
std::string emit_templated(const EmitPlan& plan);
/// One function's definition from its code: `scope` qualifies its name
/// ("leg3::"; empty inside the templated header's struct). With `split`, a
/// long function is written in parts (split_function.hpp).
void write_definition(std::ostringstream& out, const EmitPlan& plan, const FunctionSpec& f, const ExpressionGraph::Emitted& code,
                      const std::string& scope, const EmitPlan::NumberType& type, const SplitLimits* split = nullptr);

/// The parameters `params` ("const double* q") as a definition whose body is
/// `body` writes them: a parameter the body never names keeps its type and
/// loses its name ("const double* /*q*/"), so that nothing unused is named.
std::vector<std::string> parameters_used_by(const std::vector<std::string>& params, const std::vector<std::string>& body);

// Text helpers shared by both files.
std::string joined(const std::vector<std::string>& v, const std::string& sep);
/// "D(2,7)" for the target "D[107]" of a column-major matrix output (D, C:
/// nq x nq; J: 3 x nq); empty for a vector entry.
std::string matrix_entry(const std::string& target, int nq);
/// A C++ string literal for `text` (the parser rejects newlines in docs).
std::string literal(const std::string& raw);
std::string quoted_list(const std::vector<std::string>& v);
/// The default value of a parameter, as the shortest round-tripping double.
std::string param_default(const Parameter& p);

}  // namespace tripodyn::gen::detail
