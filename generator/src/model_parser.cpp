// Model file parser: YAML (yaml-cpp) -> ModelSpec, with every mistake
// reported as file:line:column. Validation that needs the whole file (cycles
// in the parents, coordinates used twice or never) runs after the reading.

#include "tripodyn/gen/model_parser.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

namespace tripodyn::gen {
namespace {

using GiNaC::ex;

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

// Names GiNaC's parser always reads as its own constants (I is the imaginary
// unit), whatever the symbol table says: no parameter may take them.
const std::set<std::string>& ginac_constants() {
  static const std::set<std::string> c = {"I", "Pi", "Euler", "Catalan"};
  return c;
}

// Names an expression may call; everything else is a symbol.
const std::set<std::string>& expression_functions() {
  static const std::set<std::string> f = {"sin", "cos", "tan", "sqrt", "exp", "log",
                                          "asin", "acos", "atan", "abs"};
  return f;
}

bool is_identifier(const std::string& s) {
  static const std::regex id("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, id);
}

// Text of the file quoted in a message: one line, and not too long (an
// unclosed quote can make a key of the rest of the file).
std::string clip(const std::string& text) {
  std::string t = text.substr(0, 60);
  for (auto& c : t)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return text.size() > 60 ? t + "..." : t;
}

// What the derivation and the code generator cannot take, as a message
// (empty if nothing): a power whose exponent is not a number, and abs() of
// a runtime parameter (GiNaC squares it into x*conjugate(x)). Baked
// parameters are numbers by now.
std::string unsupported(const ex& e) {
  auto shown = [](const ex& x) {
    std::ostringstream s;
    s << x;
    return clip(s.str());
  };
  if (GiNaC::is_a<GiNaC::power>(e) && !GiNaC::is_a<GiNaC::numeric>(e.op(1)))
    return "the exponent " + shown(e.op(1)) + " is not a number (for a^b write exp(b*log(a)))";
  if (GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "abs" &&
      !GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(e.op(0))))
    return "abs() takes only constants (numbers, pi, baked parameters), not " + shown(e.op(0));
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (auto why = unsupported(e.op(i)); !why.empty()) return why;
  return "";
}

// `e` with the baked parameters replaced by their values inside exponents
// (x^n needs a number n; the rest of an expression keeps the names).
struct NumericExponents : GiNaC::map_function {
  const GiNaC::exmap& baked;
  explicit NumericExponents(const GiNaC::exmap& b) : baked(b) {}
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::power>(e)) return GiNaC::pow((*this)(e.op(0)), e.op(1).subs(baked));
    return e.nops() == 0 ? e : e.map(*this);
  }
};
ex numeric_exponents(const ex& e, const GiNaC::exmap& baked) {
  NumericExponents f(baked);
  return f(e);
}

class Parser {
 public:
  Parser(std::string file) : file_(std::move(file)) {}

  ParseResult run(const std::string& text);

 private:
  std::string file_;
  Diagnostics diags_;
  ModelSpec spec_;
  GiNaC::symtab table_;                      // name -> expression, for GiNaC's parser
  std::map<std::string, std::string> kind_;  // name -> "parameter" | "derived parameter" | "coordinate"
  std::map<std::string, SourceLocation> declared_at_;  // name -> where kind_ got it
  std::set<std::string> broken_;             // declared, but the definition was in error (already reported)
  std::string defining_;                     // the parameter whose value is being read
  std::set<std::string> coordinate_names_;
  GiNaC::exmap baked_;
  bool substitute_baked_ = false;            // reading a parameter's value: baked ones become numbers
  std::vector<std::string> lines_;           // the file's text, for places inside scalars
  // A null value (`key:` with nothing after it) has the mark of whatever
  // token follows it, often on a later line: such values are reported at their key.
  std::map<std::pair<int, int>, YAML::Mark> null_value_key_;

  SourceLocation at(const YAML::Node& n) const {
    if (!n) return {1, 1};  // a node that does not exist has no place; callers avoid this
    YAML::Mark m = n.Mark();
    if (n.IsNull()) {
      const auto k = null_value_key_.find({m.line, m.column});
      if (k != null_value_key_.end()) m = k->second;
    }
    if (m.is_null()) return {1, 1};
    return {m.line + 1, m.column + 1};
  }
  SourceLocation locate(const YAML::Node& n, std::size_t index) const;
  void error(SourceLocation w, std::string msg) {
    for (auto& c : msg)  // a diagnostic is one line, whatever text of the file it quotes
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    diags_.push_back({file_, w.line, w.column, std::move(msg)});
  }
  void error(const YAML::Node& n, std::string msg) { error(at(n), std::move(msg)); }

  bool expect_map(const YAML::Node& n, const std::string& what) {
    if (n.IsMap()) return true;
    error(n, what + " must be a mapping");
    return false;
  }
  bool expect_seq(const YAML::Node& n, const std::string& what) {
    if (n.IsSequence()) return true;
    error(n, what + " must be a list");
    return false;
  }
  /// Reports keys of `n` not in `allowed`, and keys given twice (yaml-cpp
  /// keeps both, and a lookup would silently see only the first).
  void check_keys(const YAML::Node& n, const std::vector<std::string>& allowed, const std::string& what) {
    std::map<std::string, SourceLocation> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        error(kv.first, "unknown key '" + clip(key) + "' in " + what + " (expected one of: " + list + ")");
      } else if (const auto first = seen.find(key); first != seen.end()) {
        error(kv.first, "key '" + key + "' is given twice in " + what + " (first at line " +
                            std::to_string(first->second.line) + ")");
      } else {
        seen[key] = at(kv.first);
      }
    }
  }
  std::optional<std::string> scalar(const YAML::Node& n, const std::string& what) {
    if (!n.IsScalar()) {
      error(n, what + (n.IsNull() ? " has no value" : " must be a single value"));
      return std::nullopt;
    }
    return n.Scalar();
  }
  std::optional<std::string> name_field(const YAML::Node& parent, const std::string& key, const std::string& what) {
    const YAML::Node n = parent[key];
    if (!n) {
      error(parent, what + ": missing '" + key + "'");
      return std::nullopt;
    }
    auto s = scalar(n, what + " " + key);
    if (s && !is_identifier(*s)) {
      error(n, what + " " + key + " '" + clip(*s) + "' is not a valid name (letters, digits, _)");
      return std::nullopt;
    }
    return s;
  }
  /// Free text (doc, description) goes into comments of the generated code:
  /// one line, and no backslash at its end (that would continue the comment).
  std::string text_field(const YAML::Node& n, const std::string& what) {
    if (!n || n.IsNull()) return "";
    if (!n.IsScalar()) {
      error(n, what + " must be a single line of text");
      return "";
    }
    std::string t = n.Scalar();
    while (!t.empty() && (t.back() == '\n' || t.back() == '\r' || t.back() == ' ')) t.pop_back();
    if (t.find_first_of("\n\r") != std::string::npos) {
      error(n, what + " must be a single line of text");
      return "";
    }
    if (!t.empty() && t.back() == '\\') {
      error(n, what + " may not end with a backslash");
      return "";
    }
    return t;
  }

  std::optional<ex> expression(const YAML::Node& n, const std::string& what, bool allow_coordinates);
  std::optional<ex> constant_value(const YAML::Node& n, const std::string& what);
  bool declare(const YAML::Node& where, const std::string& name, const std::string& kind);

  void read_parameters(const YAML::Node& n);
  void read_derived(const YAML::Node& n);
  void read_coordinates(const YAML::Node& n);
  void read_gravity(const YAML::Node& root);
  void read_frames(const YAML::Node& n);
  void read_frame(const YAML::Node& n);
  void read_bodies(const YAML::Node& n);
  void read_contacts(const YAML::Node& n);
  void read_pinned_contacts(const YAML::Node& n);
  void read_passive(const YAML::Node& n);
  void read_posture(const YAML::Node& n);
  std::optional<std::array<ex, 3>> vector3(const YAML::Node& n, const std::string& what);

  void check_step(Step& s, const YAML::Node& where, const std::string& what);
  void check_tree();
  void check_inertia(const Body& b, const YAML::Node& where);
  double at_defaults(const ex& e) const;
  bool real_at_defaults(const YAML::Node& n, const ex& e, const std::string& what);

  void note_null_values(const YAML::Node& n, int depth = 0);
  std::optional<Diagnostic> unclosed_flow(const YAML::Mark& stop, const std::string& why) const;
};

// Decimal literals become exact rationals ("0.12" -> "(12/100)") so that
// baked constants fold exactly.
std::string rationalize_literals(const std::string& text) {
  static const std::regex lit(R"((^|[^A-Za-z0-9_.])((\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)?))");
  std::string out;
  auto begin = text.cbegin();
  std::smatch m;
  while (std::regex_search(begin, text.cend(), m, lit)) {
    out.append(begin, m[2].first);
    std::string mant = m[3].str();
    int exp10 = m[4].matched ? std::stoi(m[4].str().substr(1)) : 0;
    std::string digits;
    int frac = 0;
    const auto dot = mant.find('.');
    if (dot == std::string::npos) {
      digits = mant;
    } else {
      digits = mant.substr(0, dot) + mant.substr(dot + 1);
      frac = static_cast<int>(mant.size() - dot - 1);
    }
    if (digits.empty()) digits = "0";
    const int scale = frac - exp10;
    if (scale > 0) {
      out += "(" + digits + "/1" + std::string(static_cast<std::size_t>(scale), '0') + ")";
    } else {
      out += "(" + digits + std::string(static_cast<std::size_t>(-scale), '0') + ")";
    }
    begin = m[2].second;
  }
  out.append(begin, text.cend());
  return out;
}

// The text of an expression as shown in the generated code's comments: one line.
std::string one_line(std::string text) {
  for (auto& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// Where character `index` of a scalar's value stands in the file. The value
// is what yaml-cpp made of the source (quotes removed, escapes decoded, lines
// folded), so the source is walked from the scalar's mark, matching the
// value's non-blank characters one by one; blanks and line breaks may differ.
// Where the walk does not add up, the scalar's own place is the answer.
SourceLocation Parser::locate(const YAML::Node& n, std::size_t index) const {
  const SourceLocation fallback = at(n);
  const std::string value = n.Scalar();
  const YAML::Mark m = n.Mark();
  if (m.is_null() || index >= value.size() || m.line < 0 || static_cast<std::size_t>(m.line) >= lines_.size())
    return fallback;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::size_t want = 0;  // non-blank characters of the value before `index`
  for (std::size_t i = 0; i < index; ++i)
    if (!blank(value[i])) ++want;
  if (blank(value[index])) return fallback;

  std::size_t line = static_cast<std::size_t>(m.line), col = static_cast<std::size_t>(m.column);
  auto here = [&]() -> char { return col < lines_[line].size() ? lines_[line][col] : '\n'; };
  auto next_line = [&]() -> bool {
    if (line + 1 >= lines_.size()) return false;
    ++line;
    col = 0;
    return true;
  };
  // node properties (&anchor, !tag) come before the scalar itself
  while (here() == '&' || here() == '!') {
    while (!blank(here())) ++col;
    while (here() == ' ' || here() == '\t') ++col;
  }
  const char style = here();
  if (style == '"' || style == '\'') {
    ++col;
  } else if (style == '|' || style == '>') {
    if (!next_line()) return fallback;  // the header line holds only indicators and a comment
  }
  for (std::size_t seen = 0;;) {
    // skip blanks and line breaks of the source
    while (blank(here())) {
      if (col >= lines_[line].size()) {
        if (!next_line()) return fallback;
      } else {
        ++col;
      }
    }
    // one character of the value, as written in the source
    std::size_t width = 1;
    bool value_blank = false;
    if (style == '"' && here() == '\\') {
      const char e = col + 1 < lines_[line].size() ? lines_[line][col + 1] : '\n';
      if (e == '\n') {  // an escaped line break joins the lines
        if (!next_line()) return fallback;
        continue;
      }
      width = e == 'x' ? 4 : e == 'u' ? 6 : e == 'U' ? 10 : 2;
      value_blank = e == 'n' || e == 't' || e == 'r' || e == ' ' || e == '\t';
      if (e == 'x' || e == 'u' || e == 'U') {
        const std::string hex = lines_[line].substr(col + 2, width - 2);
        const long code = std::strtol(hex.c_str(), nullptr, 16);
        value_blank = code == ' ' || code == '\t' || code == '\n' || code == '\r';
      }
    } else if (style == '\'' && here() == '\'' && col + 1 < lines_[line].size() && lines_[line][col + 1] == '\'') {
      width = 2;  // '' stands for one quote
    } else if ((style == '"' || style == '\'') && here() == style) {
      return fallback;  // the closing quote: the walk went wrong
    }
    if (!value_blank) {
      if (seen == want) {
        if (width == 1 && here() != value[index]) return fallback;
        return {static_cast<int>(line) + 1, static_cast<int>(col) + 1};
      }
      ++seen;
    }
    col += width;
  }
}

std::optional<ex> Parser::expression(const YAML::Node& n, const std::string& what, bool allow_coordinates) {
  if (n.IsNull()) {
    error(n, what + " has no value");
    return std::nullopt;
  }
  if (!n.IsScalar()) {
    error(n, what + " must be an expression (a single value)");
    return std::nullopt;
  }
  const std::string text = n.Scalar();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    error(n, what + " is empty");
    return std::nullopt;
  }
  auto fail = [&](std::size_t pos, const std::string& msg) -> std::optional<ex> {
    error(locate(n, pos), what + ": " + msg);
    return std::nullopt;
  };
  // One pass from left to right checks the grammar GiNaC's parser accepts
  // and every name, so that the first mistake is reported at its own column
  // (GiNaC's own messages have no column, and an empty call crashes it).
  //   expression = ["+"|"-"]... operand {("+"|"-"|"*"|"/"|"^") ["+"|"-"]... operand}
  //   operand    = number | name | function "(" expression ")" | "(" expression ")"
  auto is_digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  auto is_name_start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  auto is_name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  std::vector<std::size_t> open;        // positions of the '(' not yet closed
  std::vector<char> last_op{'\0'};      // the last binary operator, per nesting depth
  bool want_operand = true;
  std::size_t last_op_pos = 0;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
      while (i < text.size() && is_digit(text[i])) ++i;
      if (i < text.size() && text[i] == '.') ++i;
      while (i < text.size() && is_digit(text[i])) ++i;
      int exponent = 0;
      if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
        if (j < text.size() && is_digit(text[j])) {
          const std::size_t digits = j;
          while (j < text.size() && is_digit(text[j])) ++j;
          exponent = j - digits > 4 ? 100000 : std::stoi(text.substr(digits, j - digits));
          i = j;
        }
      }
      const std::string number = text.substr(start, i - start);
      if (!want_operand) return fail(start, "missing operator before '" + clip(number) + "'");
      if (exponent > 300) return fail(start, "the number '" + clip(number) + "' is out of range");
      want_operand = false;
      continue;
    }
    if (is_name_start(c)) {
      while (i < text.size() && is_name_char(text[i])) ++i;
      const std::string name = text.substr(start, i - start);
      if (!want_operand) return fail(start, "missing operator before '" + clip(name) + "'");
      std::size_t after = i;
      while (after < text.size() && (text[after] == ' ' || text[after] == '\t')) ++after;
      const auto k = kind_.find(name);
      if (after < text.size() && text[after] == '(') {
        if (!expression_functions().count(name)) {
          if (k != kind_.end() || name == "pi")
            return fail(start, "'" + name + "' is a " + (k != kind_.end() ? k->second : "constant") +
                                   ", not a function (write " + name + "*(...) for a product)");
          return fail(start, "unknown function '" + name +
                                 "' (the functions are sin, cos, tan, sqrt, exp, log, asin, acos, atan, abs)");
        }
        continue;  // the '(' comes next, still wanting an operand
      }
      want_operand = false;
      if (name == "pi") continue;
      if (name == defining_) return fail(start, "'" + name + "' is used in its own definition");
      if (k == kind_.end()) {
        if (expression_functions().count(name)) return fail(start, "'" + name + "' is a function: write " + name + "(...)");
        return fail(start, "unknown symbol '" + name + "'");
      }
      if (broken_.count(name)) return std::nullopt;  // its definition was reported already
      if (k->second == "coordinate" && !allow_coordinates) {
        error(locate(n, start), what + " may not depend on the coordinate '" + name + "'");
        return std::nullopt;
      }
      continue;
    }
    ++i;
    switch (c) {
      case '+':
      case '-':
        if (!want_operand) {
          last_op.back() = c;
          want_operand = true;
        }
        last_op_pos = start;
        break;
      case '*':
      case '/':
      case '^':
        if (want_operand) {
          const bool power = c == '*' && start > 0 && text[start - 1] == '*';
          return fail(start, std::string("unexpected '") + c + "'" + (power ? " (powers are written ^)" : ""));
        }
        if (c == '^' && last_op.back() == '^')
          return fail(start, "a^b^c is ambiguous: write (a^b)^c or a^(b^c)");
        last_op.back() = c;
        last_op_pos = start;
        want_operand = true;
        break;
      case '(':
        if (!want_operand) return fail(start, "missing operator before '('");
        open.push_back(start);
        last_op.push_back('\0');
        break;
      case ')':
        if (open.empty()) return fail(start, "')' has no matching '('");
        if (want_operand) return fail(start, "expected an expression before ')'");
        open.pop_back();
        last_op.pop_back();
        break;
      case ',':
        return fail(start, "unexpected ',' (every function takes one argument)");
      default: {
        std::size_t end = i;  // a whole UTF-8 character in the message
        while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
        return fail(start, "unexpected character '" + text.substr(start, end - start) + "'");
      }
    }
  }
  if (!open.empty()) return fail(open.back(), "'(' has no matching ')'");
  if (want_operand) return fail(last_op_pos, "the expression ends after '" + std::string(1, text[last_op_pos]) + "'");
  try {
    GiNaC::parser reader(table_, true);
    // Baked parameters stay symbols (the emitted code names them), except in a
    // parameter's own value and in exponents, which must be numbers.
    ex e = reader(rationalize_literals(text));
    e = substitute_baked_ ? e.subs(baked_) : numeric_exponents(e, baked_);
    if (const std::string why = unsupported(e.subs(baked_)); !why.empty()) {
      error(n, what + ": '" + clip(text) + "': " + why);
      return std::nullopt;
    }
    return e;
  } catch (const std::exception& err) {
    std::string why = err.what();
    why = why.substr(0, why.find('\n'));
    const std::string prefix = "GiNaC: parse error at line 0, column 0: ";
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    error(n, what + ": cannot evaluate '" + clip(text) + "': " + why);
    return std::nullopt;
  }
}

double Parser::at_defaults(const ex& e) const {
  try {
    GiNaC::exmap values = spec_.default_values();
    for (const auto& q : spec_.q) values[q] = 0;  // a step's constant part
    const ex v = GiNaC::evalf(e.subs(values));
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return std::nan("");
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  } catch (const std::exception&) {  // e.g. a division by zero at the default values
    return std::nan("");
  }
}

// An expression that is no real number at the default parameters (a
// division by zero, log(-1), asin(2)) would put NaN into the generated code.
bool Parser::real_at_defaults(const YAML::Node& n, const ex& e, const std::string& what) {
  if (std::isfinite(at_defaults(e))) return true;
  error(n, what + ": '" + clip(n.Scalar()) + "' is not a finite real number at the default parameters");
  return false;
}

std::optional<ex> Parser::constant_value(const YAML::Node& n, const std::string& what) {
  auto e = expression(n, what, false);
  if (!e) return std::nullopt;
  const ex v = GiNaC::evalf(*e);
  if (!GiNaC::is_a<GiNaC::numeric>(v)) {
    std::string uses;
    for (const auto& p : spec_.parameters)
      if (p.runtime && e->has(p.symbol)) {
        uses = p.name;
        break;
      }
    error(n, what + ": the value '" + clip(n.Scalar()) + "' is not a number" +
                 (uses.empty() ? "" : ": it uses the runtime parameter '" + uses + "'") +
                 " (a value may use numbers, pi and baked parameters; formulas of runtime parameters go under derived)");
    return std::nullopt;
  }
  if (!GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
    error(n, what + ": the value '" + clip(n.Scalar()) + "' is not a real number");
    return std::nullopt;
  }
  if (!std::isfinite(GiNaC::ex_to<GiNaC::numeric>(v).to_double())) {
    error(n, what + ": the value '" + clip(n.Scalar()) + "' is not a finite number");
    return std::nullopt;
  }
  return e;
}

bool Parser::declare(const YAML::Node& where, const std::string& name, const std::string& kind) {
  if (!is_identifier(name)) {
    error(where, kind + " name '" + clip(name) + "' is not a valid name (letters, digits, _)");
    return false;
  }
  std::string why;
  if (cxx_keywords().count(name)) why = "a C++ keyword";
  if (name == "pi") why = "the constant pi";
  if (expression_functions().count(name)) why = "a function";
  if (ginac_constants().count(name)) why = "a constant of GiNaC's expression reader";
  if (!why.empty()) {
    error(where, kind + " name '" + name + "' is reserved (" + why + ")");
    if (name != "pi" && !expression_functions().count(name)) {
      kind_[name] = kind;  // later uses are not reported again
      broken_.insert(name);
    }
    return false;
  }
  if (kind_.count(name)) {
    const std::string first = std::to_string(declared_at_[name].line);
    if (kind_[name] == kind)
      error(where, kind + " '" + name + "' is defined twice (first at line " + first + ")");
    else
      error(where, kind + " '" + name + "' is already defined as a " + kind_[name] + " (line " + first + ")");
    return false;
  }
  kind_[name] = kind;
  declared_at_[name] = at(where);
  return true;
}

void Parser::read_parameters(const YAML::Node& n) {
  if (!n) return;
  if (!expect_map(n, "parameters")) return;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    if (!declare(kv.first, name, "parameter")) continue;
    Parameter p;
    p.name = name;
    p.where = at(kv.first);
    broken_.insert(name);  // until its value is read
    // yaml-cpp nodes are references: assigning one would overwrite the file's node, so reset()
    YAML::Node value;
    value.reset(kv.second);
    if (kv.second.IsMap()) {
      check_keys(kv.second, {"value", "baked", "doc"}, "parameter '" + name + "'");
      const YAML::Node given = kv.second["value"];  // reset() would throw on a missing node
      if (!given) {
        error(kv.second, "parameter '" + name + "': missing 'value'");
        continue;
      }
      value.reset(given);
      if (kv.second["baked"]) {
        const std::string b = kv.second["baked"].Scalar();
        if (b != "true" && b != "false") {
          error(kv.second["baked"], "parameter '" + name + "': baked must be true or false");
          continue;
        }
        p.runtime = b != "true";
      }
      p.doc = text_field(kv.second["doc"], "parameter '" + name + "' doc");
    }
    defining_ = name;
    substitute_baked_ = true;
    auto v = constant_value(value, "parameter '" + name + "'");
    substitute_baked_ = false;
    defining_.clear();
    if (!v) continue;
    p.value = *v;
    p.value_text = one_line(value.Scalar());
    p.symbol = GiNaC::symbol(name);
    table_[name] = p.symbol;  // baked ones too: the emitted code refers to them by name
    if (!p.runtime) baked_[p.symbol] = *v;
    broken_.erase(name);
    spec_.parameters.push_back(p);
  }
}

void Parser::read_derived(const YAML::Node& n) {
  if (!n) return;
  if (!expect_map(n, "derived")) return;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    if (!declare(kv.first, name, "derived parameter")) continue;
    defining_ = name;
    auto e = expression(kv.second, "derived '" + name + "'", false);
    defining_.clear();
    if (!e || !real_at_defaults(kv.second, *e, "derived '" + name + "'")) {
      broken_.insert(name);
      continue;
    }
    table_[name] = *e;
    spec_.derived.push_back({name, one_line(kv.second.Scalar()), *e, at(kv.first)});
  }
}

void Parser::read_coordinates(const YAML::Node& n) {
  if (!n) {
    error(SourceLocation{1, 1}, "missing 'coordinates'");
    return;
  }
  if (!expect_seq(n, "coordinates")) return;
  for (const auto& item : n) {
    Coordinate c;
    YAML::Node name_node;
    name_node.reset(item);
    if (item.IsMap()) {
      if (item.size() != 1) {
        error(item, "a coordinate is written as 'name' or 'name: description'");
        continue;
      }
      name_node.reset(item.begin()->first);
      c.doc = text_field(item.begin()->second, "coordinate '" + item.begin()->first.Scalar() + "' description");
    } else if (!item.IsScalar()) {
      error(item, "a coordinate is written as 'name' or 'name: description'");
      continue;
    }
    c.name = name_node.Scalar();
    c.where = at(name_node);
    if (!declare(name_node, c.name, "coordinate")) continue;
    GiNaC::symbol q(c.name);
    table_[c.name] = q;
    coordinate_names_.insert(c.name);
    spec_.coordinates.push_back(c);
    spec_.q.push_back(q);
  }
  if (spec_.coordinates.empty() && n.size() == 0) error(n, "coordinates: the list is empty");
}

std::optional<std::array<ex, 3>> Parser::vector3(const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || n.size() != 3) {
    error(n, what + " must be a list of three expressions");
    return std::nullopt;
  }
  std::array<ex, 3> v;
  for (int i = 0; i < 3; ++i) {
    auto e = expression(n[i], what, false);
    if (!e || !real_at_defaults(n[i], *e, what)) return std::nullopt;
    v[static_cast<std::size_t>(i)] = *e;
  }
  return v;
}

void Parser::read_gravity(const YAML::Node& root) {
  const YAML::Node n = root["gravity"];
  if (!n) {
    if (!kind_.count("g") || kind_["g"] == "coordinate") {
      error(SourceLocation{1, 1}, "missing 'gravity' (and no parameter 'g' for the default [0, 0, -g])");
      return;
    }
    if (broken_.count("g")) return;  // its definition was reported already
    spec_.gravity = {0, 0, -table_["g"]};
    return;
  }
  if (auto v = vector3(n, "gravity")) spec_.gravity = *v;
}

void Parser::check_step(Step& s, const YAML::Node& where, const std::string& what) {
  std::vector<GiNaC::symbol> used;
  for (const auto& q : spec_.q)
    if (s.amount.has(q)) used.push_back(q);
  if (used.empty()) return;
  if (used.size() > 1) {
    error(where, what + ": '" + clip(s.text) + "' holds more than one coordinate (" + used[0].get_name() + ", " +
                     used[1].get_name() + "); give each its own step");
    return;
  }
  const ex e = s.amount.expand();
  const ex k = e.coeff(used[0], 1);
  const ex rest = e - k * used[0];
  if (e.degree(used[0]) != 1 || !(k == 1 || k == -1) || rest.has(used[0]) ||
      std::any_of(spec_.q.begin(), spec_.q.end(), [&](const auto& q) { return rest.has(q); })) {
    error(where, what + ": coordinate '" + used[0].get_name() + "' must enter as " + used[0].get_name() +
                     " + constant or -" + used[0].get_name() + " + constant, not '" + clip(s.text) + "'");
  }
}

void Parser::read_frame(const YAML::Node& n) {
  if (!expect_map(n, "a frame")) return;
  check_keys(n, {"name", "parent", "theta", "d", "a", "alpha", "floating", "steps", "doc"}, "frame");
  auto name = name_field(n, "name", "frame");
  if (!name) return;
  Frame f;
  f.name = *name;
  f.where = at(n["name"]);
  if (f.name == "world") {
    error(n["name"], "frame name 'world' is reserved for the fixed root frame");
    return;
  }
  if (const auto first = std::find_if(spec_.frames.begin(), spec_.frames.end(), [&](const Frame& o) { return o.name == f.name; });
      first != spec_.frames.end()) {
    error(n["name"], "frame '" + f.name + "' is defined twice (first at line " + std::to_string(first->where.line) + ")");
    return;
  }
  text_field(n["doc"], "frame '" + f.name + "' doc");
  auto parent = name_field(n, "parent", "frame '" + f.name + "'");
  if (!parent) return;
  f.parent = *parent;
  f.parent_where = at(n["parent"]);

  // The three forms, told apart by their keys; the first key of a second
  // form is the mistake.
  std::string form;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    const std::string this_form = key == "theta" || key == "d" || key == "a" || key == "alpha" ? "D-H entries (theta, d, a, alpha)"
                                  : key == "floating" || key == "steps"                      ? key
                                                                                             : "";
    if (this_form.empty() || this_form == form) continue;
    if (!form.empty()) {
      error(kv.first, "frame '" + f.name + "' has both " + form + " and " + this_form +
                          "; a frame is placed by exactly one of: D-H entries, floating, steps");
      return;
    }
    form = this_form;
  }
  if (form.empty()) {
    error(n, "frame '" + f.name + "' needs one of: D-H entries (theta, d, a, alpha), floating, steps");
    return;
  }
  const bool dh = form != "floating" && form != "steps";
  auto add_step = [&](Step::Kind kind, int axis, const YAML::Node& node, const std::string& what) {
    auto e = expression(node, "frame '" + f.name + "' " + what, true);
    if (!e || !real_at_defaults(node, *e, "frame '" + f.name + "' " + what)) return;
    Step s{kind, axis, *e, one_line(node.Scalar()), at(node)};
    if (s.amount.is_zero()) return;  // an identity step changes nothing
    const std::size_t before = diags_.size();
    check_step(s, node, "frame '" + f.name + "' " + what);
    if (diags_.size() == before) f.steps.push_back(s);
  };
  if (dh) {
    // Standard D-H (thesis eq. 2.1): A = Rz(theta) Tz(d) Tx(a) Rx(alpha)
    if (n["theta"]) add_step(Step::Kind::Rotation, 2, n["theta"], "theta");
    if (n["d"]) add_step(Step::Kind::Translation, 2, n["d"], "d");
    if (n["a"]) add_step(Step::Kind::Translation, 0, n["a"], "a");
    if (n["alpha"]) add_step(Step::Kind::Rotation, 0, n["alpha"], "alpha");
  } else if (n["floating"]) {
    // A 6-DOF base: position (x, y, z) then Z-Y-X Euler angles, R = Rz Ry Rx.
    const YAML::Node fl = n["floating"];
    if (!fl.IsSequence() || fl.size() != 6) {
      error(fl, "frame '" + f.name + "': floating takes six expressions: x, y, z, yaw (z), pitch (y), roll (x)");
      return;
    }
    const std::array<std::pair<Step::Kind, int>, 6> order{{{Step::Kind::Translation, 0},
                                                           {Step::Kind::Translation, 1},
                                                           {Step::Kind::Translation, 2},
                                                           {Step::Kind::Rotation, 2},
                                                           {Step::Kind::Rotation, 1},
                                                           {Step::Kind::Rotation, 0}}};
    const std::array<const char*, 6> names{"x", "y", "z", "yaw", "pitch", "roll"};
    for (std::size_t i = 0; i < 6; ++i)
      add_step(order[i].first, order[i].second, fl[i], std::string("floating ") + names[i]);
  } else {
    const YAML::Node st = n["steps"];
    if (!expect_seq(st, "frame '" + f.name + "' steps")) return;
    static const std::map<std::string, std::pair<Step::Kind, int>> kinds = {
        {"rx", {Step::Kind::Rotation, 0}},    {"ry", {Step::Kind::Rotation, 1}},
        {"rz", {Step::Kind::Rotation, 2}},    {"tx", {Step::Kind::Translation, 0}},
        {"ty", {Step::Kind::Translation, 1}}, {"tz", {Step::Kind::Translation, 2}}};
    for (const auto& item : st) {
      if (!item.IsMap() || item.size() != 1 || !kinds.count(item.begin()->first.Scalar())) {
        const bool named = item.IsMap() && item.size() == 1;
        error(named ? item.begin()->first : item,
              "frame '" + f.name + "': " + (named ? "unknown step '" + clip(item.begin()->first.Scalar()) + "'; " : "") +
                  "a step is one of {rx|ry|rz|tx|ty|tz: expression}");
        continue;
      }
      const auto& [kind, axis] = kinds.at(item.begin()->first.Scalar());
      add_step(kind, axis, item.begin()->second, item.begin()->first.Scalar());
    }
  }
  spec_.frames.push_back(f);
}

void Parser::read_frames(const YAML::Node& n) {
  if (!n) {
    error(SourceLocation{1, 1}, "missing 'frames'");
    return;
  }
  if (!expect_seq(n, "frames")) return;
  for (const auto& item : n) read_frame(item);
}

void Parser::check_inertia(const Body& b, const YAML::Node& where) {
  const auto& I = b.inertia;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (!(I[static_cast<std::size_t>(3 * i + j)] - I[static_cast<std::size_t>(3 * j + i)]).expand().is_zero()) {
        // only the three-row form can be asymmetric: point at the entry below the diagonal
        error(where.IsSequence() ? where[j][i] : where,
              "body '" + b.name + "': inertia is not symmetric (row " + std::to_string(j + 1) + ", column " +
                  std::to_string(i + 1) + " differs from row " + std::to_string(i + 1) + ", column " +
                  std::to_string(j + 1) + ")");
        return;
      }
  double v[9];
  for (int i = 0; i < 9; ++i) v[i] = at_defaults(I[static_cast<std::size_t>(i)]);
  if (std::any_of(std::begin(v), std::end(v), [](double x) { return !std::isfinite(x); })) {
    error(where, "body '" + b.name + "': inertia is not a real number at the default parameters");
    return;
  }
  auto det3 = [](const double* a) {
    return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
  };
  // Sylvester: a symmetric matrix is positive definite iff its leading minors are positive.
  const double m1 = v[0];
  const double m2 = v[0] * v[4] - v[1] * v[3];
  const double m3 = det3(v);
  if (!(m1 > 0 && m2 > 0 && m3 > 0)) {
    error(where, "body '" + b.name + "': inertia is not positive definite at the default parameters");
    return;
  }
  // A rigid body's principal moments obey the triangle inequality (Ixx + Iyy
  // >= Izz and its permutations, in principal axes). In any axes that is:
  // S = tr(I)/2 * 1 - I, the body's second moment of mass, is positive
  // semidefinite, i.e. all its principal minors are >= 0. For a diagonal
  // tensor that is exactly Ixx + Iyy >= Izz and its permutations.
  const double tr = v[0] + v[4] + v[8];
  double s[9];
  for (int i = 0; i < 9; ++i) s[i] = (i % 4 == 0 ? tr / 2 : 0.0) - v[i];
  const double tol = 1e-12 * tr;
  bool ok = s[0] >= -tol && s[4] >= -tol && s[8] >= -tol;
  ok = ok && s[0] * s[4] - s[1] * s[3] >= -tol * tr && s[4] * s[8] - s[5] * s[7] >= -tol * tr &&
       s[0] * s[8] - s[2] * s[6] >= -tol * tr;
  ok = ok && det3(s) >= -tol * tr * tr;
  if (!ok) {
    error(where, "body '" + b.name +
                     "': inertia violates the triangle inequality (no principal moment may exceed the sum of the other two; no rigid body has it)");
  }
}

void Parser::read_bodies(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "bodies")) return;
  std::map<std::string, SourceLocation> names;  // name -> where it was first given
  for (const auto& item : n) {
    if (!expect_map(item, "a body")) continue;
    check_keys(item, {"name", "frame", "mass", "com", "inertia", "doc"}, "body");
    auto name = name_field(item, "name", "body");
    if (!name) continue;
    if (const auto first = names.find(*name); first != names.end()) {
      error(item["name"], "body '" + *name + "' is defined twice (first at line " + std::to_string(first->second.line) + ")");
      continue;
    }
    names[*name] = at(item["name"]);
    text_field(item["doc"], "body '" + *name + "' doc");
    Body b;
    b.name = *name;
    b.where = at(item["name"]);
    auto frame = name_field(item, "frame", "body '" + b.name + "'");
    if (!frame) continue;
    b.frame = *frame;
    b.frame_where = at(item["frame"]);
    if (!item["mass"]) {
      error(item, "body '" + b.name + "': missing 'mass'");
      continue;
    }
    auto mass = expression(item["mass"], "body '" + b.name + "' mass", false);
    if (!mass) continue;
    b.mass = *mass;
    const double mass_value = at_defaults(b.mass);
    if (!(mass_value > 0)) {
      error(item["mass"], "body '" + b.name + (std::isnan(mass_value) ? "': mass is not a real number at the default parameters"
                                                                      : "': mass must be positive at the default parameters"));
      continue;
    }
    b.com = {0, 0, 0};
    if (item["com"]) {
      auto c = vector3(item["com"], "body '" + b.name + "' com");
      if (!c) continue;
      b.com = *c;
    }
    b.inertia = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    if (const YAML::Node in = item["inertia"]) {
      bool ok = true;
      if (in.IsMap() && in["diag"] && in.size() == 1) {
        auto d = vector3(in["diag"], "body '" + b.name + "' inertia diag");
        if (!d) continue;
        b.inertia = {(*d)[0], 0, 0, 0, (*d)[1], 0, 0, 0, (*d)[2]};
      } else if (in.IsSequence() && in.size() == 3) {
        for (int i = 0; i < 3 && ok; ++i) {
          auto row = vector3(in[i], "body '" + b.name + "' inertia row");
          if (!row) {
            ok = false;
            break;
          }
          for (int j = 0; j < 3; ++j) b.inertia[static_cast<std::size_t>(3 * i + j)] = (*row)[static_cast<std::size_t>(j)];
        }
      } else {
        error(in, "body '" + b.name + "': inertia is {diag: [Ixx, Iyy, Izz]} or three rows [[..], [..], [..]]");
        ok = false;
      }
      if (!ok) continue;
      const std::size_t before = diags_.size();
      check_inertia(b, in);
      if (diags_.size() != before) continue;
    }
    spec_.bodies.push_back(b);
  }
}

void Parser::read_contacts(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "contacts")) return;
  std::map<std::string, SourceLocation> names;  // name -> where it was first given
  for (const auto& item : n) {
    if (!expect_map(item, "a contact")) continue;
    check_keys(item, {"name", "frame", "point", "doc"}, "contact");
    auto name = name_field(item, "name", "contact");
    if (!name) continue;
    if (const auto first = names.find(*name); first != names.end()) {
      error(item["name"], "contact '" + *name + "' is defined twice (first at line " + std::to_string(first->second.line) + ")");
      continue;
    }
    names[*name] = at(item["name"]);
    text_field(item["doc"], "contact '" + *name + "' doc");
    Contact c;
    c.name = *name;
    c.where = at(item["name"]);
    auto frame = name_field(item, "frame", "contact '" + c.name + "'");
    if (!frame) continue;
    c.frame = *frame;
    c.frame_where = at(item["frame"]);
    c.point = {0, 0, 0};
    if (item["point"]) {
      auto p = vector3(item["point"], "contact '" + c.name + "' point");
      if (!p) continue;
      c.point = *p;
    }
    spec_.contacts.push_back(c);
  }
}

// Feet that are always on the ground but are not contacts of the model
// (tripod12's root foot A): names only, for impact classification.
void Parser::read_pinned_contacts(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "pinned_contacts")) return;
  for (const auto& item : n) {
    if (!item.IsScalar() || !is_identifier(item.Scalar())) {
      error(item, "pinned_contacts: each entry is a contact name (letters, digits, _)");
      continue;
    }
    const std::string name = item.Scalar();
    const bool clash = std::any_of(spec_.contacts.begin(), spec_.contacts.end(), [&](const Contact& c) { return c.name == name; });
    if (clash) {
      error(item, "pinned_contacts: '" + name + "' is a contact of the model; a pinned contact is one the model has no coordinates for");
      continue;
    }
    if (std::find(spec_.pinned_contacts.begin(), spec_.pinned_contacts.end(), name) != spec_.pinned_contacts.end()) {
      error(item, "pinned_contacts: '" + name + "' is listed twice");
      continue;
    }
    spec_.pinned_contacts.push_back(name);
  }
}

// Coordinates no actuator drives (a tilt about a stance foot line): names of
// coordinates, for the analyses of underactuated motion (phase portraits).
void Parser::read_passive(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "passive")) return;
  for (const auto& item : n) {
    if (!item.IsScalar() || !is_identifier(item.Scalar())) {
      error(item, "passive: each entry is a coordinate name (letters, digits, _)");
      continue;
    }
    const std::string name = item.Scalar();
    const auto it = std::find_if(spec_.coordinates.begin(), spec_.coordinates.end(),
                                 [&](const Coordinate& c) { return c.name == name; });
    if (it == spec_.coordinates.end()) {
      error(item, "passive: '" + name + "' is not a coordinate of the model");
      continue;
    }
    const int index = static_cast<int>(it - spec_.coordinates.begin());
    if (std::find(spec_.passive.begin(), spec_.passive.end(), index) != spec_.passive.end()) {
      error(item, "passive: '" + name + "' is listed twice");
      continue;
    }
    spec_.passive.push_back(index);
  }
  std::sort(spec_.passive.begin(), spec_.passive.end());
}

// A reference posture: coordinate values (expressions of the parameters, at
// their defaults) that analyses start from, e.g. semisimple's leg C in the
// stance legs' posture. Coordinates not listed are 0.
void Parser::read_posture(const YAML::Node& n) {
  spec_.posture.assign(spec_.coordinates.size(), 0.0);
  if (!n) return;
  if (!expect_map(n, "posture")) return;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    const auto it = std::find_if(spec_.coordinates.begin(), spec_.coordinates.end(),
                                 [&](const Coordinate& c) { return c.name == name; });
    if (it == spec_.coordinates.end()) {
      error(kv.first, "posture: '" + name + "' is not a coordinate of the model");
      continue;
    }
    auto e = expression(kv.second, "posture '" + name + "'", false);
    if (!e || !real_at_defaults(kv.second, *e, "posture '" + name + "'")) continue;
    spec_.posture[static_cast<std::size_t>(it - spec_.coordinates.begin())] = at_defaults(*e);
  }
}

// Parents must exist and form a tree rooted at the world; frames are then
// put in an order where every parent comes before its children. Every
// coordinate must drive a joint, and no coordinate may appear twice on one
// path from the world (sibling branches may share one: tripod12's hip yaw).
void Parser::check_tree() {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < spec_.frames.size(); ++i) index[spec_.frames[i].name] = i;
  bool parents_ok = true;
  for (const auto& f : spec_.frames) {
    if (f.parent != "world" && !index.count(f.parent)) {
      error(f.parent_where, "frame '" + f.name + "': unknown parent frame '" + f.parent + "'");
      parents_ok = false;
    }
  }
  auto check_frame_ref = [&](const std::string& frame, SourceLocation w, const std::string& what) {
    if (frame != "world" && !index.count(frame)) error(w, what + ": unknown frame '" + frame + "'");
  };
  for (const auto& b : spec_.bodies) check_frame_ref(b.frame, b.frame_where, "body '" + b.name + "'");
  for (const auto& c : spec_.contacts) check_frame_ref(c.frame, c.frame_where, "contact '" + c.name + "'");
  if (!parents_ok) return;

  // Cycle detection, then a parents-first order (stable: file order where possible).
  std::vector<int> state(spec_.frames.size(), 0);  // 0 new, 1 on stack, 2 done
  std::vector<Frame> ordered;
  std::function<bool(std::size_t)> visit = [&](std::size_t i) -> bool {
    if (state[i] == 2) return true;
    if (state[i] == 1) {
      std::string cycle = spec_.frames[i].name;  // child -> parent -> ... back to the start
      for (std::size_t j = index[spec_.frames[i].parent];; j = index[spec_.frames[j].parent]) {
        cycle += " -> " + spec_.frames[j].name;
        if (j == i) break;
      }
      error(spec_.frames[i].parent_where, "frame '" + spec_.frames[i].name + "': the parents form a cycle (" + cycle + ")");
      return false;
    }
    state[i] = 1;
    const auto& f = spec_.frames[i];
    if (f.parent != "world" && !visit(index[f.parent])) return false;
    state[i] = 2;
    ordered.push_back(f);
    return true;
  };
  for (std::size_t i = 0; i < spec_.frames.size(); ++i)
    if (!visit(i)) return;
  spec_.frames = ordered;

  // Coordinates along each path.
  struct Use {
    std::string frame;
    SourceLocation where;
  };
  std::map<std::string, std::map<std::string, Use>> on_path;  // frame -> coordinate -> its use on the path
  std::set<std::string> used;
  for (const auto& f : spec_.frames) {
    auto seen = f.parent == "world" ? std::map<std::string, Use>{} : on_path[f.parent];
    for (const auto& s : f.steps) {
      for (std::size_t k = 0; k < spec_.q.size(); ++k) {
        if (!s.amount.has(spec_.q[k])) continue;
        const std::string& name = spec_.coordinates[k].name;
        if (const auto first = seen.find(name); first != seen.end()) {
          error(s.where, "frame '" + f.name + "': coordinate '" + name +
                             "' is used twice on one path from the world (first at line " +
                             std::to_string(first->second.where.line) + ", frame '" + first->second.frame + "')");
        }
        seen[name] = {f.name, s.where};
        used.insert(name);
      }
    }
    on_path[f.name] = seen;
  }
  for (const auto& c : spec_.coordinates)
    if (!used.count(c.name)) error(c.where, "coordinate '" + c.name + "' is never used by a frame");
}

void Parser::note_null_values(const YAML::Node& n, int depth) {
  if (depth > 64) return;  // aliases could make the tree deep; a model file is shallow
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (kv.second.IsNull()) {
        const YAML::Mark m = kv.second.Mark();
        null_value_key_.emplace(std::make_pair(m.line, m.column), kv.first.Mark());
      } else {
        note_null_values(kv.second, depth + 1);
      }
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n) note_null_values(item, depth + 1);
  }
}

// yaml-cpp reports an unclosed '{' or '[' where it gives up, often lines
// later (the next lines are read as part of the collection). The brackets
// are matched here, skipping quoted scalars and comments; a flow collection
// that is open where yaml-cpp stopped and never closed is the mistake.
std::optional<Diagnostic> Parser::unclosed_flow(const YAML::Mark& stop, const std::string& why) const {
  struct Open {
    char c;
    std::size_t line, col;
  };
  std::vector<Open> stack, open_at_stop;
  bool stopped = false;
  char quote = 0;
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const std::string& s = lines_[l];
    char prev = 0;  // the previous token character on this line; 0 at its start
    bool mismatch = false;
    for (std::size_t c = 0; c <= s.size() && !mismatch; ++c) {
      if (!stopped && (static_cast<int>(l) > stop.line || (static_cast<int>(l) == stop.line && static_cast<int>(c) >= stop.column))) {
        open_at_stop = stack;
        stopped = true;
      }
      if (c == s.size()) break;
      const char ch = s[c];
      if (quote) {
        if (quote == '"' && ch == '\\') {
          ++c;
        } else if (quote == '\'' && ch == '\'' && c + 1 < s.size() && s[c + 1] == '\'') {
          ++c;
        } else if (ch == quote) {
          quote = 0;
          prev = ch;
        }
        continue;
      }
      if (ch == ' ' || ch == '\t') continue;
      const bool after_blank = c > 0 && (s[c - 1] == ' ' || s[c - 1] == '\t');
      if (ch == '#' && (c == 0 || after_blank)) break;  // a comment
      const bool node_start = prev == 0 || prev == '[' || prev == '{' || prev == ',' ||
                              ((prev == ':' || prev == '-' || prev == '?') && after_blank);
      if ((ch == '"' || ch == '\'') && node_start) {
        quote = ch;
      } else if ((ch == '[' || ch == '{') && (node_start || !stack.empty())) {
        stack.push_back({ch, l, c});
      } else if ((ch == ']' || ch == '}') && !stack.empty()) {
        if (ch == (stack.back().c == '[' ? ']' : '}'))
          stack.pop_back();
        else
          mismatch = true;  // the innermost open collection is never closed
      }
      prev = ch;
    }
    if (mismatch) break;
  }
  if (!stopped) open_at_stop = stack;
  // the innermost collection open both where yaml-cpp stopped and at the end
  std::size_t common = 0;
  while (common < stack.size() && common < open_at_stop.size() && stack[common].line == open_at_stop[common].line &&
         stack[common].col == open_at_stop[common].col)
    ++common;
  if (common == 0) return std::nullopt;
  const Open& o = stack[common - 1];
  return Diagnostic{file_, static_cast<int>(o.line) + 1, static_cast<int>(o.col) + 1,
                    std::string("YAML syntax: '") + o.c + "' is never closed by a matching '" + (o.c == '[' ? ']' : '}') +
                        "' (the YAML parser stopped at line " + std::to_string(stop.line + 1) + ", column " +
                        std::to_string(stop.column + 1) + ": " + why + ")"};
}

ParseResult Parser::run(const std::string& text) {
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines_.push_back(l.empty() || l.back() != '\r' ? l : l.substr(0, l.size() - 1));
  }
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
                      "pinned_contacts", "passive", "posture"},
               "the model file");
    spec_.file = file_;
    if (!root["model"]) {
      error(SourceLocation{1, 1}, "missing 'model' (the model's name)");
    } else if (auto name = name_field(root, "model", "model")) {
      if (cxx_keywords().count(*name))
        error(root["model"], "model name '" + *name + "' is reserved (a C++ keyword)");
      else
        spec_.name = *name;
    }
    spec_.description = text_field(root["description"], "description");
    table_["pi"] = GiNaC::Pi;
    read_parameters(root["parameters"]);
    read_derived(root["derived"]);
    read_coordinates(root["coordinates"]);
    read_gravity(root);
    read_frames(root["frames"]);
    read_bodies(root["bodies"]);
    read_contacts(root["contacts"]);
    read_pinned_contacts(root["pinned_contacts"]);
    read_passive(root["passive"]);
    read_posture(root["posture"]);
    if (diags_.empty()) check_tree();
    if (diags_.empty() && spec_.bodies.empty()) {
      const YAML::Node bodies = root["bodies"];
      error(bodies ? at(bodies) : SourceLocation{1, 1}, "the model has no body");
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

}  // namespace

GiNaC::exmap ModelSpec::default_values() const {
  GiNaC::exmap m;
  for (const auto& p : parameters) m[p.symbol] = p.value;
  return m;
}

std::string Diagnostic::format() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message;
}

ParseResult parse_model_text(const std::string& text, const std::string& display_name) {
  return Parser(display_name).run(text);
}

ParseResult parse_model_file(const std::string& path, const std::string& display_name) {
  const std::string shown = display_name.empty() ? path : display_name;
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, {{shown, 0, 0, "cannot open the file"}}};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_model_text(text.str(), shown);
}

}  // namespace tripodyn::gen
