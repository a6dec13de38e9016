// Model file parser: YAML (yaml-cpp) -> ModelSpec, with every mistake
// reported as file:line:column. Validation that needs the whole file (cycles
// in the parents, coordinates used twice or never) runs after the reading.

#include "tripodyn/gen/model_parser.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

namespace tripodyn::gen {
namespace {

using GiNaC::ex;

const std::set<std::string>& cxx_keywords() {
  static const std::set<std::string> k = {
      "alignas", "alignof", "and", "asm", "auto", "bool", "break", "case", "catch", "char",
      "class", "const", "constexpr", "continue", "default", "delete", "do", "double", "else",
      "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
      "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "nullptr",
      "operator", "or", "private", "protected", "public", "register", "return", "short",
      "signed", "sizeof", "static", "struct", "switch", "template", "this", "throw", "true",
      "try", "typedef", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
      "while", "xor"};
  return k;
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

class Parser {
 public:
  Parser(std::string file) : file_(std::move(file)) {}

  ParseResult run(const std::string& text);

 private:
  std::string file_;
  Diagnostics diags_;
  ModelSpec spec_;
  GiNaC::symtab table_;                      // name -> expression, for GiNaC's parser
  std::map<std::string, std::string> kind_;  // name -> "parameter" | "derived" | "coordinate"
  std::set<std::string> coordinate_names_;
  GiNaC::exmap baked_;

  SourceLocation at(const YAML::Node& n, int offset = 0) const {
    const YAML::Mark m = n.Mark();
    return {m.line + 1, m.column + 1 + offset};
  }
  void error(SourceLocation w, std::string msg) {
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
  /// Reports keys of `n` not in `allowed`.
  void check_keys(const YAML::Node& n, const std::vector<std::string>& allowed, const std::string& what) {
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        error(kv.first, "unknown key '" + key + "' in " + what + " (expected one of: " + list + ")");
      }
    }
  }
  std::optional<std::string> scalar(const YAML::Node& n, const std::string& what) {
    if (!n.IsScalar()) {
      error(n, what + " must be a single value");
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
      error(n, what + " " + key + " '" + *s + "' is not a valid name (letters, digits, _)");
      return std::nullopt;
    }
    return s;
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
  std::optional<std::array<ex, 3>> vector3(const YAML::Node& n, const std::string& what);

  void check_step(Step& s, const YAML::Node& where);
  void check_tree();
  void check_inertia(const Body& b, const YAML::Node& where);
  double at_defaults(const ex& e) const;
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

std::optional<ex> Parser::expression(const YAML::Node& n, const std::string& what, bool allow_coordinates) {
  if (!n.IsScalar()) {
    error(n, what + " must be an expression (a single value)");
    return std::nullopt;
  }
  const std::string text = n.Scalar();
  const int quote = (n.Tag() == "!") ? 1 : 0;  // quoted scalars: the mark is on the quote
  if (text.empty()) {
    error(n, what + " is empty");
    return std::nullopt;
  }
  // Every identifier must be known; report the first unknown one exactly.
  static const std::regex ident("[A-Za-z_][A-Za-z0-9_]*");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ident); it != std::sregex_iterator(); ++it) {
    const std::string name = it->str();
    const auto pos = static_cast<int>(it->position());
    // digits followed by e/E are exponents, not identifiers
    if (pos > 0 && (std::isdigit(static_cast<unsigned char>(text[pos - 1])) || text[pos - 1] == '.')) continue;
    std::size_t after = it->position() + name.size();
    while (after < text.size() && text[after] == ' ') ++after;
    const bool call = after < text.size() && text[after] == '(';
    if (call) {
      if (!expression_functions().count(name)) {
        error(at(n, quote + pos), what + ": unknown function '" + name + "'");
        return std::nullopt;
      }
      continue;
    }
    if (name == "pi") continue;
    auto k = kind_.find(name);
    if (k == kind_.end()) {
      error(at(n, quote + pos), what + ": unknown symbol '" + name + "'");
      return std::nullopt;
    }
    if (k->second == "coordinate" && !allow_coordinates) {
      error(at(n, quote + pos), what + " may not depend on the coordinate '" + name + "'");
      return std::nullopt;
    }
  }
  try {
    GiNaC::parser reader(table_, true);
    ex e = reader(rationalize_literals(text));
    return e.subs(baked_);
  } catch (const std::exception& err) {
    error(at(n, quote), what + ": cannot parse '" + text + "': " + err.what());
    return std::nullopt;
  }
}

double Parser::at_defaults(const ex& e) const {
  const ex v = GiNaC::evalf(e.subs(spec_.default_values()));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return std::nan("");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

std::optional<ex> Parser::constant_value(const YAML::Node& n, const std::string& what) {
  auto e = expression(n, what, false);
  if (!e) return std::nullopt;
  if (!GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(*e)) ||
      !std::isfinite(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(*e)).to_double())) {
    error(n, what + " must be a finite number");
    return std::nullopt;
  }
  return e;
}

bool Parser::declare(const YAML::Node& where, const std::string& name, const std::string& kind) {
  if (!is_identifier(name)) {
    error(where, kind + " name '" + name + "' is not a valid name (letters, digits, _)");
    return false;
  }
  if (cxx_keywords().count(name) || name == "pi" || expression_functions().count(name)) {
    error(where, kind + " name '" + name + "' is reserved");
    return false;
  }
  if (kind_.count(name)) {
    error(where, kind + " '" + name + "' is already defined as a " + kind_[name]);
    return false;
  }
  kind_[name] = kind;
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
    // yaml-cpp nodes are references: assigning one would overwrite the file's node, so reset()
    YAML::Node value;
    value.reset(kv.second);
    if (kv.second.IsMap()) {
      check_keys(kv.second, {"value", "baked", "doc"}, "parameter '" + name + "'");
      value.reset(kv.second["value"]);
      if (!value) {
        error(kv.second, "parameter '" + name + "': missing 'value'");
        continue;
      }
      if (kv.second["baked"]) {
        const std::string b = kv.second["baked"].Scalar();
        if (b != "true" && b != "false") {
          error(kv.second["baked"], "parameter '" + name + "': baked must be true or false");
          continue;
        }
        p.runtime = b != "true";
      }
      if (kv.second["doc"]) p.doc = kv.second["doc"].Scalar();
    }
    auto v = constant_value(value, "parameter '" + name + "'");
    if (!v) continue;
    p.value = *v;
    p.value_text = value.Scalar();
    p.symbol = GiNaC::symbol(name);
    table_[name] = p.runtime ? ex(p.symbol) : *v;
    if (!p.runtime) baked_[p.symbol] = *v;
    spec_.parameters.push_back(p);
  }
}

void Parser::read_derived(const YAML::Node& n) {
  if (!n) return;
  if (!expect_map(n, "derived")) return;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    auto e = expression(kv.second, "derived '" + name + "'", false);
    if (!declare(kv.first, name, "derived parameter") || !e) continue;
    table_[name] = *e;
    spec_.derived.push_back({name, kv.second.Scalar(), *e, at(kv.first)});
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
      c.doc = item.begin()->second.Scalar();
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
    if (!e) return std::nullopt;
    v[static_cast<std::size_t>(i)] = *e;
  }
  return v;
}

void Parser::read_gravity(const YAML::Node& root) {
  const YAML::Node n = root["gravity"];
  if (!n) {
    if (!kind_.count("g")) {
      error(SourceLocation{1, 1}, "missing 'gravity' (and no parameter 'g' for the default [0, 0, -g])");
      return;
    }
    spec_.gravity = {0, 0, -table_["g"]};
    return;
  }
  if (auto v = vector3(n, "gravity")) spec_.gravity = *v;
}

void Parser::check_step(Step& s, const YAML::Node& where) {
  std::vector<GiNaC::symbol> used;
  for (const auto& q : spec_.q)
    if (s.amount.has(q)) used.push_back(q);
  if (used.empty()) return;
  if (used.size() > 1) {
    error(where, "'" + s.text + "' holds more than one coordinate; give each its own step");
    return;
  }
  const ex e = s.amount.expand();
  const ex k = e.coeff(used[0], 1);
  const ex rest = e - k * used[0];
  if (e.degree(used[0]) != 1 || !(k == 1 || k == -1) || rest.has(used[0]) ||
      std::any_of(spec_.q.begin(), spec_.q.end(), [&](const auto& q) { return rest.has(q); })) {
    error(where, "coordinate '" + used[0].get_name() + "' must enter as " + used[0].get_name() +
                     " + constant or -" + used[0].get_name() + " + constant, not '" + s.text + "'");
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
  if (std::any_of(spec_.frames.begin(), spec_.frames.end(), [&](const Frame& o) { return o.name == f.name; })) {
    error(n["name"], "frame '" + f.name + "' is defined twice");
    return;
  }
  auto parent = name_field(n, "parent", "frame '" + f.name + "'");
  if (!parent) return;
  f.parent = *parent;
  f.parent_where = at(n["parent"]);

  const bool dh = n["theta"] || n["d"] || n["a"] || n["alpha"];
  const int forms = (dh ? 1 : 0) + (n["floating"] ? 1 : 0) + (n["steps"] ? 1 : 0);
  if (forms != 1) {
    error(n, "frame '" + f.name + "' needs exactly one of: D-H entries (theta, d, a, alpha), floating, steps");
    return;
  }
  auto add_step = [&](Step::Kind kind, int axis, const YAML::Node& node, const std::string& what) {
    auto e = expression(node, "frame '" + f.name + "' " + what, true);
    if (!e) return;
    Step s{kind, axis, *e, node.Scalar(), at(node)};
    if (s.amount.is_zero()) return;  // an identity step changes nothing
    const std::size_t before = diags_.size();
    check_step(s, node);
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
      error(fl, "floating takes six expressions: x, y, z, yaw (z), pitch (y), roll (x)");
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
    if (!expect_seq(st, "steps")) return;
    static const std::map<std::string, std::pair<Step::Kind, int>> kinds = {
        {"rx", {Step::Kind::Rotation, 0}},    {"ry", {Step::Kind::Rotation, 1}},
        {"rz", {Step::Kind::Rotation, 2}},    {"tx", {Step::Kind::Translation, 0}},
        {"ty", {Step::Kind::Translation, 1}}, {"tz", {Step::Kind::Translation, 2}}};
    for (const auto& item : st) {
      if (!item.IsMap() || item.size() != 1 || !kinds.count(item.begin()->first.Scalar())) {
        error(item, "a step is one of {rx|ry|rz|tx|ty|tz: expression}");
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
        error(where, "body '" + b.name + "': inertia is not symmetric (entry " + std::to_string(i + 1) + "," +
                         std::to_string(j + 1) + " differs from " + std::to_string(j + 1) + "," +
                         std::to_string(i + 1) + ")");
        return;
      }
  double v[9];
  for (int i = 0; i < 9; ++i) v[i] = at_defaults(I[static_cast<std::size_t>(i)]);
  const double m1 = v[0];
  const double m2 = v[0] * v[4] - v[1] * v[3];
  const double m3 = v[0] * (v[4] * v[8] - v[5] * v[7]) - v[1] * (v[3] * v[8] - v[5] * v[6]) +
                    v[2] * (v[3] * v[7] - v[4] * v[6]);
  if (!(m1 > 0 && m2 > 0 && m3 > 0)) {
    error(where, "body '" + b.name + "': inertia is not positive definite at the default parameters");
    return;
  }
  // A rigid body's principal moments obey the triangle inequality; with a
  // diagonal tensor that is Ixx + Iyy >= Izz and its permutations.
  const double tol = 1e-12 * (v[0] + v[4] + v[8]);
  if (v[0] + v[4] < v[8] - tol || v[4] + v[8] < v[0] - tol || v[0] + v[8] < v[4] - tol) {
    error(where, "body '" + b.name + "': inertia violates the triangle inequality (no rigid body has it)");
  }
}

void Parser::read_bodies(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "bodies")) return;
  std::set<std::string> names;
  for (const auto& item : n) {
    if (!expect_map(item, "a body")) continue;
    check_keys(item, {"name", "frame", "mass", "com", "inertia", "doc"}, "body");
    auto name = name_field(item, "name", "body");
    if (!name) continue;
    if (!names.insert(*name).second) {
      error(item["name"], "body '" + *name + "' is defined twice");
      continue;
    }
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
    if (!(at_defaults(b.mass) > 0)) {
      error(item["mass"], "body '" + b.name + "': mass must be positive at the default parameters");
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
  std::set<std::string> names;
  for (const auto& item : n) {
    if (!expect_map(item, "a contact")) continue;
    check_keys(item, {"name", "frame", "point", "doc"}, "contact");
    auto name = name_field(item, "name", "contact");
    if (!name) continue;
    if (!names.insert(*name).second) {
      error(item["name"], "contact '" + *name + "' is defined twice");
      continue;
    }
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
      error(spec_.frames[i].parent_where, "frame '" + spec_.frames[i].name + "': the parents form a cycle");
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
  std::map<std::string, std::map<std::string, SourceLocation>> on_path;  // frame -> coordinate -> where
  std::set<std::string> used;
  for (const auto& f : spec_.frames) {
    auto seen = f.parent == "world" ? std::map<std::string, SourceLocation>{} : on_path[f.parent];
    for (const auto& s : f.steps) {
      for (std::size_t k = 0; k < spec_.q.size(); ++k) {
        if (!s.amount.has(spec_.q[k])) continue;
        const std::string& name = spec_.coordinates[k].name;
        if (seen.count(name)) {
          error(s.where, "coordinate '" + name + "' is used twice on one path from the world (first at line " +
                             std::to_string(seen[name].line) + ")");
        }
        seen[name] = s.where;
        used.insert(name);
      }
    }
    on_path[f.name] = seen;
  }
  for (const auto& c : spec_.coordinates)
    if (!used.count(c.name)) error(c.where, "coordinate '" + c.name + "' is never used by a frame");
}

ParseResult Parser::run(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diags_.push_back({file_, e.mark.line + 1, e.mark.column + 1, "YAML syntax: " + e.msg});
    return {std::nullopt, diags_};
  }
  if (!root.IsMap()) {
    diags_.push_back({file_, 1, 1, "a model file is a YAML mapping (model:, parameters:, coordinates:, frames:, ...)"});
    return {std::nullopt, diags_};
  }
  check_keys(root, {"model", "description", "parameters", "derived", "coordinates", "gravity", "frames", "bodies", "contacts"},
             "the model file");
  spec_.file = file_;
  if (auto name = name_field(root, "model", "model file")) spec_.name = *name;
  if (root["description"]) spec_.description = root["description"].Scalar();
  table_["pi"] = GiNaC::Pi;
  read_parameters(root["parameters"]);
  read_derived(root["derived"]);
  read_coordinates(root["coordinates"]);
  read_gravity(root);
  read_frames(root["frames"]);
  read_bodies(root["bodies"]);
  read_contacts(root["contacts"]);
  if (diags_.empty()) check_tree();
  if (diags_.empty() && spec_.bodies.empty()) diags_.push_back({file_, 1, 1, "the model has no body"});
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
