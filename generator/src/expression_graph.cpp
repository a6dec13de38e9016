// Expression DAG with hash-consing (CSE), constant folding and a canonical
// order, and its emission as straight-line C++ (see expression_graph.hpp).

#include "tripodyn/gen/expression_graph.hpp"

#include "tripodyn/gen/lane_plan.hpp"
#include "tripodyn/gen/register_schedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace tripodyn::gen {

using GiNaC::ex;

namespace {
// When an operation's result is ready, in steps of one addition or
// multiplication (about 3 cycles each on current x86-64 cores): what the
// emitter orders a sum's terms and a product's factors by.
constexpr int kDivideSteps = 4, kSqrtSteps = 6, kCallSteps = 10;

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
  // Canonical sign: the first term in canonical order has a positive coefficient.
  std::sort(parts.begin(), parts.end(), [this](const auto& a, const auto& b) {
    if (int c = compare(a.second, b.second)) return c < 0;
    return a.first < b.first;
  });
  // equal magnitudes combine (x + 2 x = 3 x); zero sums vanish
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
    if (auto in = inputs_.find(e); in != inputs_.end()) {
      Node n;
      n.op = Op::Input;
      n.text = in->second.text;
      n.input = in->second.kind;
      n.role = in->second.role;
      n.lane = in->second.lane;
      id = intern(std::move(n));
    } else if (const ex* def = program_.definition_of(GiNaC::ex_to<GiNaC::symbol>(e))) {
      id = add(*def);
      // Of the temporaries that give one node, the earliest in the program
      // names it: not the first one met, since GiNaC's operand order (hence
      // the order of the walk) changes from run to run.
      const auto& sym = GiNaC::ex_to<GiNaC::symbol>(e);
      const auto& label = program_.label_of(sym);
      if (!label.name.empty()) {
        const long index = program_.index_of(sym);
        auto [it, inserted] = labels_.emplace(id, std::make_pair(index, label));
        if (!inserted && index < it->second.first) it->second = {index, label};
      }
    } else {
      throw std::runtime_error("symbol '" + GiNaC::ex_to<GiNaC::symbol>(e).get_name() + "' is neither an input nor a temporary");
    }
  } else if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    std::vector<int> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(add(e.op(i)));
    id = GiNaC::is_a<GiNaC::add>(e) ? make_sum(std::move(args)) : make_product(std::move(args));
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    const int base = add(e.op(0));
    const ex expo = e.op(1);
    if (!GiNaC::is_a<GiNaC::numeric>(expo)) throw std::runtime_error("symbolic exponent in an expression");
    const double p = GiNaC::ex_to<GiNaC::numeric>(expo).to_double();
    const auto [coef, mag] = split(base);
    if (mag < 0) {
      id = constant(std::pow(coef, p));
    } else if (coef != 1.0 && (coef > 0 || std::floor(p) == p)) {
      // (k m)^p = k^p m^p: (s - c)^2 and (c - s)^2 must meet as one node
      Node n;
      n.op = Op::Pow;
      n.value = p;
      n.args = {mag};
      id = make_product({intern(std::move(n)), constant(std::pow(coef, p))});
    } else {
      Node n;
      n.op = Op::Pow;
      n.value = p;
      n.args = {base};
      id = intern(std::move(n));
    }
  } else if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    std::vector<int> args;
    bool all_constant = true;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      args.push_back(add(e.op(i)));
      all_constant = all_constant && node(args.back()).op == Op::Constant;
    }
    const auto f = unary_function(name);
    if (f == nullptr || args.size() != 1) throw std::runtime_error("unsupported function '" + name + "'");
    if (all_constant) {
      id = constant(f(node(args[0]).value));
    } else {
      Node n;
      n.op = Op::Call;
      n.text = name == "abs" ? "fabs" : name;
      n.args = std::move(args);
      id = intern(std::move(n));
    }
  } else {
    throw std::runtime_error("unsupported expression kind in code generation");
  }
  memo_.emplace(e, id);
  return id;
}

namespace {
bool is_integer(double v) { return std::floor(v) == v && std::fabs(v) < 64; }
}  // namespace

ExpressionGraph::Emitted ExpressionGraph::emit(const std::vector<std::pair<std::string, int>>& outputs,
                                               const EmitContext& ctx) const {
  Emitted out;
  // per-call code: a parameter-only term is an atom, a name from the pool
  const auto hoisted = [&](int id) { return ctx.pool != nullptr && parameter_only(id); };
  // Legs in lanes (lane_plan.hpp): a packed node that computes is a vector
  // value; a packed input or constant is gathered into a vector where a
  // vector reads it, and read as itself by a double.
  const LanePlan* lp = ctx.lanes != nullptr && ctx.lanes->lanes > 0 && ctx.pool != nullptr ? ctx.lanes : nullptr;
  const auto gathered = [&](int id) {
    return lp != nullptr && lp->is_vector(id) && (parameter_only(id) || node(id).op == Op::Input);
  };
  const auto vector_value = [&](int id) { return lp != nullptr && lp->is_vector(id) && !gathered(id); };
  // the node a reader walks to: a packed value's leg-0 node holds every lane
  const auto canonical = [&](int id) {
    if (lp == nullptr || parameter_only(id) || node(id).op == Op::Input) return id;
    const int r = lp->pack_of(id);
    return r >= 0 ? r : id;
  };
  // 1. uses of every node reachable from the outputs (a squared base counts twice)
  std::unordered_map<int, int> uses;
  std::set<int> extracted;  // vector values that a double or an output reads a lane of
  {
    std::vector<int> stack;
    for (const auto& o : outputs) {
      const int c = canonical(o.second);
      if (vector_value(c)) extracted.insert(c);
      if (uses[c]++ == 0) stack.push_back(c);
    }
    while (!stack.empty()) {
      const int id = stack.back();
      stack.pop_back();
      if (hoisted(id)) continue;
      const Node& n = node(id);
      const int weight = (n.op == Op::Pow && is_integer(n.value) && std::fabs(n.value) >= 2) ? 2 : 1;
      for (int a : n.args) {
        const int c = canonical(a);
        if (!vector_value(id) && vector_value(c)) extracted.insert(c);
        if ((uses[c] += weight) == weight) stack.push_back(c);
      }
    }
  }

  // 2. post-order emission in canonical order
  /// A factor of a product as written: when it is ready (see Rendered), its
  /// text, and whether it is a vector.
  struct Factor {
    int ready = 0;
    std::string text;
    bool vector = false;
  };
  struct Rendered {
    std::string text;
    bool negative = false;  // text is the magnitude of a negative term
    int precedence = 3;     // 3 atom, 2 product, 1 sum
    std::vector<int> reads;  // the statements whose temporaries the text names
    int ready = 0;  // when the value is ready, in operations after the inputs (see the Add case)
    // A product written as f1 * f2 * ... (no division): its factors. Inside
    // another product its text is not parenthesised, so C++ multiplies its
    // factors in the outer product's chain: they are sorted there with it.
    std::vector<Factor> factors;
  };
  // A name or a constant: an atom.
  const auto atom = [](std::string text, bool negative, std::vector<int> reads = {}, int ready = 0) {
    Rendered r;
    r.text = std::move(text);
    r.negative = negative;
    r.reads = std::move(reads);
    r.ready = ready;
    return r;
  };
  // The statements in the order of the walk; written out at the end in
  // register_pressure_order (register_schedule.hpp). A numbered temporary is
  // named in the text by a placeholder, '\x01' and its number in the walk,
  // renamed in the written order so that x0, x1, ... read top to bottom.
  struct Statement {
    std::string text;
    std::string group;  // labelled temporaries: their tree-node group
    int number = -1;    // numbered temporaries: their number in the walk
    std::string decl;   // "const double "; empty for an output
    int node = -1;      // numbered temporaries: their node
  };
  std::vector<Statement> statements;
  std::vector<ScheduledStatement> dependencies;
  std::unordered_map<int, Rendered> done;
  int temp_count = 0, vector_count = 0;
  std::unordered_map<int, Rendered> gathers, lanes_read;  // vectors of packed inputs; one lane of a vector value
  const std::string vector_decl = lp == nullptr ? "" : "const " + (ctx.vector_type.empty() ? lp->type : ctx.vector_type) + " ";
  std::set<std::string> temp_names;
  std::string group;  // of the last labelled temporary
  OperationCount& cnt = out.count;

  auto atom_of = [](const Rendered& r) {
    if (!r.negative && r.precedence == 3) return r.text;
    return fmt::format("({}{})", r.negative ? "-" : "", r.text);
  };
  auto signed_text = [](const Rendered& r) { return (r.negative ? "-" : "") + r.text; };

  // A named vector statement: '\x02' and its number stand for the name until the renaming.
  const auto vector_statement = [&](const std::string& text, std::vector<int> reads) {
    Statement st;
    st.number = vector_count++;
    st.decl = vector_decl;
    const std::string name = '\x02' + std::to_string(st.number);
    st.text = name + " = " + text + ";";
    statements.push_back(std::move(st));
    dependencies.push_back({std::move(reads), true});
    return atom(name, false, {static_cast<int>(statements.size()) - 1});
  };
  const auto gather = [&](int id) {
    if (gathers.count(id)) return;
    std::vector<std::string> lanes;
    const auto& members = lp->members[static_cast<std::size_t>(id)];
    for (int l = 0; l < lp->width; ++l) {
      const int m = members[static_cast<std::size_t>(l < lp->lanes ? l : 0)];  // an unused lane repeats lane 0
      lanes.push_back(parameter_only(m) ? ctx.pool->reference(*this, m) : node(m).text);
    }
    Rendered v = vector_statement("{" + fmt::format("{}", fmt::join(lanes, ", ")) + "}", {});
    v.ready = 1;  // the lanes' insertions
    gathers.emplace(id, std::move(v));
  };
  // How the node being rendered (a vector value or a double) reads operand a.
  const auto operand = [&](int a, bool as_vector) -> const Rendered& {
    if (as_vector && gathered(a)) return gathers.at(a);
    const int c = canonical(a);
    if (!as_vector && vector_value(c)) {
      auto it = lanes_read.find(a);
      if (it == lanes_read.end()) {
        const Rendered& v = done.at(c);
        if (v.precedence != 3 || v.negative) throw std::logic_error("emit: a lane of an unnamed vector");
        it = lanes_read.emplace(a, atom(fmt::format("{}[{}]", v.text, lp->lane[static_cast<std::size_t>(a)]), false, v.reads, v.ready + 1))
                 .first;
      }
      return it->second;
    }
    return done.at(c);
  };
  // whether the node being rendered (a vector value when as_vector) reads operand a as a vector
  const auto reads_vector = [&](int a, bool as_vector) { return as_vector && (gathered(a) || vector_value(canonical(a))); };
  // a double reads one lane of a vector value: never through the Pow inside a product
  const auto lane_of_vector = [&](int a, bool as_vector) { return !as_vector && vector_value(canonical(a)); };

  std::function<void(int)> visit = [&](int id) {
    if (done.count(id)) return;
    if (hoisted(id)) {
      // -c is the negation of c's constant, not a constant of its own
      const auto [number, mag] = split(id);
      if (number == -1.0 && mag >= 0 && parameter_only(mag)) {
        done.emplace(id, atom(ctx.pool->reference(*this, mag), true));
      } else {
        done.emplace(id, atom(ctx.pool->reference(*this, id), false));
      }
      return;
    }
    const Node& n = node(id);
    const bool as_vector = vector_value(id);
    for (int a : n.args) {
      visit(canonical(a));
      if (as_vector && gathered(a)) gather(a);
    }
    Rendered r;
    for (int a : n.args) {
      const auto& reads = operand(a, as_vector).reads;
      r.reads.insert(r.reads.end(), reads.begin(), reads.end());
    }
    switch (n.op) {
      case Op::Constant:
        r.text = format_double(std::fabs(n.value));
        r.negative = n.value < 0;
        break;
      case Op::Input:
        if (n.input == InputKind::BakedLiteral) {
          r.text = n.text[0] == '-' ? n.text.substr(1) : n.text;
          r.negative = n.text[0] == '-';
        } else {
          r.text = n.input == InputKind::State            ? n.text
                   : n.input == InputKind::RuntimeParameter ? "p." + n.text
                                                            : "baked::" + n.text;
        }
        break;
      case Op::Add: {
        cnt.adds += static_cast<long>(n.args.size()) - 1;
        // g++ adds the terms in the written order (no reassociation of
        // doubles), so the order is the sum's chain of dependent operations:
        // the earliest ready first, the latest last, each addition one step
        // after the later of its two operands (leg3's inverse dynamics: 63 ->
        // 54 cycles). Ties keep the canonical order, so the text is
        // deterministic.
        std::vector<std::size_t> order(n.args.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        const auto term = [&](std::size_t i) -> const Rendered& { return operand(n.args[i], as_vector); };
        std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
          if (term(x).ready != term(y).ready) return term(x).ready < term(y).ready;
          return !term(x).negative && term(y).negative;
        });
        // A leading minus is an operation of its own (one step): start with
        // the earliest positive term instead, unless that makes the chain
        // longer.
        const auto chain_ready = [&](const std::vector<std::size_t>& o) {
          int t = term(o[0]).ready + (term(o[0]).negative ? 1 : 0);
          for (std::size_t i = 1; i < o.size(); ++i) t = std::max(t, term(o[i]).ready) + 1;
          return t;
        };
        const auto positive = std::find_if(order.begin(), order.end(), [&](std::size_t i) { return !term(i).negative; });
        // all terms negative: the magnitude a + b, which the sum's user subtracts
        const bool all_negative = positive == order.end();
        if (!all_negative && positive != order.begin()) {
          std::vector<std::size_t> rotated = order;
          const auto p = rotated.begin() + (positive - order.begin());
          std::rotate(rotated.begin(), p, p + 1);
          if (chain_ready(rotated) <= chain_ready(order)) order = std::move(rotated);
        }
        std::string s;
        for (std::size_t k = 0; k < order.size(); ++k) {
          const Rendered& c = term(order[k]);
          const std::string t = c.precedence >= 2 ? c.text : "(" + c.text + ")";
          if (all_negative) {
            s += (k ? " + " : "") + t;
          } else if (k == 0) {
            s = (c.negative ? "-" : "") + t;
          } else {
            s += (c.negative ? " - " : " + ") + t;
          }
        }
        r.text = s;
        r.precedence = 1;
        r.negative = all_negative;
        r.ready = chain_ready(order) - (all_negative ? 1 : 0);
        break;
      }
      case Op::Mul: {
        // Factors, like a sum's terms (see Add), the earliest ready first;
        // a vector's factors: the doubles first, multiplied as doubles, then
        // the vectors.
        const auto by_ready = [](std::vector<Factor>& f) {
          std::stable_sort(f.begin(), f.end(), [](const Factor& x, const Factor& y) { return x.ready < y.ready; });
        };
        double coef = 1;
        std::vector<Factor> num, den, vector_factors;
        for (int a : n.args) {
          const Node& c = node(a);
          const Rendered& cr = operand(a, as_vector);
          if (c.op == Op::Constant) {
            coef *= c.value;
          } else if (c.op == Op::Pow && c.value < 0 && !lane_of_vector(a, as_vector)) {
            const Rendered& base = operand(c.args[0], as_vector);
            const double p = -c.value;
            if (is_integer(p)) {
              for (int k = 0; k < static_cast<int>(p); ++k) den.push_back({base.ready, atom_of(base)});
            } else if (p == 0.5) {
              den.push_back({base.ready + kSqrtSteps, "std::sqrt(" + signed_text(base) + ")"});
              cnt.sqrts += 1;
            } else {
              den.push_back({base.ready + kCallSteps, "std::pow(" + signed_text(base) + ", " + format_double(p) + ")"});
              cnt.other += 1;
            }
          } else {
            if (cr.negative) coef = -coef;
            const bool vector_factor = reads_vector(a, as_vector);
            if (!cr.factors.empty()) {  // an unnamed product: its factors join this one's
              for (const Factor& f : cr.factors) (f.vector ? vector_factors : num).push_back(f);
              cnt.muls -= static_cast<long>(cr.factors.size()) - 1;  // counted again below
            } else {
              (vector_factor ? vector_factors : num)
                  .push_back({cr.ready, cr.precedence >= 2 ? cr.text : "(" + cr.text + ")", vector_factor});
            }
          }
        }
        by_ready(num);
        by_ready(vector_factors);
        by_ready(den);
        if (std::fabs(coef) != 1) num.insert(num.begin(), Factor{0, format_double(std::fabs(coef))});
        num.insert(num.end(), vector_factors.begin(), vector_factors.end());
        if (num.empty()) num.push_back({0, "1.0"});
        if (den.empty() && num.size() > 1) r.factors = num;
        const auto chain = [](const std::vector<Factor>& f) {
          std::string text;
          int ready = 0;
          for (std::size_t i = 0; i < f.size(); ++i) {
            text += (i ? " * " : "") + f[i].text;
            ready = i ? std::max(ready, f[i].ready) + 1 : f[i].ready;
          }
          return Factor{ready, text};
        };
        Factor product = chain(num);
        cnt.muls += static_cast<long>(num.size()) - 1;
        if (!den.empty()) {
          const Factor d = chain(den);
          cnt.divs += 1;
          cnt.muls += static_cast<long>(den.size()) - 1;
          product.text += " / " + (den.size() > 1 ? "(" + d.text + ")" : d.text);
          product.ready = std::max(product.ready, d.ready) + kDivideSteps;
        }
        r.text = product.text;
        r.ready = product.ready;
        r.negative = coef < 0;
        r.precedence = 2;
        break;
      }
      case Op::Pow: {
        const Rendered& base = operand(n.args[0], as_vector);
        const double p = n.value;
        if (is_integer(p) && p > 0) {
          std::string s = atom_of(base);
          for (int k = 1; k < static_cast<int>(p); ++k) s += " * " + atom_of(base);
          cnt.muls += static_cast<long>(p) - 1;
          r.text = s;
          r.precedence = p > 1 ? 2 : 3;
          r.ready = base.ready + static_cast<int>(p) - 1;
          if (p > 1) r.factors.assign(static_cast<std::size_t>(p), Factor{base.ready, atom_of(base), reads_vector(n.args[0], as_vector)});
        } else if (p == 0.5) {
          r.text = "std::sqrt(" + signed_text(base) + ")";
          cnt.sqrts += 1;
          r.ready = base.ready + kSqrtSteps;
        } else if (is_integer(p)) {
          std::string d = atom_of(base);
          for (int k = 1; k < static_cast<int>(-p); ++k) d += " * " + atom_of(base);
          cnt.divs += 1;
          cnt.muls += static_cast<long>(-p) - 1;
          r.text = "1.0 / " + (-p > 1 ? "(" + d + ")" : d);
          r.precedence = 2;
          r.ready = base.ready + static_cast<int>(-p) - 1 + kDivideSteps;
        } else if (p == -0.5) {
          r.text = "1.0 / std::sqrt(" + signed_text(base) + ")";
          cnt.divs += 1;
          cnt.sqrts += 1;
          r.precedence = 2;
          r.ready = base.ready + kSqrtSteps + kDivideSteps;
        } else {
          r.text = "std::pow(" + signed_text(base) + ", " + format_double(p) + ")";
          cnt.other += 1;
          r.ready = base.ready + kCallSteps;
        }
        break;
      }
      case Op::Call:
        r.text = "std::" + n.text + "(" + signed_text(operand(n.args[0], as_vector)) + ")";
        r.ready = operand(n.args[0], as_vector).ready + kCallSteps;
        if (n.text == "sin" || n.text == "cos") {
          cnt.trig += 1;
        } else {
          cnt.other += 1;
        }
        break;
    }
    const bool composite = n.op != Op::Constant && n.op != Op::Input;
    // a named temporary is ready when its expression is, and one step later
    // if it negates it (signed_text's leading minus)
    const int ready = r.ready + (r.negative ? 1 : 0);
    if (as_vector && composite && (uses[id] >= 2 || r.text.size() > 110 || extracted.count(id))) {
      r = vector_statement(signed_text(r), std::move(r.reads));
      r.ready = ready;
    } else if (composite && (uses[id] >= 2 || r.text.size() > 110)) {
      Statement st;
      st.decl = ctx.temp_decl;
      std::string name;
      if (const Program::Label* l = label(id); l != nullptr && ctx.pool != nullptr) {
        name = l->name;
        for (int k = 2; temp_names.count(name); ++k) name = l->name + "_" + std::to_string(k);
        temp_names.insert(name);
        st.group = l->group;
      } else {
        st.number = temp_count++;
        st.node = id;
        name = '\x01' + std::to_string(st.number);
      }
      st.text = name + " = " + signed_text(r) + ";";
      statements.push_back(std::move(st));
      dependencies.push_back({std::move(r.reads), true});
      r = atom(name, false, {static_cast<int>(statements.size()) - 1}, ready);
    }
    done.emplace(id, r);
  };
  for (const auto& o : outputs) visit(canonical(o.second));
  // A group of outputs (EmitContext::lane_groups_from) that is one vector
  // value, lane r in output r (an unused lane repeating lane 0): written by
  // one store; any other group, output by output.
  const auto vector_group = [&](std::size_t i) {
    if (lp == nullptr || ctx.lane_groups_from < 0 || i < static_cast<std::size_t>(ctx.lane_groups_from) ||
        (i - static_cast<std::size_t>(ctx.lane_groups_from)) % static_cast<std::size_t>(lp->width) != 0 ||
        i + static_cast<std::size_t>(lp->width) > outputs.size())
      return false;
    const int c = canonical(outputs[i].second);
    if (!vector_value(c)) return false;
    for (int r = 0; r < lp->width; ++r) {
      const int a = outputs[i + static_cast<std::size_t>(r)].second;
      if (canonical(a) != c || lp->lane[static_cast<std::size_t>(a)] != (r < lp->lanes ? r : 0)) return false;
    }
    return true;
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (vector_group(i)) {
      const Rendered& v = done.at(canonical(outputs[i].second));
      const std::string& target = outputs[i].first;  // "lanes[8]": the group's first double
      const auto open = target.find('[');
      std::string line = "tripodyn_store_lanes(" + target.substr(0, open) + " + " +
                         target.substr(open + 1, target.size() - open - 2) + ", " + signed_text(v) + ");";
      if (ctx.output_comments && i + static_cast<std::size_t>(lp->lanes) <= ctx.output_comments->size()) {
        std::vector<std::string> entries(ctx.output_comments->begin() + static_cast<std::ptrdiff_t>(i),
                                         ctx.output_comments->begin() + static_cast<std::ptrdiff_t>(i) + lp->lanes);
        line += "  // " + fmt::format("{}", fmt::join(entries, ", "));
      }
      statements.push_back({std::move(line), "", -1, ""});
      dependencies.push_back({v.reads, false});
      i += static_cast<std::size_t>(lp->width) - 1;
      continue;
    }
    const Rendered& value = operand(outputs[i].second, false);
    const int c = canonical(outputs[i].second);
    const bool is_double = node(c).op == Op::Constant || hoisted(c);
    std::string line = outputs[i].first + " = " +
                       (is_double && !ctx.from_double.empty() ? ctx.from_double + "(" + signed_text(value) + ")" : signed_text(value)) + ";";
    if (ctx.output_comments && i < ctx.output_comments->size() && !(*ctx.output_comments)[i].empty())
      line += "  // " + (*ctx.output_comments)[i];
    statements.push_back({std::move(line), "", -1, ""});
    dependencies.push_back({value.reads, false});
  }

  // 3. written in an order that keeps few values alive, the temporaries renamed
  std::vector<std::string> final_names(static_cast<std::size_t>(temp_count)), vector_names(static_cast<std::size_t>(vector_count));
  int renamed = 0, vectors_renamed = 0;
  const auto rename = [&](const std::string& text) {
    std::string result;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] != '\x01' && text[i] != '\x02') {
        result += text[i];
        continue;
      }
      std::size_t end = i + 1;
      while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
      result += (text[i] == '\x01' ? final_names : vector_names).at(std::stoul(text.substr(i + 1, end - i - 1)));
      i = end - 1;
    }
    return result;
  };
  out.vector_statements = vector_count;
  for (int k : register_pressure_order(dependencies)) {
    const Statement& st = statements[static_cast<std::size_t>(k)];
    if (st.number >= 0 && st.decl == vector_decl && lp != nullptr) {
      vector_names[static_cast<std::size_t>(st.number)] = "v" + std::to_string(vectors_renamed++);
    } else if (st.number >= 0) {
      std::string& final_name = final_names[static_cast<std::size_t>(st.number)];
      if (ctx.terms_named) {  // what the term is, as the pool names its entries
        const std::string base = ctx.temp_prefix + ConstantPool::term_name(*this, st.node);
        final_name = base;
        for (int k = 2; temp_names.count(final_name); ++k) final_name = fmt::format("{}_{}", base, k);
        temp_names.insert(final_name);
      } else {
        final_name = ctx.temp_prefix + std::to_string(renamed++);
      }
    }
    if (ctx.group_comments && !st.group.empty() && st.group != group) {
      group = st.group;
      if (auto c = ctx.group_comments->find(group); c != ctx.group_comments->end()) out.lines.push_back("// " + c->second);
    }
    out.lines.push_back(st.decl + rename(st.text));
  }
  return out;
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
