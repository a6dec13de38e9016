// register_pressure_order (generator/include/tripodyn/gen/register_schedule.hpp):
// a valid order of the statements, deterministic, and fewer live values than
// the depth-first walk where the walk keeps many alive.

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "process_helpers.hpp"
#include "tripodyn/gen/register_schedule.hpp"

namespace test_register_schedule {

using tripodyn::gen::register_pressure_order;
using tripodyn::gen::ScheduledStatement;

namespace {
/// The most values alive at once when the statements are written in `order`
/// (a value is alive from its statement to its last reader).
int most_live(const std::vector<ScheduledStatement>& st, const std::vector<int>& order) {
  std::vector<int> readers(st.size(), 0);
  for (const auto& s : st)
    for (int j : s.operands) ++readers[static_cast<std::size_t>(j)];
  int live = 0, most = 0;
  for (int k : order) {
    const auto& s = st[static_cast<std::size_t>(k)];
    for (int j : s.operands)
      if (--readers[static_cast<std::size_t>(j)] == 0) --live;
    if (s.defines_value && readers[static_cast<std::size_t>(k)] > 0) ++live;
    most = std::max(most, live);
  }
  return most;
}

/// Every statement once, each after its operands.
bool valid(const std::vector<ScheduledStatement>& st, const std::vector<int>& order) {
  if (order.size() != st.size()) return false;
  std::vector<int> position(st.size(), -1);
  for (std::size_t p = 0; p < order.size(); ++p) {
    const int k = order[p];
    if (k < 0 || k >= static_cast<int>(st.size()) || position[static_cast<std::size_t>(k)] != -1) return false;
    position[static_cast<std::size_t>(k)] = static_cast<int>(p);
  }
  for (std::size_t k = 0; k < st.size(); ++k)
    for (int j : st[k].operands)
      if (position[static_cast<std::size_t>(j)] > position[k]) return false;
  return true;
}

std::vector<int> walk_order(std::size_t n) {
  std::vector<int> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = static_cast<int>(k);
  return order;
}
}  // namespace

TEST_CASE("outputs written at the end keep every value alive; the schedule keeps one", "[generator][schedule]") {
  // x_i = f(inputs) for i < n, then out_i = x_i: what the emitter's walk gave
  // when every output is stored after all the temporaries.
  const int n = 40;
  std::vector<ScheduledStatement> st;
  for (int i = 0; i < n; ++i) st.push_back({{}, true});
  for (int i = 0; i < n; ++i) st.push_back({{i}, false});
  const auto order = register_pressure_order(st);
  REQUIRE(valid(st, order));
  CHECK(most_live(st, walk_order(st.size())) == n);
  CHECK(most_live(st, order) == 1);
}

TEST_CASE("chains computed breadth-first are written one chain at a time", "[generator][schedule]") {
  // x_i = f(inputs), then y_i = g(x_i), then out_i = y_i, for i < n: each
  // level of the walk before the next. Written chain by chain, one value
  // lives at a time; the ties (the x_i) go in the walk's order.
  const int n = 12;
  std::vector<ScheduledStatement> st;
  for (int i = 0; i < n; ++i) st.push_back({{}, true});
  for (int i = 0; i < n; ++i) st.push_back({{i}, true});
  for (int i = 0; i < n; ++i) st.push_back({{n + i}, false});
  const auto order = register_pressure_order(st);
  REQUIRE(valid(st, order));
  std::vector<int> expected;
  for (int i = 0; i < n; ++i) expected.insert(expected.end(), {i, n + i, 2 * n + i});
  CHECK(order == expected);
  CHECK(most_live(st, walk_order(st.size())) == n);
  CHECK(most_live(st, order) == 1);
}

TEST_CASE("random straight-line programs: a valid, deterministic order, no worse than the walk", "[generator][schedule]") {
  std::mt19937 rng(20261220);
  int better = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 20 + static_cast<int>(rng() % 300);
    std::vector<ScheduledStatement> st(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const int reads = k == 0 ? 0 : static_cast<int>(rng() % 4);
      for (int r = 0; r < reads; ++r) {
        // mostly recent values, sometimes an old one, as in CSE'd dynamics
        const int back = rng() % 4 == 0 ? static_cast<int>(rng() % static_cast<unsigned>(k)) : static_cast<int>(rng() % std::min(k, 8));
        st[static_cast<std::size_t>(k)].operands.push_back(k - 1 - back);
      }
      st[static_cast<std::size_t>(k)].defines_value = rng() % 5 != 0;
    }
    const auto order = register_pressure_order(st);
    REQUIRE(valid(st, order));
    REQUIRE(order == register_pressure_order(st));
    const int walk = most_live(st, walk_order(st.size())), scheduled = most_live(st, order);
    CHECK(scheduled <= walk + 2);  // greedy, so not always the optimum, but never far off
    if (scheduled < walk) ++better;
  }
  CHECK(better > 100);
}

TEST_CASE("an operand after its user is a logic error", "[generator][schedule]") {
  std::vector<ScheduledStatement> st = {{{1}, true}, {{}, true}};
  CHECK_THROWS_AS(register_pressure_order(st), std::logic_error);
}

namespace {
/// The function bodies of a generated .cpp, by function name.
std::map<std::string, std::vector<std::string>> function_bodies(const std::string& file) {
  const std::regex opening(R"(^void \w+::(\w+)\(.*\) \{$)");
  std::map<std::string, std::vector<std::string>> bodies;
  std::vector<std::string>* body = nullptr;
  std::smatch m;
  for (const auto& line : tripodyn::test::lines_of(tripodyn::test::slurp(file))) {
    if (body == nullptr && std::regex_match(line, m, opening)) {
      body = &bodies[m[1].str()];
    } else if (body != nullptr && line == "}") {
      body = nullptr;
    } else if (body != nullptr) {
      body->push_back(line);
    }
  }
  return bodies;
}

/// A body's statements as register_pressure_order sees them, in their
/// written order: the definitions and the output assignments (comment lines
/// left out), each reading the temporaries its right-hand side names.
std::vector<ScheduledStatement> statements_of(const std::vector<std::string>& body) {
  const std::regex definition(R"(^\s*const double (\w+) = )"), name(R"(\b[A-Za-z_]\w*\b)");
  std::map<std::string, int> defined_by;
  std::vector<ScheduledStatement> statements;
  std::smatch m;
  for (const auto& line : body) {
    if (line.find('=') == std::string::npos) continue;
    ScheduledStatement st;
    const std::string rhs = line.substr(line.find('=') + 1);
    for (auto it = std::sregex_iterator(rhs.begin(), rhs.end(), name); it != std::sregex_iterator(); ++it)
      if (auto d = defined_by.find(it->str()); d != defined_by.end()) st.operands.push_back(d->second);
    std::sort(st.operands.begin(), st.operands.end());
    st.operands.erase(std::unique(st.operands.begin(), st.operands.end()), st.operands.end());
    st.defines_value = std::regex_search(line, m, definition);
    if (st.defines_value) defined_by[m[1].str()] = static_cast<int>(statements.size());
    statements.push_back(std::move(st));
  }
  return statements;
}

/// The most temporaries alive at once in a body, in its written order.
int most_live_temporaries(const std::vector<std::string>& body) {
  const auto statements = statements_of(body);
  return most_live(statements, walk_order(statements.size()));
}
}  // namespace

TEST_CASE("the committed generated code numbers its temporaries top to bottom and keeps few alive",
          "[generator][schedule]") {
  const std::regex numbered(R"(^\s*const double x(\d+) = )");
  for (const char* model : {"leg3", "tripod15", "tripod12", "semisimple", "pendulum2"}) {
    const auto bodies = function_bodies(std::string("generated/") + model + ".cpp");
    REQUIRE(bodies.count("mass_matrix") == 1);
    for (const auto& [function, body] : bodies) {
      INFO(model << "::" << function);
      int expected = 0;
      std::smatch m;
      for (const auto& line : body)
        if (std::regex_search(line, m, numbered)) CHECK(std::stoi(m[1].str()) == expected++);
    }
  }
  // Written in the walk's order with the outputs at the end, tripod15's
  // mass matrix kept 94 temporaries alive at once (and 424 of its 1 531
  // AVX2 instructions addressed the stack); the schedule keeps 42. (Its
  // expressions are in mass_matrix_lanes; mass_matrix_lower calls it and
  // copies out of the lanes, mass_matrix calls that and copies.)
  const auto tripod15 = function_bodies("generated/tripod15.cpp");
  CHECK(most_live_temporaries(tripod15.at("mass_matrix_lanes")) <= 48);
  CHECK(most_live_temporaries(tripod15.at("nonlinear_effects")) <= 60);
  CHECK(most_live_temporaries(tripod15.at("inverse_dynamics")) <= 70);
}

namespace {
/// When each value of a body is ready, in steps of one addition or
/// multiplication after the inputs (the emitter's model, expression_graph.cpp),
/// evaluating every sum and product left to right as written (g++ does not
/// reassociate doubles) or, with `best`, with each one's operands sorted by
/// readiness: the shortest chain for that sum or product.
class ReadyTimes {
 public:
  explicit ReadyTimes(bool best) : best_(best) {}
  /// The readiness of a statement's right-hand side; a definition records it.
  int statement(const std::string& line) {
    static const std::regex assignment(R"(^\s*(?:const double )?([\w.\[\]]+) = (.*);(\s*//.*)?$)");
    std::smatch m;
    if (!std::regex_match(line, m, assignment)) return -1;
    static const std::regex token(R"(\d+\.\d*(?:e[-+]?\d+)?|\d+(?:e[-+]?\d+)?|[A-Za-z_][\w.:]*(?:\[\d+\])?|[-+*/()])");
    const std::string rhs = m[2].str();
    tokens_.clear();
    for (auto it = std::sregex_iterator(rhs.begin(), rhs.end(), token); it != std::sregex_iterator(); ++it)
      tokens_.push_back(it->str());
    at_ = 0;
    const int ready = sum();
    ready_[m[1].str()] = ready;
    return ready;
  }

 private:
  struct Operand {
    int ready;
    bool negative;
  };
  /// A chain of operations, each one step after the later of its operands; a
  /// leading minus is a step of its own. The best order: the earliest ready
  /// first, or the earliest positive term first if that is no longer.
  int chain(std::vector<Operand> operands) const {
    const auto ready = [](const std::vector<Operand>& o) {
      int t = o.front().ready + (o.front().negative ? 1 : 0);
      for (std::size_t i = 1; i < o.size(); ++i) t = std::max(t, o[i].ready) + 1;
      return t;
    };
    if (!best_) return ready(operands);
    std::stable_sort(operands.begin(), operands.end(), [](const Operand& a, const Operand& b) { return a.ready < b.ready; });
    int shortest = ready(operands);
    const auto positive = std::find_if(operands.begin(), operands.end(), [](const Operand& o) { return !o.negative; });
    if (positive != operands.end()) {
      std::rotate(operands.begin(), positive, positive + 1);
      shortest = std::min(shortest, ready(operands));
    }
    return shortest;
  }
  std::string peek() const { return at_ < tokens_.size() ? tokens_[at_] : ""; }
  int sum() {
    const bool leading_minus = peek() == "-";
    if (leading_minus) ++at_;
    std::vector<Operand> terms{{product(), leading_minus}};
    while (peek() == "+" || peek() == "-") {
      const bool minus = tokens_.at(at_++) == "-";
      terms.push_back({product(), minus});
    }
    return chain(terms);
  }
  int product() {
    std::vector<Operand> factors{{unary(), false}};
    while (peek() == "*") {
      ++at_;
      factors.push_back({unary(), false});
    }
    return chain(factors);
  }
  int unary() {
    const std::string t = tokens_.at(at_++);
    if (t == "-") return unary() + 1;
    if (t == "(") {
      const int r = sum();
      REQUIRE(tokens_.at(at_++) == ")");
      return r;
    }
    const auto it = ready_.find(t);
    return it == ready_.end() ? 0 : it->second;  // an input or a constant
  }
  bool best_;
  std::vector<std::string> tokens_;
  std::size_t at_ = 0;
  std::map<std::string, int> ready_;
};
}  // namespace

TEST_CASE("sums and products are written in the order their operands become ready", "[generator][schedule]") {
  // Models without lanes, divisions or calls in their functions' bodies: the
  // readiness of every statement as written equals the best order's.
  for (const char* model : {"leg3", "tripod12", "pendulum2"}) {
    for (const auto& [function, body] : function_bodies(std::string("generated/") + model + ".cpp")) {
      if (function == "trig" || function == "constants") continue;
      INFO(model << "::" << function);
      ReadyTimes written(false), best(true);
      int statements = 0, longest = 0;
      for (const auto& line : body) {
        if (line.find('/') != std::string::npos && line.find("//") == std::string::npos) continue;
        const int w = written.statement(line), b = best.statement(line);
        if (w < 0) continue;
        ++statements;
        longest = std::max(longest, w);
        CHECK(w == b);
      }
      // contacts: dispatchers too; mass_matrix: a call of mass_matrix_lower and a copy
      // (and tripod15's mass_matrix_lower one of mass_matrix_lanes)
      if (function.find("contact") == std::string::npos && function != "mass_matrix") CHECK(statements > 0);
      if (std::string(model) == "leg3" && function == "inverse_dynamics") CHECK(longest <= 18);  // 21 before the order
    }
  }
}

}  // namespace test_register_schedule
