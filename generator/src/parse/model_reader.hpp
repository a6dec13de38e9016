#pragma once
// Private to the parser (model_parser.cpp and the files it is split into):
// the state of one model file being read, and the name rules shared by them.
//
//   model_names.cpp      which names a model may use; file text quoted in messages
//   yaml_limits.cpp      what a model file may be as YAML (size, NUL, one document, no aliases, depth)
//   yaml_positions.cpp   file:line:column of YAML nodes and of characters inside scalars
//   expression_reader.cpp  expression text -> GiNaC (grammar, names, exact literals, values at the defaults)
//   section_readers.cpp  one reader per top-level key (parameters, derived, coordinates, frames, ...)
//   model_checks.cpp     checks that need the whole file (tree, coordinates on paths, inertia)
//   model_parser.cpp     the order of it all, and the public entry points

#include <yaml-cpp/yaml.h>

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tripodyn/gen/model_parser.hpp"

namespace tripodyn::gen::detail {

const std::set<std::string>& cxx_keywords();
/// Names GiNaC's parser always reads as its own constants (I is the imaginary
/// unit), whatever the symbol table says: no parameter may take them.
const std::set<std::string>& ginac_constants();
/// Names an expression may call; everything else is a symbol.
const std::set<std::string>& expression_functions();
bool is_identifier(const std::string& s);

/// The limits of the format (docs/model-format.md, "Limits"): beyond them a
/// file is refused with a message, never read with unbounded time, memory or stack.
inline constexpr std::size_t kMaxFileBytes = 1 << 20;
inline constexpr std::size_t kMaxNameLength = 64;
inline constexpr std::size_t kMaxExpressionLength = 4000;
inline constexpr std::size_t kMaxNumberLength = 64;
inline constexpr std::size_t kMaxNesting = 64;      ///< parentheses in one expression
inline constexpr std::size_t kMaxSignsInARow = 8;   ///< unary + and - before one operand
inline constexpr long kMaxExponent = 1024;          ///< |p| and q of a numeric exponent p/q
inline constexpr std::size_t kMaxNumberBits = 100000;  ///< size of an exact number while reading
inline constexpr std::size_t kMaxFrames = 256;
inline constexpr std::size_t kMaxCoordinates = 64;
inline constexpr std::size_t kMaxBodies = 256;
inline constexpr std::size_t kMaxContacts = 64;
inline constexpr std::size_t kMaxParameters = 1000;
inline constexpr std::size_t kMaxYamlDepth = 32;    ///< nested YAML collections

/// Empty if `name` may name something in a model file (a parameter, frame,
/// body, contact, the model...), else why not: one rule for every kind.
std::string name_problem(const std::string& name);
/// Text of the file quoted in a message: one line, and not too long (an
/// unclosed quote can make a key of the rest of the file).
std::string clip(const std::string& text);
/// The text of an expression as shown in the generated code's comments: one line.
std::string one_line(std::string text);

/// True if `e` holds no symbol (no parameter, no coordinate).
bool is_constant(const GiNaC::ex& e);
/// The value of `e` in double precision with the symbols in `at` (NaN for
/// any other symbol, for a complex value or a function it does not know).
/// Never throws and never computes exactly: a division by zero is inf.
double numeric_value(const GiNaC::ex& e, const std::map<GiNaC::ex, double, GiNaC::ex_is_less>& at);

/// "" for an inertia tensor (row-major, symmetric, finite) a rigid body can
/// have; else what is wrong with it ("inertia is not positive definite ...",
/// "inertia violates the triangle inequality ..."). The model reader and the
/// URDF importer decide with this one test.
std::string inertia_problem(const std::array<double, 9>& v);

class ModelReader {
 public:
  ModelReader(std::string file, std::vector<ParameterOverride> overrides)
      : file_(std::move(file)), overrides_(std::move(overrides)) {}

  ParseResult run(const std::string& text);

 private:
  using ex = GiNaC::ex;

  std::string file_;
  std::vector<ParameterOverride> overrides_;  // --set name=value, read in place of the file's value
  Diagnostics diags_;
  ModelSpec spec_;
  GiNaC::symtab table_;                      // name -> its symbol, for GiNaC's parser
  // symbol -> value for the names that stand for a value: baked parameters
  // (a number) and derived parameters (their expression, baked values in)
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> substitutions_;
  // the same as kept in the model: derived parameters only (baked ones stay named)
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> named_substitutions_;
  bool substitute_baked_ = false;  // reading a parameter's value: baked ones become numbers
  GiNaC::ex last_full_;            // the last expression read, with every value in
  std::map<std::string, std::string> kind_;  // name -> "parameter" | "derived parameter" | "coordinate"
  std::map<std::string, SourceLocation> declared_at_;  // name -> where kind_ got it
  std::set<std::string> broken_;             // declared, but the definition was in error (already reported)
  std::string defining_;                     // the parameter whose value is being read
  std::set<std::string> coordinate_names_;
  std::vector<std::string> lines_;           // the file's text, for places inside scalars
  // A null value (`key:` with nothing after it) has the mark of whatever
  // token follows it, often on a later line: such values are reported at their key.
  std::map<std::pair<int, int>, YAML::Mark> null_value_key_;

  // yaml_limits.cpp
  std::optional<Diagnostic> yaml_limits(const std::string& text) const;

  // yaml_positions.cpp
  SourceLocation at(const YAML::Node& n) const;
  SourceLocation locate(const YAML::Node& n, std::size_t index) const;
  void note_null_values(const YAML::Node& n, int depth = 0);
  std::optional<Diagnostic> unclosed_flow(const YAML::Mark& stop, const std::string& why) const;

  void error(SourceLocation w, std::string msg) {
    for (auto& c : msg)  // a diagnostic is one line, whatever text of the file it quotes
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    diags_.push_back({file_, w.line, w.column, std::move(msg)});
  }
  void error(const YAML::Node& n, std::string msg) { error(at(n), std::move(msg)); }

  // section_readers.cpp
  bool expect_map(const YAML::Node& n, const std::string& what);
  bool expect_seq(const YAML::Node& n, const std::string& what);
  bool within_limit(const YAML::Node& n, const std::string& what, std::size_t limit);
  void check_keys(const YAML::Node& n, const std::vector<std::string>& allowed, const std::string& what);
  std::optional<std::string> scalar(const YAML::Node& n, const std::string& what);
  std::optional<std::string> name_field(const YAML::Node& parent, const std::string& key, const std::string& what);
  std::string text_field(const YAML::Node& n, const std::string& what);
  bool declare(const YAML::Node& where, const std::string& name, const std::string& kind);
  void read_parameters(const YAML::Node& n);
  bool check_overrides(const YAML::Node& parameters);
  void read_derived(const YAML::Node& n);
  void read_coordinates(const YAML::Node& n);
  void read_gravity(const YAML::Node& root);
  void read_frames(const YAML::Node& n);
  void read_frame(const YAML::Node& n);
  std::optional<std::string> frame_form(const YAML::Node& n, const std::string& frame);
  void add_frame_step(Frame& f, Step::Kind kind, int axis, const YAML::Node& node, const std::string& what);
  bool read_floating(Frame& f, const YAML::Node& fl);
  bool read_steps(Frame& f, const YAML::Node& st);
  void read_bodies(const YAML::Node& n);
  void read_contacts(const YAML::Node& n);
  void read_pinned_contacts(const YAML::Node& n);
  void read_legs(const YAML::Node& n);
  void read_passive(const YAML::Node& n);
  void read_posture(const YAML::Node& n);
  void read_functions(const YAML::Node& n);
  std::optional<std::array<ex, 3>> vector3(const YAML::Node& n, const std::string& what);

  // expression_reader.cpp
  std::optional<ex> expression(const YAML::Node& n, const std::string& what, bool allow_coordinates);
  /// The expression of n, whose grammar and names are checked (literals: its numbers' [start, end)), read by GiNaC with every value in.
  std::optional<ex> checked_expression(const YAML::Node& n, const std::string& what,
                                       const std::vector<std::pair<std::size_t, std::size_t>>& literals);
  std::optional<ex> constant_value(const YAML::Node& n, const std::string& what);
  ex value_of(const std::string& name) const;  ///< what the name stands for in an expression
  double at_defaults(const ex& e) const;
  /// e at the default parameters, evaluated exactly and rounded once to a double.
  double rounded_at_defaults(const ex& e) const;
  bool real_at_defaults(const YAML::Node& n, const ex& e, const std::string& what);

  // model_checks.cpp
  void check_step(Step& s, const YAML::Node& where, const std::string& what);
  void check_tree();
  /// unchecked (the body's `unchecked: true`): only symmetric and finite.
  void check_inertia(const Body& b, const YAML::Node& where, bool unchecked);
  void check_motion();
  void check_legs();
};

}  // namespace tripodyn::gen::detail
