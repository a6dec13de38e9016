// Expression DAG with hash-consing (CSE), constant folding and a canonical
// order (see expression_graph.hpp); emit/graph_writer.cpp turns it into C++.

#include "tripodyn/gen/expression_graph.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace tripodyn::gen {

using GiNaC::ex;

namespace {
std::uint64_t mix(std::uint64_t h) {  // splitmix64 finaliser
  h += 0x9e3779b97f4a7c15ULL;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}
std::uint64_t hash_text(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char ch : s) h = (h ^ ch) * 1099511628211ULL;
  return h;
}
/// The functions an expression may call, by GiNaC name (and by the emitted
/// name, fabs, for abs); nullptr for any other.
double (*unary_function(const std::string& name))(double) {
  static const std::map<std::string, double (*)(double)> table = {
      {"sin", [](double x) { return std::sin(x); }},   {"cos", [](double x) { return std::cos(x); }},
      {"tan", [](double x) { return std::tan(x); }},   {"exp", [](double x) { return std::exp(x); }},
      {"log", [](double x) { return std::log(x); }},   {"abs", [](double x) { return std::fabs(x); }},
      {"fabs", [](double x) { return std::fabs(x); }}, {"asin", [](double x) { return std::asin(x); }},
      {"acos", [](double x) { return std::acos(x); }}, {"atan", [](double x) { return std::atan(x); }}};
  const auto it = table.find(name);
  return it == table.end() ? nullptr : it->second;
}
}  // namespace

OperationCount& OperationCount::operator+=(const OperationCount& o) {
  adds += o.adds;
  muls += o.muls;
  divs += o.divs;
  trig += o.trig;
  sqrts += o.sqrts;
  other += o.other;
  return *this;
}

std::string OperationCount::summary() const {
  std::string s = fmt::format("{} add, {} mul, {} div, {} sin/cos, {} sqrt", adds, muls, divs, trig, sqrts);
  if (other) s += fmt::format(", {} other calls", other);
  return s;
}

std::string format_double(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

ExpressionGraph::ExpressionGraph(const Program& program, std::map<ex, GraphInput, GiNaC::ex_is_less> inputs)
    : program_(program), inputs_(std::move(inputs)) {}

int ExpressionGraph::compare(int a, int b) const {
  if (a == b) return 0;
  const Node &x = node(a), &y = node(b);
  if (x.hash != y.hash) return x.hash < y.hash ? -1 : 1;
  if (x.op != y.op) return x.op < y.op ? -1 : 1;
  if (x.value != y.value) return x.value < y.value ? -1 : 1;
  if (x.text != y.text) return x.text < y.text ? -1 : 1;
  if (x.input != y.input) return x.input < y.input ? -1 : 1;
  if (x.lane != y.lane) return x.lane < y.lane ? -1 : 1;
  if (x.args.size() != y.args.size()) return x.args.size() < y.args.size() ? -1 : 1;
  for (std::size_t i = 0; i < x.args.size(); ++i)
    if (int c = compare(x.args[i], y.args[i])) return c;
  return 0;
}

bool ExpressionGraph::less(int a, int b) const { return compare(a, b) < 0; }

int ExpressionGraph::intern(Node n) {
  if (n.op == Op::Add || n.op == Op::Mul) std::sort(n.args.begin(), n.args.end(), [this](int a, int b) { return less(a, b); });
  std::uint64_t h = mix(static_cast<std::uint64_t>(n.op) + 1);
  if (n.op == Op::Constant || n.op == Op::Pow) h = mix(h ^ std::bit_cast<std::uint64_t>(n.value));
  if (!n.text.empty()) h = mix(h ^ hash_text(n.role.empty() ? n.text : n.role));
  if (n.op == Op::Input) h = mix(h ^ static_cast<std::uint64_t>(n.input));
  n.deps = 0;
  if (n.op == Op::Input)
    n.deps = n.input == InputKind::State ? kState : n.input == InputKind::RuntimeParameter ? kRuntime : kBaked;
  for (int a : n.args) {
    h = mix(h ^ node(a).hash);
    n.deps |= node(a).deps;
  }
  n.hash = h;
  std::string key = key_of(n);
  auto it = interned_.find(key);
  if (it != interned_.end()) return it->second;
  nodes_.push_back(std::move(n));
  const int id = static_cast<int>(nodes_.size()) - 1;
  interned_.emplace(std::move(key), id);
  return id;
}

std::string ExpressionGraph::key_of(const Node& n) {
  std::string key = fmt::format("{}|{}|{}|{}|{}|", static_cast<int>(n.op), std::bit_cast<std::uint64_t>(n.value), n.text,
                                static_cast<int>(n.input), n.lane);
  for (int a : n.args) key += std::to_string(a) + ",";
  return key;
}

int ExpressionGraph::find(Node n) const {
  if (n.op == Op::Add || n.op == Op::Mul) std::sort(n.args.begin(), n.args.end(), [this](int a, int b) { return less(a, b); });
  const auto it = interned_.find(key_of(n));
  return it == interned_.end() ? -1 : it->second;
}

int ExpressionGraph::constant(double v) {
  if (v == 0) v = 0;  // no negative zero
  Node n;
  n.op = Op::Constant;
  n.value = v;
  return intern(std::move(n));
}

// A node as coefficient * magnitude (magnitude = -1 when the node is a constant).
std::pair<double, int> ExpressionGraph::split(int id) const {
  const Node& n = node(id);
  if (n.op == Op::Constant) return {n.value, -1};
  // make_product() builds every product with a coefficient as {body, constant}
  if (n.op == Op::Mul && n.args.size() == 2) {
    if (node(n.args[0]).op == Op::Constant) return {node(n.args[0]).value, n.args[1]};
    if (node(n.args[1]).op == Op::Constant) return {node(n.args[1]).value, n.args[0]};
  }
  return {1.0, id};
}

// A node as number * P * S: P its parameter-only factor, S its factor that
// depends on the state (-1 where there is none).
ExpressionGraph::Term ExpressionGraph::split_term(int id) const {
  const auto [number, mag] = split(id);
  if (mag < 0) return {number, -1, -1};
  if (parameter_only(mag)) return {number, mag, -1};
  const Node& n = node(mag);
  // make_product() builds a product of both kinds as {S, P}
  if (n.op == Op::Mul && n.args.size() == 2) {
    const bool p0 = parameter_only(n.args[0]), p1 = parameter_only(n.args[1]);
    if (p0 != p1) return {number, p0 ? n.args[0] : n.args[1], p0 ? n.args[1] : n.args[0]};
  }
  return {number, -1, mag};
}

int ExpressionGraph::make_product(std::vector<int> factors) {
  // Pull every factor's numeric coefficient out, so -(a - b) and (b - a)
  // meet as one node whatever form GiNaC gave them; keep the parameter-only
  // factors apart from the state ones, so that the per-call code multiplies
  // by one hoisted constant (k.c12 * s) whatever the order of the factors.
  // Constants multiply in sorted order: GiNaC's operand order varies from
  // run to run, and floating-point products depend on their order.
  std::vector<double> coefs;
  std::vector<int> params, states;
  for (int f : factors) {
    Term t = split_term(f);
    if (t.parameters >= 0) {  // a hoisted (number * P) factor: its number joins the others
      const auto [number, mag] = split(t.parameters);
      t.number *= number;
      t.parameters = mag;
    }
    coefs.push_back(t.number);
    for (int part : {t.parameters, t.state}) {
      if (part < 0) continue;
      const Node& n = node(part);
      auto& list = part == t.parameters ? params : states;
      if (n.op == Op::Mul) {  // split_term() has taken any {S, P} pair apart
        list.insert(list.end(), n.args.begin(), n.args.end());  // flatten
      } else {
        list.push_back(part);
      }
    }
  }
  std::sort(coefs.begin(), coefs.end());
  double coef = 1.0;
  for (double c : coefs) coef *= c;
  if (coef == 0) return constant(0);
  const auto product_of = [this](std::vector<int> args) {
    if (args.empty()) return -1;
    if (args.size() == 1) return args[0];
    Node n;
    n.op = Op::Mul;
    n.args = std::move(args);
    return intern(std::move(n));
  };
  int P = product_of(std::move(params));
  const int S = product_of(std::move(states));
  if (P >= 0 && S >= 0 && std::fabs(coef) != 1.0) {
    // the number joins the hoisted constant: 0.5 * m2 * s is (0.5 m2) * s, one multiplication per call
    Node n;
    n.op = Op::Mul;
    n.args = {P, constant(std::fabs(coef))};
    P = intern(std::move(n));
    coef = coef < 0 ? -1.0 : 1.0;
  }
  int body = P >= 0 && S >= 0 ? product_of({S, P}) : P >= 0 ? P : S;
  if (body < 0) return constant(coef);
  if (coef == 1.0) return body;
  Node n;
  n.op = Op::Mul;
  n.args = {body, constant(coef)};
  return intern(std::move(n));
}

// Canonical sign: the first term in canonical order has a positive
// coefficient. So the terms (coefficient, magnitude) are sorted in that
// order; equal magnitudes combine (x + 2 x = 3 x); zero sums vanish.
std::vector<std::pair<double, int>> ExpressionGraph::combined_terms(std::vector<std::pair<double, int>> parts) const {
  std::sort(parts.begin(), parts.end(), [this](const auto& a, const auto& b) {
    if (int c = compare(a.second, b.second)) return c < 0;
    return a.first < b.first;
  });
  std::vector<std::pair<double, int>> merged;
  for (const auto& p : parts) {
    if (!merged.empty() && merged.back().second == p.second) {
      merged.back().first += p.first;
    } else {
      merged.push_back(p);
    }
  }
  parts.clear();
  for (const auto& p : merged)
    if (p.first != 0) parts.push_back(p);
  return parts;
}

int ExpressionGraph::make_sum(std::vector<int> terms) {
  std::vector<double> constants;
  std::vector<std::pair<double, int>> parts;  // coefficient, magnitude (parameter-only terms, or all of them)
  std::vector<std::pair<int, std::vector<int>>> by_state;  // state factor -> its parameter-only coefficients
  for (int t : terms) {
    const Term tt = split_term(t);
    if (tt.state >= 0) {
      // group the terms of one state factor: a s + b s = (a + b) s, with a + b hoisted
      auto it = std::find_if(by_state.begin(), by_state.end(), [&](const auto& g) { return g.first == tt.state; });
      if (it == by_state.end()) it = by_state.insert(by_state.end(), {tt.state, {}});
      it->second.push_back(tt.parameters >= 0 ? make_product({tt.parameters, constant(tt.number)}) : constant(tt.number));
      continue;
    }
    if (tt.parameters < 0) {
      constants.push_back(tt.number);
    } else {
      parts.push_back({tt.number, tt.parameters});
    }
  }
  // the state-dependent terms: one per state factor, its coefficient a
  // parameter-only sum (or a number)
  for (auto& [state, coefs] : by_state) {
    int coef = coefs.size() == 1 ? coefs[0] : make_sum(coefs);
    const Term c = split_term(coef);
    if (c.number == 0) continue;
    // coefficient = number * P: the term is number * (S * P)
    parts.push_back({c.number, c.parameters >= 0 ? make_product({state, c.parameters}) : state});
  }
  std::sort(constants.begin(), constants.end());  // order-independent rounding, as above
  double folded = 0;
  for (double c : constants) folded += c;
  if (parts.empty()) return constant(folded);
  parts = combined_terms(std::move(parts));
  if (parts.empty()) return constant(folded);
  // the parameter-only terms (and the number) of a sum with state terms are
  // one hoisted constant: s + a + b = s + k.c3
  std::vector<std::pair<double, int>> state_parts, param_parts;
  for (const auto& p : parts) (parameter_only(p.second) ? param_parts : state_parts).push_back(p);
  if (!state_parts.empty() && (param_parts.size() + (folded != 0 ? 1 : 0)) >= 2) {
    std::vector<int> ps;
    for (const auto& [c, mag] : param_parts) ps.push_back(make_product({mag, constant(c)}));
    if (folded != 0) ps.push_back(constant(folded));
    const Term c = split_term(make_sum(ps));
    state_parts.push_back({c.number, c.parameters});
    std::sort(state_parts.begin(), state_parts.end(), [this](const auto& a, const auto& b) {
      if (int k = compare(a.second, b.second)) return k < 0;
      return a.first < b.first;
    });
    parts = state_parts;
    folded = 0;
  }
  const double sign = parts[0].first < 0 ? -1.0 : 1.0;
  std::vector<int> args;
  for (const auto& [c, mag] : parts) args.push_back(make_product({mag, constant(sign * c)}));
  if (folded != 0) args.push_back(constant(sign * folded));
  int body = args[0];
  if (args.size() > 1) {
    Node n;
    n.op = Op::Add;
    n.args = std::move(args);
    body = intern(std::move(n));
  }
  return sign > 0 ? body : make_product({body, constant(-1.0)});
}

int ExpressionGraph::add(const ex& e) {
  if (auto it = memo_.find(e); it != memo_.end()) return it->second;
  int id = -1;
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) throw std::runtime_error("complex constant in an expression");
    id = constant(n.to_double());
  } else if (GiNaC::is_a<GiNaC::constant>(e)) {
    id = constant(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double());
  } else if (GiNaC::is_a<GiNaC::symbol>(e)) {
    id = add_symbol(GiNaC::ex_to<GiNaC::symbol>(e));
  } else if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    std::vector<int> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(add(e.op(i)));
    id = GiNaC::is_a<GiNaC::add>(e) ? make_sum(std::move(args)) : make_product(std::move(args));
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    id = add_power(e);
  } else if (GiNaC::is_a<GiNaC::function>(e)) {
    id = add_call(e);
  } else {
    throw std::runtime_error("unsupported expression kind in code generation");
  }
  memo_.emplace(e, id);
  return id;
}

// An input, or a temporary of the program: its definition's node, labelled.
int ExpressionGraph::add_symbol(const GiNaC::symbol& sym) {
  if (auto in = inputs_.find(sym); in != inputs_.end()) {
    Node n;
    n.op = Op::Input;
    n.text = in->second.text;
    n.input = in->second.kind;
    n.role = in->second.role;
    n.lane = in->second.lane;
    return intern(std::move(n));
  }
  const ex* def = program_.definition_of(sym);
  if (def == nullptr) throw std::runtime_error("symbol '" + sym.get_name() + "' is neither an input nor a temporary");
  const int id = add(*def);
  // Of the temporaries that give one node, the earliest in the program
  // names it: not the first one met, since GiNaC's operand order (hence
  // the order of the walk) changes from run to run.
  const auto& label = program_.label_of(sym);
  if (!label.name.empty()) {
    const long index = program_.index_of(sym);
    auto [it, inserted] = labels_.emplace(id, std::make_pair(index, label));
    if (!inserted && index < it->second.first) it->second = {index, label};
  }
  return id;
}

int ExpressionGraph::add_power(const ex& e) {
  const int base = add(e.op(0));
  const ex expo = e.op(1);
  if (!GiNaC::is_a<GiNaC::numeric>(expo)) throw std::runtime_error("symbolic exponent in an expression");
  const double p = GiNaC::ex_to<GiNaC::numeric>(expo).to_double();
  const auto [coef, mag] = split(base);
  if (mag < 0) return constant(std::pow(coef, p));
  Node n;
  n.op = Op::Pow;
  n.value = p;
  if (coef != 1.0 && (coef > 0 || std::floor(p) == p)) {
    // (k m)^p = k^p m^p: (s - c)^2 and (c - s)^2 must meet as one node
    n.args = {mag};
    return make_product({intern(std::move(n)), constant(std::pow(coef, p))});
  }
  n.args = {base};
  return intern(std::move(n));
}

// A function of one argument: folded when the argument is a number.
int ExpressionGraph::add_call(const ex& e) {
  const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
  std::vector<int> args;
  bool all_constant = true;
  for (std::size_t i = 0; i < e.nops(); ++i) {
    args.push_back(add(e.op(i)));
    all_constant = all_constant && node(args.back()).op == Op::Constant;
  }
  const auto f = unary_function(name);
  if (f == nullptr || args.size() != 1) throw std::runtime_error("unsupported function '" + name + "'");
  if (all_constant) return constant(f(node(args[0]).value));
  Node n;
  n.op = Op::Call;
  n.text = name == "abs" ? "fabs" : name;
  n.args = std::move(args);
  return intern(std::move(n));
}

double ExpressionGraph::evaluate(int id, const std::map<std::string, double>& parameters) const {
  const Node& n = node(id);
  switch (n.op) {
    case Op::Constant: return n.value;
    case Op::Input: {
      if (n.input == InputKind::BakedLiteral) return std::stod(n.text);
      auto it = parameters.find(n.text);
      if (n.input == InputKind::State || it == parameters.end()) throw std::logic_error("evaluate: not a parameter: " + n.text);
      return it->second;
    }
    case Op::Add: {
      double s = 0;
      for (int a : n.args) s += evaluate(a, parameters);
      return s;
    }
    case Op::Mul: {
      double p = 1;
      for (int a : n.args) p *= evaluate(a, parameters);
      return p;
    }
    case Op::Pow: return std::pow(evaluate(n.args[0], parameters), n.value);
    case Op::Call: {
      const auto f = unary_function(n.text);
      if (f == nullptr) throw std::logic_error("evaluate: unknown function " + n.text);
      return f(evaluate(n.args[0], parameters));
    }
  }
  return 0;
}

namespace {

// A short number as a word of a name; empty for any other.
std::string number_word(double v) {
  static const std::map<double, std::string> words = {
      {0.5, "half"},         {2.0, "twice"},       {0.25, "quarter"},      {3.0, "x3"},          {4.0, "x4"},
      {1.0 / 3, "third"},    {1.0 / 6, "sixth"},   {1.0 / 12, "twelfth"},  {1.0 / 24, "x1_24"},  {6.0, "x6"},
      {1.5, "x1_5"},         {12.0, "x12"}};
  const auto it = words.find(v);
  return it == words.end() ? "" : it->second;
}

// The structure of a node for its name: like its hash, but of an input's
// text (a leg's mount cosine by its value, not its role), never of a value
// of a parameter (which is a symbol here).
std::uint64_t naming_hash(const ExpressionGraph& g, int id) {
  const auto& n = g.node(id);
  std::uint64_t h = mix(static_cast<std::uint64_t>(n.op) + 17);
  if (n.op == ExpressionGraph::Op::Constant || n.op == ExpressionGraph::Op::Pow) h = mix(h ^ std::bit_cast<std::uint64_t>(n.value));
  if (!n.text.empty()) h = mix(h ^ hash_text(n.text));
  std::vector<std::uint64_t> args;
  for (int a : n.args) args.push_back(naming_hash(g, a));
  if (n.op == ExpressionGraph::Op::Add || n.op == ExpressionGraph::Op::Mul) std::sort(args.begin(), args.end());
  for (std::uint64_t a : args) h = mix(h ^ a);
  return h;
}

// The term written out as a name ("d1_g_m1_half", "m2_plus_m3", "d2_sq",
// "d1_mount_c1"), or empty when it is not short: parameters, the legs' mount
// sines and cosines, a few numbers, products, sums and squares of them.
std::string spelled_out(const ExpressionGraph& g, int id, int depth) {
  using Op = ExpressionGraph::Op;
  const auto& n = g.node(id);
  if (depth > 3) return "";
  switch (n.op) {
    case Op::Input:  // a leg's mount sine or cosine (leg.mount_c of lane 1): mount_c1
      if (n.input != InputKind::BakedLiteral) return n.text;
      return n.role.rfind("leg.", 0) == 0 && n.lane >= 0 ? n.role.substr(4) + std::to_string(n.lane) : "";
    case Op::Pow: {
      const std::string base = spelled_out(g, n.args[0], depth + 1);
      if (base.empty()) return "";
      if (n.value == 2) return base + "_sq";
      if (n.value == -1) return "inv_" + base;
      if (n.value == 0.5) return "sqrt_" + base;
      return "";
    }
    case Op::Mul: {
      std::vector<std::string> factors;
      std::string number, sign;
      for (int a : n.args) {
        if (g.node(a).op == Op::Constant) {
          const double v = g.node(a).value;
          if (v < 0) sign = "_neg";
          if (std::fabs(v) != 1 && (number = number_word(std::fabs(v))).empty()) return "";
          continue;
        }
        const std::string f = spelled_out(g, a, depth + 1);
        if (f.empty() || g.node(a).op == Op::Add) return "";  // a product of sums is not short
        factors.push_back(f);
      }
      std::sort(factors.begin(), factors.end());
      std::string name;
      for (const auto& f : factors) name += (name.empty() ? "" : "_") + f;
      return name + (number.empty() ? "" : "_" + number) + sign;
    }
    case Op::Add: {
      std::vector<std::string> terms;
      for (int a : n.args) {
        const std::string t = spelled_out(g, a, depth + 1);
        if (t.empty() || g.node(a).op == Op::Add) return "";
        terms.push_back(t);
      }
      std::sort(terms.begin(), terms.end());
      std::string name;
      for (const auto& t : terms) name += (name.empty() ? "" : "_plus_") + t;
      return name;
    }
    default: return "";
  }
}

}  // namespace

std::string ConstantPool::term_name(const ExpressionGraph& g, int id) {
  std::string name = spelled_out(g, id, 0);
  if (name.empty() || name.size() > 32 || name.find("__") != std::string::npos)
    name = fmt::format("c{:06x}", naming_hash(g, id) & 0xffffff);
  return name;
}

std::string ConstantPool::reference(const ExpressionGraph& g, int id) {
  const std::pair key{&g, id};
  if (auto it = spelled_.find(key); it != spelled_.end()) return it->second;
  const auto& n = g.node(id);
  const bool runtime = n.deps & ExpressionGraph::kRuntime;
  std::string spelling;
  if (n.op == ExpressionGraph::Op::Input && n.input == InputKind::BakedLiteral) {
    spelling = n.text[0] == '-' ? "(" + n.text + ")" : n.text;
  } else if (n.op == ExpressionGraph::Op::Input) {
    spelling = runtime ? "k." + n.text : "baked::" + n.text;
  } else {
    std::string name;
    if (auto p = preferred_.find(key); p != preferred_.end() && !used_names_.count(p->second)) name = p->second;
    if (const Program::Label* l = g.label(id); name.empty() && l != nullptr && !used_names_.count(l->name)) name = l->name;
    auto& list = runtime ? runtime_ : baked_;
    if (name.empty()) name = term_name(g, id);
    const std::string base = name;
    for (int k = 2; used_names_.count(name); ++k) name = fmt::format("{}_{}", base, k);
    used_names_.insert(name);
    list.push_back({&g, id, name});
    spelling = runtime ? "k." + name : "k_" + name;
  }
  spelled_.emplace(key, spelling);
  return spelling;
}

}  // namespace tripodyn::gen
