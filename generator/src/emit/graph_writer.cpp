// The writer that turns an expression graph into straight-line C++
// (ExpressionGraph::emit, see expression_graph.hpp): uses counted, nodes
// rendered in post order, shared or long ones named, the statements written
// in an order that keeps few values alive.

#include "tripodyn/gen/expression_graph.hpp"

#include "tripodyn/gen/lane_plan.hpp"
#include "tripodyn/gen/register_schedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace tripodyn::gen {

namespace {
// When an operation's result is ready, in steps of one addition or
// multiplication (about 3 cycles each on current x86-64 cores): what the
// emitter orders a sum's terms and a product's factors by.
constexpr int kDivideSteps = 4, kSqrtSteps = 6, kCallSteps = 10;

bool is_integer(double v) { return std::floor(v) == v && std::fabs(v) < 64; }
}  // namespace

class ExpressionGraph::Writer {
 public:
  using Outputs = std::vector<std::pair<std::string, int>>;
  Writer(const ExpressionGraph& g, const Outputs& outputs, const EmitContext& ctx)
      : g_(g), outputs_(outputs), ctx_(ctx),
        lp_(ctx.lanes != nullptr && ctx.lanes->lanes > 0 && ctx.pool != nullptr ? ctx.lanes : nullptr),
        vector_decl_(lp_ == nullptr ? "" : "const " + (ctx.vector_type.empty() ? lp_->type : ctx.vector_type) + " ") {}

  Emitted run() {
    count_uses();
    for (const auto& o : outputs_) visit(canonical(o.second));
    write_outputs();
    write_in_order();
    return std::move(out_);
  }

 private:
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
    int ready = 0;  // when the value is ready, in operations after the inputs (see render_sum)
    // A product written as f1 * f2 * ... (no division): its factors. Inside
    // another product its text is not parenthesised, so C++ multiplies its
    // factors in the outer product's chain: they are sorted there with it.
    std::vector<Factor> factors;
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

  const ExpressionGraph& g_;
  const Outputs& outputs_;
  const EmitContext& ctx_;
  // Legs in lanes (lane_plan.hpp): a packed node that computes is a vector
  // value; a packed input or constant is gathered into a vector where a
  // vector reads it, and read as itself by a double.
  const LanePlan* lp_;
  const std::string vector_decl_;
  Emitted out_;
  std::unordered_map<int, int> uses_;
  std::set<int> extracted_;  // vector values that a double or an output reads a lane of
  std::vector<Statement> statements_;
  std::vector<ScheduledStatement> dependencies_;
  std::unordered_map<int, Rendered> done_;
  int temp_count_ = 0, vector_count_ = 0;
  std::unordered_map<int, Rendered> gathers_, lanes_read_;  // vectors of packed inputs; one lane of a vector value
  std::set<std::string> temp_names_;
  std::string group_;  // of the last labelled temporary

  // per-call code: a parameter-only term is an atom, a name from the pool
  bool hoisted(int id) const { return ctx_.pool != nullptr && g_.parameter_only(id); }
  bool gathered(int id) const {
    return lp_ != nullptr && lp_->is_vector(id) && (g_.parameter_only(id) || g_.node(id).op == Op::Input);
  }
  bool vector_value(int id) const { return lp_ != nullptr && lp_->is_vector(id) && !gathered(id); }
  // the node a reader walks to: a packed value's leg-0 node holds every lane
  int canonical(int id) const {
    if (lp_ == nullptr || g_.parameter_only(id) || g_.node(id).op == Op::Input) return id;
    const int r = lp_->pack_of(id);
    return r >= 0 ? r : id;
  }
  // whether the node being rendered (a vector value when as_vector) reads operand a as a vector
  bool reads_vector(int a, bool as_vector) const { return as_vector && (gathered(a) || vector_value(canonical(a))); }
  // a double reads one lane of a vector value: never through the Pow inside a product
  bool lane_of_vector(int a, bool as_vector) const { return !as_vector && vector_value(canonical(a)); }

  // A name or a constant: an atom.
  static Rendered atom(std::string text, bool negative, std::vector<int> reads = {}, int ready = 0) {
    Rendered r;
    r.text = std::move(text);
    r.negative = negative;
    r.reads = std::move(reads);
    r.ready = ready;
    return r;
  }
  static std::string atom_of(const Rendered& r) {
    if (!r.negative && r.precedence == 3) return r.text;
    return fmt::format("({}{})", r.negative ? "-" : "", r.text);
  }
  static std::string signed_text(const Rendered& r) { return (r.negative ? "-" : "") + r.text; }

  void count_uses();
  Rendered vector_statement(const std::string& text, std::vector<int> reads);
  void gather(int id);
  const Rendered& operand(int a, bool as_vector);
  void visit(int id);
  Rendered hoisted_term(int id) const;
  static void render_leaf(const Node& n, Rendered& r);
  void render_sum(const Node& n, bool as_vector, Rendered& r);
  void render_product(const Node& n, bool as_vector, Rendered& r);
  void render_power(const Node& n, bool as_vector, Rendered& r);
  void render_call(const Node& n, bool as_vector, Rendered& r);
  Rendered named_if_shared(int id, Rendered r, bool as_vector);
  bool vector_group(std::size_t i) const;
  void write_vector_group(std::size_t i);
  void write_output(std::size_t i);
  void write_outputs();
  std::string rename(const std::string& text, const std::vector<std::string>& final_names,
                     const std::vector<std::string>& vector_names) const;
  void write_in_order();
};

// 1. uses of every node reachable from the outputs (a squared base counts twice)
void ExpressionGraph::Writer::count_uses() {
  std::vector<int> stack;
  for (const auto& o : outputs_) {
    const int c = canonical(o.second);
    if (vector_value(c)) extracted_.insert(c);
    if (uses_[c]++ == 0) stack.push_back(c);
  }
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (hoisted(id)) continue;
    const Node& n = g_.node(id);
    const int weight = (n.op == Op::Pow && is_integer(n.value) && std::fabs(n.value) >= 2) ? 2 : 1;
    for (int a : n.args) {
      const int c = canonical(a);
      if (!vector_value(id) && vector_value(c)) extracted_.insert(c);
      if ((uses_[c] += weight) == weight) stack.push_back(c);
    }
  }
}

// A named vector statement: '\x02' and its number stand for the name until the renaming.
ExpressionGraph::Writer::Rendered ExpressionGraph::Writer::vector_statement(const std::string& text, std::vector<int> reads) {
  Statement st;
  st.number = vector_count_++;
  st.decl = vector_decl_;
  const std::string name = '\x02' + std::to_string(st.number);
  st.text = name + " = " + text + ";";
  statements_.push_back(std::move(st));
  dependencies_.push_back({std::move(reads), true});
  return atom(name, false, {static_cast<int>(statements_.size()) - 1});
}

void ExpressionGraph::Writer::gather(int id) {
  if (gathers_.count(id)) return;
  std::vector<std::string> lanes;
  const auto& members = lp_->members[static_cast<std::size_t>(id)];
  for (int l = 0; l < lp_->width; ++l) {
    const int m = members[static_cast<std::size_t>(l < lp_->lanes ? l : 0)];  // an unused lane repeats lane 0
    lanes.push_back(g_.parameter_only(m) ? ctx_.pool->reference(g_, m) : g_.node(m).text);
  }
  Rendered v = vector_statement("{" + fmt::format("{}", fmt::join(lanes, ", ")) + "}", {});
  v.ready = 1;  // the lanes' insertions
  gathers_.emplace(id, std::move(v));
}

// How the node being rendered (a vector value or a double) reads operand a.
const ExpressionGraph::Writer::Rendered& ExpressionGraph::Writer::operand(int a, bool as_vector) {
  if (as_vector && gathered(a)) return gathers_.at(a);
  const int c = canonical(a);
  if (!as_vector && vector_value(c)) {
    auto it = lanes_read_.find(a);
    if (it == lanes_read_.end()) {
      const Rendered& v = done_.at(c);
      if (v.precedence != 3 || v.negative) throw std::logic_error("emit: a lane of an unnamed vector");
      it = lanes_read_.emplace(a, atom(fmt::format("{}[{}]", v.text, lp_->lane[static_cast<std::size_t>(a)]), false, v.reads, v.ready + 1))
               .first;
    }
    return it->second;
  }
  return done_.at(c);
}

// 2. post-order emission in canonical order
void ExpressionGraph::Writer::visit(int id) {
  if (done_.count(id)) return;
  if (hoisted(id)) {
    done_.emplace(id, hoisted_term(id));
    return;
  }
  const Node& n = g_.node(id);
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
    case Op::Input: render_leaf(n, r); break;
    case Op::Add: render_sum(n, as_vector, r); break;
    case Op::Mul: render_product(n, as_vector, r); break;
    case Op::Pow: render_power(n, as_vector, r); break;
    case Op::Call: render_call(n, as_vector, r); break;
  }
  done_.emplace(id, named_if_shared(id, std::move(r), as_vector));
}

// A parameter-only term of per-call code: its name in the pool; -c is the
// negation of c's constant, not a constant of its own.
ExpressionGraph::Writer::Rendered ExpressionGraph::Writer::hoisted_term(int id) const {
  const auto [number, mag] = g_.split(id);
  if (number == -1.0 && mag >= 0 && g_.parameter_only(mag)) return atom(ctx_.pool->reference(g_, mag), true);
  return atom(ctx_.pool->reference(g_, id), false);
}

void ExpressionGraph::Writer::render_leaf(const Node& n, Rendered& r) {
  if (n.op == Op::Constant) {
    r.text = format_double(std::fabs(n.value));
    r.negative = n.value < 0;
  } else if (n.input == InputKind::BakedLiteral) {
    r.text = n.text[0] == '-' ? n.text.substr(1) : n.text;
    r.negative = n.text[0] == '-';
  } else {
    r.text = n.input == InputKind::State            ? n.text
             : n.input == InputKind::RuntimeParameter ? "p." + n.text
                                                      : "baked::" + n.text;
  }
}

void ExpressionGraph::Writer::render_sum(const Node& n, bool as_vector, Rendered& r) {
  out_.count.adds += static_cast<long>(n.args.size()) - 1;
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
}

void ExpressionGraph::Writer::render_product(const Node& n, bool as_vector, Rendered& r) {
  // Factors, like a sum's terms (see render_sum), the earliest ready first;
  // a vector's factors: the doubles first, multiplied as doubles, then
  // the vectors.
  const auto by_ready = [](std::vector<Factor>& f) {
    std::stable_sort(f.begin(), f.end(), [](const Factor& x, const Factor& y) { return x.ready < y.ready; });
  };
  OperationCount& cnt = out_.count;
  double coef = 1;
  std::vector<Factor> num, den, vector_factors;
  for (int a : n.args) {
    const Node& c = g_.node(a);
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
}

void ExpressionGraph::Writer::render_power(const Node& n, bool as_vector, Rendered& r) {
  OperationCount& cnt = out_.count;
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
}

void ExpressionGraph::Writer::render_call(const Node& n, bool as_vector, Rendered& r) {
  r.text = "std::" + n.text + "(" + signed_text(operand(n.args[0], as_vector)) + ")";
  r.ready = operand(n.args[0], as_vector).ready + kCallSteps;
  if (n.text == "sin" || n.text == "cos") {
    out_.count.trig += 1;
  } else {
    out_.count.other += 1;
  }
}

// A computed value read twice or more, or too long to inline (or a vector
// whose lanes are read), becomes a named temporary; the reader then sees its name.
ExpressionGraph::Writer::Rendered ExpressionGraph::Writer::named_if_shared(int id, Rendered r, bool as_vector) {
  const Node& n = g_.node(id);
  const bool composite = n.op != Op::Constant && n.op != Op::Input;
  // a named temporary is ready when its expression is, and one step later
  // if it negates it (signed_text's leading minus)
  const int ready = r.ready + (r.negative ? 1 : 0);
  if (as_vector && composite && (uses_[id] >= 2 || r.text.size() > 110 || extracted_.count(id))) {
    r = vector_statement(signed_text(r), std::move(r.reads));
    r.ready = ready;
  } else if (composite && (uses_[id] >= 2 || r.text.size() > 110)) {
    Statement st;
    st.decl = ctx_.temp_decl;
    std::string name;
    if (const Program::Label* l = g_.label(id); l != nullptr && ctx_.pool != nullptr) {
      name = l->name;
      for (int k = 2; temp_names_.count(name); ++k) name = l->name + "_" + std::to_string(k);
      temp_names_.insert(name);
      st.group = l->group;
    } else {
      st.number = temp_count_++;
      st.node = id;
      name = '\x01' + std::to_string(st.number);
    }
    st.text = name + " = " + signed_text(r) + ";";
    statements_.push_back(std::move(st));
    dependencies_.push_back({std::move(r.reads), true});
    r = atom(name, false, {static_cast<int>(statements_.size()) - 1}, ready);
  }
  return r;
}

// A group of outputs (EmitContext::lane_groups_from) that is one vector
// value, lane r in output r (an unused lane repeating lane 0): written by
// one store; any other group, output by output.
bool ExpressionGraph::Writer::vector_group(std::size_t i) const {
  if (lp_ == nullptr || ctx_.lane_groups_from < 0 || i < static_cast<std::size_t>(ctx_.lane_groups_from) ||
      (i - static_cast<std::size_t>(ctx_.lane_groups_from)) % static_cast<std::size_t>(lp_->width) != 0 ||
      i + static_cast<std::size_t>(lp_->width) > outputs_.size())
    return false;
  const int c = canonical(outputs_[i].second);
  if (!vector_value(c)) return false;
  for (int r = 0; r < lp_->width; ++r) {
    const int a = outputs_[i + static_cast<std::size_t>(r)].second;
    if (canonical(a) != c || lp_->lane[static_cast<std::size_t>(a)] != (r < lp_->lanes ? r : 0)) return false;
  }
  return true;
}

void ExpressionGraph::Writer::write_vector_group(std::size_t i) {
  const Rendered& v = done_.at(canonical(outputs_[i].second));
  const std::string& target = outputs_[i].first;  // "lanes[8]": the group's first double
  const auto open = target.find('[');
  std::string line = "tripodyn_store_lanes(" + target.substr(0, open) + " + " +
                     target.substr(open + 1, target.size() - open - 2) + ", " + signed_text(v) + ");";
  if (ctx_.output_comments && i + static_cast<std::size_t>(lp_->lanes) <= ctx_.output_comments->size()) {
    std::vector<std::string> entries(ctx_.output_comments->begin() + static_cast<std::ptrdiff_t>(i),
                                     ctx_.output_comments->begin() + static_cast<std::ptrdiff_t>(i) + lp_->lanes);
    line += "  // " + fmt::format("{}", fmt::join(entries, ", "));
  }
  statements_.push_back({std::move(line), "", -1, ""});
  dependencies_.push_back({v.reads, false});
}

void ExpressionGraph::Writer::write_output(std::size_t i) {
  const Rendered& value = operand(outputs_[i].second, false);
  const int c = canonical(outputs_[i].second);
  const bool is_double = g_.node(c).op == Op::Constant || hoisted(c);
  std::string line = outputs_[i].first + " = " +
                     (is_double && !ctx_.from_double.empty() ? ctx_.from_double + "(" + signed_text(value) + ")" : signed_text(value)) + ";";
  if (ctx_.output_comments && i < ctx_.output_comments->size() && !(*ctx_.output_comments)[i].empty())
    line += "  // " + (*ctx_.output_comments)[i];
  statements_.push_back({std::move(line), "", -1, ""});
  dependencies_.push_back({value.reads, false});
}

void ExpressionGraph::Writer::write_outputs() {
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    if (vector_group(i)) {
      write_vector_group(i);
      i += static_cast<std::size_t>(lp_->width) - 1;
    } else {
      write_output(i);
    }
  }
}

// A statement's text with the placeholders of numbered temporaries ('\x01')
// and vectors ('\x02') replaced by their final names.
std::string ExpressionGraph::Writer::rename(const std::string& text, const std::vector<std::string>& final_names,
                                            const std::vector<std::string>& vector_names) const {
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
}

// 3. written in an order that keeps few values alive, the temporaries renamed
void ExpressionGraph::Writer::write_in_order() {
  std::vector<std::string> final_names(static_cast<std::size_t>(temp_count_)), vector_names(static_cast<std::size_t>(vector_count_));
  int renamed = 0, vectors_renamed = 0;
  out_.vector_statements = vector_count_;
  for (int k : register_pressure_order(dependencies_)) {
    const Statement& st = statements_[static_cast<std::size_t>(k)];
    if (st.number >= 0 && st.decl == vector_decl_ && lp_ != nullptr) {
      vector_names[static_cast<std::size_t>(st.number)] = "v" + std::to_string(vectors_renamed++);
    } else if (st.number >= 0) {
      std::string& final_name = final_names[static_cast<std::size_t>(st.number)];
      if (ctx_.terms_named) {  // what the term is, as the pool names its entries
        const std::string base = ctx_.temp_prefix + ConstantPool::term_name(g_, st.node);
        final_name = base;
        for (int n = 2; temp_names_.count(final_name); ++n) final_name = fmt::format("{}_{}", base, n);
        temp_names_.insert(final_name);
      } else {
        final_name = ctx_.temp_prefix + std::to_string(renamed++);
      }
    }
    if (ctx_.group_comments && !st.group.empty() && st.group != group_) {
      group_ = st.group;
      if (auto c = ctx_.group_comments->find(group_); c != ctx_.group_comments->end()) out_.lines.push_back("// " + c->second);
    }
    out_.lines.push_back(st.decl + rename(st.text, final_names, vector_names));
  }
}

ExpressionGraph::Emitted ExpressionGraph::emit(const std::vector<std::pair<std::string, int>>& outputs,
                                               const EmitContext& ctx) const {
  return Writer(*this, outputs, ctx).run();
}

}  // namespace tripodyn::gen
