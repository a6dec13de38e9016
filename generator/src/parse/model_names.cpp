// Which names a model file may use (one rule for every kind of name), and
// how its text is quoted in messages.

#include <algorithm>
#include <cctype>

#include "model_reader.hpp"

namespace tripodyn::gen::detail {

const std::set<std::string>& cxx_keywords() {
  static const std::set<std::string> k = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case",
      "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval",
      "constexpr", "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype",
      "default", "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern",
      "false", "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new",
      "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected", "public",
      "register", "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
      "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local", "throw", "true",
      "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
      "wchar_t", "while", "xor", "xor_eq"};
  return k;
}

// Macros of the C and C++ standard library headers (NAN, INFINITY, M_PI,
// errno, assert, linux, ...): the preprocessor would replace such a name in
// the generated code or in any code that includes it.
const std::set<std::string>& standard_macros() {
  static const std::set<std::string> m = {
#include "standard_macros.inc"
  };
  return m;
}

// The members of the generated struct (docs/generated-code.md), now and as
// planned, the namespaces the generated code names and the stems of the
// folder's headers (tripodyn_sincos.hpp, tripodyn_factorization_support.hpp,
// beside every model): a model
// called Params or mass_matrix would not compile, nor a parameter called Params.
// inf and nan are how a non-finite number would be printed: tripodyn-gen
// looks for them in the code it emits (non_finite_number(), text_files.hpp).
const std::set<std::string>& generated_names() {
  static const std::set<std::string> g = [] {
    std::set<std::string> names = {
        "name", "nq", "n_trig", "n_contacts", "n_params", "n_constants", "coordinate_names", "parent",
        "has_tree_parents", "contact_names", "description", "coordinate_docs", "pinned_contacts", "Params",
        "param_names", "param_members", "ParameterInfo", "parameters", "Constants", "constants", "Trig", "trig",
        "Data", "OperationCount", "operation_counts", "std", "tripodyn", "models", "inf", "nan", "baked",
        "model_file", "passive_coordinates", "posture", "mass_matrix_lower", "mass_matrix_lanes",
        "mass_matrix_lanes_layout", "BranchLanes", "tripodyn_lanes4", "tripodyn_store_lanes",
        "tripodyn_sincos", "legs", "Leg", "param", "n_frames", "frame_names", "frame_parents", "contact_frames",
        "mass_matrix_factorize", "mass_matrix_solve", "mass_matrix_half_solve", "mass_matrix_finish_solve",
        "mass_matrix_inverse_pivots", "MassMatrixFactor", "tripodyn_pivot_test", "tripodyn_pivot_passes",
        "tripodyn_regular", "tripodyn_singular", "TRIPODYN_COLD", "tripodyn_ltdl_lanes", "tripodyn_ltdl_load",
        "tripodyn_ltdl_store", "tripodyn_ltdl_mask", "tripodyn_lane_pivots", "tripodyn_lane_pivot", "tripodyn_lane_any",
        "tripodyn_lane_reference", "tripodyn_lane_ratios", "tripodyn_factorize_branch_by_branch",
        "TRIPODYN_LTDL_LANES_OP", "tripodyn_factorization_support", "tripodyn_ltdl_vector", "tripodyn_ltdl_vector_of",
        "tripodyn_lane_pivots_of", "TRIPODYN_LTDL_VECTORS"};
    names.insert(kGeneratedFunctions.begin(), kGeneratedFunctions.end());  // every emitted function's name
    return names;
  }();
  return g;
}

const std::set<std::string>& ginac_constants() {
  static const std::set<std::string> c = {"I", "Pi", "Euler", "Catalan"};
  return c;
}

const std::set<std::string>& expression_functions() {
  static const std::set<std::string> f = {"sin", "cos", "tan", "sqrt", "exp", "log",
                                          "asin", "acos", "atan", "abs"};
  return f;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::string name_problem(const std::string& name) {
  if (!is_identifier(name)) return "is not a valid name (letters, digits, _)";
  if (name.size() > kMaxNameLength)
    return "is too long (" + std::to_string(name.size()) + " characters; a name has at most " +
           std::to_string(kMaxNameLength) + ")";
  if (name[0] == '_') return "is not a valid name (it starts with a letter: a leading _ is reserved in C++)";
  if (name.find("__") != std::string::npos) return "is not a valid name (a double _ is reserved in C++)";
  if (cxx_keywords().count(name)) return "is reserved (a C++ keyword)";
  if (standard_macros().count(name)) return "is reserved (a macro of the C/C++ standard library)";
  if (generated_names().count(name)) return "is reserved (a name the generated code uses)";
  return "";
}

std::string clip(const std::string& text) {
  std::string t = text.substr(0, 60);
  for (auto& c : t)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return text.size() > 60 ? t + "..." : t;
}

std::string one_line(std::string text) {
  for (auto& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace tripodyn::gen::detail
