// Expression text -> GiNaC expression: the grammar, every name and the
// limits checked first (each mistake at its own column), then GiNaC's parser
// on a text of placeholders, then the values put in with every exact power
// bounded; and the value of an expression in double precision, which never
// throws (a division by zero is inf, log(-1) NaN) and never runs long.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "model_reader.hpp"

namespace tripodyn::gen::detail {

using GiNaC::ex;

namespace {

std::string shown(const ex& x) {
  std::ostringstream s;
  s << x;
  return clip(s.str());
}

bool exponent_too_large(const GiNaC::numeric& x) {
  return !x.is_rational() || abs(x.numer()) > kMaxExponent || x.denom() > kMaxExponent;
}

// What the derivation and the code generator cannot take, as a message
// (empty if nothing): a power whose exponent is not a number or is too
// large (powers combine: (x^1000)^1000 is x^1000000), a number too large to
// compute with, and abs() of a runtime parameter (GiNaC squares it into
// x*conjugate(x)). Baked parameters are numbers by now.
std::string unsupported(const ex& e) {
  if (GiNaC::is_a<GiNaC::power>(e)) {
    if (!GiNaC::is_a<GiNaC::numeric>(e.op(1)))
      return "the exponent " + shown(e.op(1)) + " is not a number (for a^b write exp(b*log(a)))";
    if (exponent_too_large(GiNaC::ex_to<GiNaC::numeric>(e.op(1))))
      return "the exponent " + shown(e.op(1)) + " is too large (at most " + std::to_string(kMaxExponent) + ")";
  }
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const auto& x = GiNaC::ex_to<GiNaC::numeric>(e);
    if (x.is_rational() && static_cast<std::size_t>(x.numer().int_length() + x.denom().int_length()) > kMaxNumberBits)
      return "a number in it is too large to compute with exactly (more than " + std::to_string(kMaxNumberBits) + " bits)";
  }
  if (GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "abs" && !is_constant(e.op(0)))
    return "abs() takes only constants (numbers, pi, baked parameters), not " + shown(e.op(0));
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (auto why = unsupported(e.op(i)); !why.empty()) return why;
  return "";
}

// A decimal literal as an exact rational: "0.12" is 12/100, "1.5e-3" 15/10000,
// so that baked constants fold exactly. The grammar pass has checked its form.
ex exact_number(const std::string& text) {
  GiNaC::numeric digits = 0;
  int scale = 0;  // value = digits * 10^-scale
  bool fraction = false;
  std::size_t i = 0;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    if (text[i] == '.') {
      fraction = true;
      continue;
    }
    digits = digits * 10 + (text[i] - '0');
    if (fraction) ++scale;
  }
  if (i < text.size()) scale -= std::stoi(text.substr(i + 1));  // at most 300 in size (checked)
  const GiNaC::numeric ten(10);
  return scale >= 0 ? digits / ten.power(scale) : digits * ten.power(-scale);
}

// The size in bits of the number GiNaC would compute for b^x with a
// numeric integer x: the numeric factor of b, |x| times.
std::size_t power_bits(const ex& b, const GiNaC::numeric& x) {
  GiNaC::numeric c = 1;
  if (GiNaC::is_a<GiNaC::numeric>(b))
    c = GiNaC::ex_to<GiNaC::numeric>(b);
  else if (GiNaC::is_a<GiNaC::mul>(b))
    c = GiNaC::ex_to<GiNaC::numeric>(GiNaC::ex_to<GiNaC::mul>(b).integer_content());
  if (!c.is_rational() || !x.is_integer()) return 0;
  const double bits = static_cast<double>(c.numer().int_length() + c.denom().int_length());
  return static_cast<std::size_t>(std::min(bits * std::abs(x.to_double()), 1e18));
}

// The first constant part of `e` that is not a finite real number (a term
// l*log(-1) is 0 at l = 0 but complex anywhere else), as a message.
std::string non_finite_constant(const ex& e) {
  if (is_constant(e)) {
    const double v = numeric_value(e, {});
    return std::isfinite(v) ? "" : "it holds " + shown(e) + ", which is not a finite real number";
  }
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    // the constant terms or factors together: l*log(-1) is l*I*Pi, shown as I*Pi
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    ex constant_part = sum ? 0 : 1;
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (is_constant(e.op(i))) constant_part = sum ? constant_part + e.op(i) : constant_part * e.op(i);
    if (!std::isfinite(numeric_value(constant_part, {})))
      return "it holds " + shown(constant_part) + ", which is not a finite real number";
  }
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (auto why = non_finite_constant(e.op(i)); !why.empty()) return why;
  return "";
}

// x = (k + 1/2) pi for an integer k: a pole of tan
bool half_turn_multiple(const ex& x) {
  const ex r = x / GiNaC::Pi;
  return GiNaC::is_a<GiNaC::numeric>(r) && GiNaC::ex_to<GiNaC::numeric>(r).is_rational() &&
         GiNaC::ex_to<GiNaC::numeric>(r).denom() == 2;
}

using Substitutions = std::map<ex, ex, GiNaC::ex_is_less>;

// Puts the placeholders' values into a parsed expression from the leaves up,
// so that GiNaC computes each exact power only after its size is known.
// Inside exponents `exponent_values` hold (there baked parameters must be
// numbers; elsewhere they may stay named).
ex substitute(const ex& e, const Substitutions& values, const Substitutions& exponent_values, std::string& why) {
  if (!why.empty()) return e;
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto v = values.find(e);
    return v == values.end() ? e : v->second;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const ex b = substitute(e.op(0), values, exponent_values, why);
    const ex x = substitute(e.op(1), exponent_values, exponent_values, why);
    if (!why.empty()) return e;
    if (GiNaC::is_a<GiNaC::numeric>(x)) {
      const auto& xn = GiNaC::ex_to<GiNaC::numeric>(x);
      if (exponent_too_large(xn)) {
        why = "the exponent " + shown(x) + " is too large (at most " + std::to_string(kMaxExponent) + ")";
        return e;
      }
      if (power_bits(b, xn) > kMaxNumberBits) {
        why = "the power (" + shown(b) + ")^" + shown(x) + " is too large to compute exactly (more than " +
              std::to_string(kMaxNumberBits) + " bits)";
        return e;
      }
      if (b.is_zero() && (xn.is_negative() || xn.is_zero())) {  // GiNaC would throw (and leak)
        why = xn.is_zero() ? "0^0 is undefined" : "division by zero";
        return e;
      }
    }
    return GiNaC::pow(b, x);
  }
  if (e.nops() == 0) return e;
  struct Substitute : GiNaC::map_function {
    const Substitutions& values;
    const Substitutions& exponent_values;
    std::string& why;
    Substitute(const Substitutions& v, const Substitutions& x, std::string& w) : values(v), exponent_values(x), why(w) {}
    ex operator()(const ex& x) override { return substitute(x, values, exponent_values, why); }
  } f(values, exponent_values, why);
  if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
    // the poles GiNaC throws at when it evaluates a function of an exact number
    const ex x = substitute(e.op(0), values, exponent_values, why);
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const bool pole = (name == "log" && x.is_zero()) || (name == "tan" && half_turn_multiple(x)) ||
                      (name == "atan" && (x.is_equal(GiNaC::I) || x.is_equal(-GiNaC::I)));
    if (pole) why = name + "(" + shown(x) + ") is undefined";
    if (!why.empty()) return e;
  }
  try {
    const ex out = e.map(f);
    return why.empty() ? out : e;
  } catch (const std::exception& err) {  // a pole not foreseen above: still a message
    why = std::string("cannot evaluate: ") + err.what();
    return e;
  }
}

// One pass from left to right checks the grammar GiNaC's parser accepts
// and every name, so that the first mistake is reported at its own column
// (GiNaC's own messages have no column, and an empty call crashes it).
//   expression = ["+"|"-"]... operand {("+"|"-"|"*"|"/"|"^") ["+"|"-"]... operand}
//   operand    = number | name | function "(" expression ")" | "(" expression ")"
class GrammarScan {
 public:
  /// The first mistake: where, and what (after the expression's description
  /// and ": ", or after a space when own_sentence); an empty message for
  /// one reported already (a name whose definition was in error).
  struct Failure {
    std::size_t pos = 0;
    std::string message;
    bool own_sentence = false;
  };
  using Literals = std::vector<std::pair<std::size_t, std::size_t>>;  // [start, end) of each number

  GrammarScan(const std::string& text, const std::map<std::string, std::string>& kind, const std::set<std::string>& broken,
              const std::string& defining, bool allow_coordinates)
      : text_(text), kind_(kind), broken_(broken), defining_(defining), allow_coordinates_(allow_coordinates) {}

  /// Scans the whole text: the first mistake, or nullopt (literals() then holds the numbers).
  std::optional<Failure> run() {
    for (std::size_t i = 0; i < text_.size();) {
      const char c = text_[i];
      std::optional<Failure> failure;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
        ++i;
      } else if (is_digit(c) || (c == '.' && i + 1 < text_.size() && is_digit(text_[i + 1]))) {
        failure = number(i);
      } else if (is_name_start(c)) {
        failure = name(i);
      } else {
        failure = punctuation(i);
      }
      if (failure) return failure;
    }
    if (!open_.empty()) return at(open_.back(), "'(' has no matching ')'");
    if (want_operand_) return at(last_op_pos_, "the expression ends after '" + std::string(1, text_[last_op_pos_]) + "'");
    return std::nullopt;
  }
  const Literals& literals() const { return literals_; }

 private:
  const std::string& text_;
  const std::map<std::string, std::string>& kind_;  // name -> "parameter" | "derived parameter" | "coordinate"
  const std::set<std::string>& broken_;
  const std::string& defining_;
  const bool allow_coordinates_;
  std::vector<std::size_t> open_;    // positions of the '(' not yet closed
  std::vector<char> last_op_{'\0'};  // the last binary operator, per nesting depth
  bool want_operand_ = true;
  std::size_t last_op_pos_ = 0;
  std::size_t signs_ = 0;  // unary signs before the coming operand
  Literals literals_;

  static bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
  static bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
  static bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
  static Failure at(std::size_t pos, std::string message) { return {pos, std::move(message), false}; }

  // A number from text_[i] on, i moved past it.
  std::optional<Failure> number(std::size_t& i) {
    const std::size_t start = i;
    while (i < text_.size() && is_digit(text_[i])) ++i;
    if (i < text_.size() && text_[i] == '.') ++i;
    while (i < text_.size() && is_digit(text_[i])) ++i;
    int exponent = 0;
    if (i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
      std::size_t j = i + 1;
      if (j < text_.size() && (text_[j] == '+' || text_[j] == '-')) ++j;
      if (j < text_.size() && is_digit(text_[j])) {
        const std::size_t digits = j;
        while (j < text_.size() && is_digit(text_[j])) ++j;
        exponent = j - digits > 4 ? 100000 : std::stoi(text_.substr(digits, j - digits));
        i = j;
      }
    }
    const std::string number = text_.substr(start, i - start);
    if (!want_operand_) return at(start, "missing operator before '" + clip(number) + "'");
    if (exponent > 300) return at(start, "the number '" + clip(number) + "' is out of range");
    if (number.size() > kMaxNumberLength)
      return at(start, "the number '" + clip(number) + "' is too long (" + std::to_string(number.size()) + " characters; at most " +
                           std::to_string(kMaxNumberLength) + ")");
    literals_.push_back({start, i});
    want_operand_ = false;
    signs_ = 0;
    return std::nullopt;
  }

  // A name (a function's, a parameter's, a coordinate's, pi) from text_[i] on, i moved past it.
  std::optional<Failure> name(std::size_t& i) {
    const std::size_t start = i;
    while (i < text_.size() && is_name_char(text_[i])) ++i;
    const std::string name = text_.substr(start, i - start);
    if (!want_operand_) return at(start, "missing operator before '" + clip(name) + "'");
    signs_ = 0;
    std::size_t after = i;
    while (after < text_.size() && (text_[after] == ' ' || text_[after] == '\t')) ++after;
    const auto k = kind_.find(name);
    if (after < text_.size() && text_[after] == '(') {
      if (!expression_functions().count(name)) {
        if (k != kind_.end() || name == "pi")
          return at(start, "'" + name + "' is a " + (k != kind_.end() ? k->second : "constant") + ", not a function (write " + name +
                               "*(...) for a product)");
        return at(start, "unknown function '" + clip(name) +
                             "' (the functions are sin, cos, tan, sqrt, exp, log, asin, acos, atan, abs)");
      }
      return std::nullopt;  // the '(' comes next, still wanting an operand
    }
    want_operand_ = false;
    if (name == "pi") return std::nullopt;
    if (name == defining_) return at(start, "'" + name + "' is used in its own definition");
    if (k == kind_.end()) {
      if (expression_functions().count(name)) return at(start, "'" + name + "' is a function: write " + name + "(...)");
      return at(start, "unknown symbol '" + clip(name) + "'");
    }
    if (broken_.count(name)) return Failure{start, "", false};  // its definition was reported already
    if (k->second == "coordinate" && !allow_coordinates_)
      return Failure{start, "may not depend on the coordinate '" + name + "'", true};
    return std::nullopt;
  }

  // An operator, a parenthesis or a character that is none, at text_[i]; i moved past it.
  std::optional<Failure> punctuation(std::size_t& i) {
    const std::size_t start = i;
    const char c = text_[i++];
    switch (c) {
      case '+':
      case '-':
        if (!want_operand_) {
          last_op_.back() = c;
          want_operand_ = true;
        } else if (++signs_ > kMaxSignsInARow) {
          return at(start, "more than " + std::to_string(kMaxSignsInARow) + " signs in a row");
        }
        last_op_pos_ = start;
        return std::nullopt;
      case '*':
      case '/':
      case '^':
        if (want_operand_) {
          const bool power = c == '*' && start > 0 && text_[start - 1] == '*';
          return at(start, std::string("unexpected '") + c + "'" + (power ? " (powers are written ^)" : ""));
        }
        if (c == '^' && last_op_.back() == '^') return at(start, "a^b^c is ambiguous: write (a^b)^c or a^(b^c)");
        last_op_.back() = c;
        last_op_pos_ = start;
        want_operand_ = true;
        return std::nullopt;
      case '(':
        if (!want_operand_) return at(start, "missing operator before '('");
        if (open_.size() >= kMaxNesting) return at(start, "parentheses nest more than " + std::to_string(kMaxNesting) + " deep");
        open_.push_back(start);
        signs_ = 0;
        last_op_.push_back('\0');
        return std::nullopt;
      case ')':
        if (open_.empty()) return at(start, "')' has no matching '('");
        if (want_operand_) return at(start, "expected an expression before ')'");
        open_.pop_back();
        last_op_.pop_back();
        return std::nullopt;
      case ',': return at(start, "unexpected ',' (every function takes one argument)");
      default: {
        std::size_t end = i;  // a whole UTF-8 character in the message
        while (end < text_.size() && (static_cast<unsigned char>(text_[end]) & 0xC0) == 0x80) ++end;
        return at(start, "unexpected character '" + text_.substr(start, end - start) + "'");
      }
    }
  }
};

}  // namespace

bool is_constant(const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return false;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (!is_constant(e.op(i))) return false;
  return true;
}

double numeric_value(const ex& e, const std::map<ex, double, GiNaC::ex_is_less>& at) {
  const double nan = std::nan("");
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const auto& x = GiNaC::ex_to<GiNaC::numeric>(e);
    return x.is_real() ? x.to_double() : nan;
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto v = at.find(e);
    return v == at.end() ? nan : v->second;
  }
  if (GiNaC::is_a<GiNaC::constant>(e)) {
    if (e.is_equal(GiNaC::Pi)) return M_PI;
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double();  // Euler, Catalan: plain numbers
  }
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    double v = sum ? 0 : 1;
    for (std::size_t i = 0; i < e.nops(); ++i) v = sum ? v + numeric_value(e.op(i), at) : v * numeric_value(e.op(i), at);
    return v;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return std::pow(numeric_value(e.op(0), at), numeric_value(e.op(1), at));
  if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
    const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const double x = numeric_value(e.op(0), at);
    if (f == "sin") return std::sin(x);
    if (f == "cos") return std::cos(x);
    if (f == "tan") return std::tan(x);
    if (f == "exp") return std::exp(x);
    if (f == "log") return std::log(x);  // log(-1) is NaN, log(0) -inf: both refused by the callers
    if (f == "asin") return std::asin(x);
    if (f == "acos") return std::acos(x);
    if (f == "atan") return std::atan(x);
    if (f == "abs") return std::fabs(x);
  }
  return nan;  // nothing else comes out of the expression reader
}

std::optional<ex> ModelReader::expression(const YAML::Node& n, const std::string& what, bool allow_coordinates) {
  if (n.IsNull()) {
    error(n, what + " has no value");
    return std::nullopt;
  }
  if (!n.IsScalar()) {
    error(n, what + " must be an expression (a single value)");
    return std::nullopt;
  }
  const std::string text = n.Scalar();
  if (text.size() > kMaxExpressionLength) {
    error(n, what + " is too long (" + std::to_string(text.size()) + " characters; an expression has at most " +
                 std::to_string(kMaxExpressionLength) + ")");
    return std::nullopt;
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    error(n, what + " is empty");
    return std::nullopt;
  }
  GrammarScan scan(text, kind_, broken_, defining_, allow_coordinates);
  if (const auto failure = scan.run()) {
    if (!failure->message.empty())
      error(locate(n, failure->pos), what + (failure->own_sentence ? " " : ": ") + failure->message);
    return std::nullopt;
  }
  return checked_expression(n, what, scan.literals());
}

// GiNaC's parser reads a text in which every number is a placeholder
// symbol (and table_ holds symbols only), so that it computes nothing;
// the values go in bottom-up afterwards (substitute()), each power checked
// before GiNaC computes it exactly (9^(9^9) would take forever).
std::optional<ex> ModelReader::checked_expression(const YAML::Node& n, const std::string& what,
                                                  const std::vector<std::pair<std::size_t, std::size_t>>& literals) {
  const std::string text = n.Scalar();
  std::string placeholders;
  Substitutions values = substitutions_, named = named_substitutions_;
  GiNaC::symtab names = table_;
  std::size_t from = 0;
  for (std::size_t k = 0; k < literals.size(); ++k) {
    const auto [begin, end] = literals[k];
    const std::string placeholder = "lit__" + std::to_string(k);  // no model name has a double _
    GiNaC::symbol s(placeholder);
    names[placeholder] = s;
    values[s] = named[s] = exact_number(text.substr(begin, end - begin));
    placeholders += text.substr(from, begin - from) + placeholder;
    from = end;
  }
  placeholders += text.substr(from);
  ex e;
  try {
    GiNaC::parser reader(names, true);
    e = reader(placeholders);
  } catch (const std::exception& err) {  // the grammar is checked above; still a diagnostic if GiNaC disagrees
    std::string why = err.what();
    why = why.substr(0, why.find('\n'));
    error(n, what + ": cannot read '" + clip(text) + "': " + why);
    return std::nullopt;
  }
  // Two forms: with every value in (checked: the powers GiNaC computes, the
  // constants) and the one kept, where baked parameters stay named symbols
  // (the emitted code names them) except in a parameter's own value and in
  // exponents, which must be numbers.
  std::string why;
  const ex full = substitute(e, values, values, why);
  if (why.empty()) why = unsupported(full);
  if (why.empty() && !is_constant(full)) why = non_finite_constant(full);  // a constant as a whole: the caller's check
  const ex kept = why.empty() && !substitute_baked_ ? substitute(e, named, values, why) : full;
  if (!why.empty()) {
    error(n, what + ": '" + clip(text) + "': " + why);
    return std::nullopt;
  }
  last_full_ = full;
  return kept;
}

ex ModelReader::value_of(const std::string& name) const {
  const ex s = table_.at(name);
  const auto v = named_substitutions_.find(s);
  return v == named_substitutions_.end() ? s : v->second;
}

double ModelReader::at_defaults(const ex& e) const {
  std::map<ex, double, GiNaC::ex_is_less> values;
  for (const auto& p : spec_.parameters) values[p.symbol] = numeric_value(p.value, {});
  for (const auto& q : spec_.q) values[q] = 0;  // a step's constant part
  return numeric_value(e, values);
}

// Exactly, then rounded once (pi/6 as the double nearest to it); at_defaults where GiNaC cannot.
double ModelReader::rounded_at_defaults(const ex& e) const {
  try {
    const ex v = GiNaC::evalf(e.subs(spec_.default_values()));
    if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  } catch (const std::exception&) {
  }
  return at_defaults(e);
}

// An expression that is no real number at the default parameters (a
// division by zero, log(-1), asin(2)) would put NaN into the generated code.
bool ModelReader::real_at_defaults(const YAML::Node& n, const ex& e, const std::string& what) {
  if (std::isfinite(at_defaults(e))) return true;
  error(n, what + ": '" + clip(n.Scalar()) + "' is not a finite real number at the default parameters");
  return false;
}

std::optional<ex> ModelReader::constant_value(const YAML::Node& n, const std::string& what) {
  auto e = expression(n, what, false);  // baked parameters substituted (substitute_baked_)
  if (!e) return std::nullopt;
  if (!is_constant(*e)) {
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
  const double v = numeric_value(*e, {});
  if (std::isnan(v)) {
    error(n, what + ": the value '" + clip(n.Scalar()) + "' is not a real number");
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    error(n, what + ": the value '" + clip(n.Scalar()) + "' is not a finite number");
    return std::nullopt;
  }
  return e;
}

}  // namespace tripodyn::gen::detail
