// Straight-line program of named intermediates (see program.hpp).

#include "tripodyn/gen/program.hpp"

#include <fmt/format.h>

#include <set>
#include <stdexcept>

namespace tripodyn::gen {

using GiNaC::ex;

namespace {
bool trivial(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::constant>(e)) return true;
  if (GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2) {
    return (GiNaC::is_a<GiNaC::numeric>(e.op(0)) && GiNaC::is_a<GiNaC::symbol>(e.op(1))) ||
           (GiNaC::is_a<GiNaC::numeric>(e.op(1)) && GiNaC::is_a<GiNaC::symbol>(e.op(0)));
  }
  return false;
}

void collect_symbols(const ex& e, std::vector<GiNaC::symbol>& out) {
  std::set<ex, GiNaC::ex_is_less> seen;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it) && seen.insert(*it).second) out.push_back(GiNaC::ex_to<GiNaC::symbol>(*it));
}
}  // namespace

ex Program::define(const ex& e, Label label) {
  if (trivial(e)) return e;
  GiNaC::symbol t(fmt::format("t{}", defs_.size()));
  index_[t] = defs_.size();
  defs_.push_back({t, e, std::move(label)});
  return t;
}

long Program::index_of(const GiNaC::symbol& s) const {
  auto it = index_.find(s);
  return it == index_.end() ? -1 : static_cast<long>(it->second);
}

const Program::Label& Program::label_of(const GiNaC::symbol& s) const {
  static const Label none;
  auto it = index_.find(s);
  return it == index_.end() ? none : defs_[it->second].label;
}

const ex* Program::definition_of(const GiNaC::symbol& s) const {
  auto it = index_.find(s);
  return it == index_.end() ? nullptr : &defs_[it->second].value;
}

bool Program::is_temporary(const ex& e) const { return index_.count(e) != 0; }

ex Program::derivative(const ex& e, const std::string& wrt_key, const GiNaC::exmap& input_rates) {
  auto& cache = derivative_cache_[wrt_key];
  std::vector<GiNaC::symbol> syms;
  collect_symbols(e, syms);
  ex result = 0;
  for (const auto& s : syms) {
    ex rate;
    if (auto r = input_rates.find(s); r != input_rates.end()) {
      rate = r->second;
    } else if (const ex* def = definition_of(s)) {
      auto c = cache.find(s);
      if (c == cache.end()) {
        const ex value = *def;  // copy: define() below may reallocate the definitions
        const ex d = derivative(value, wrt_key, input_rates);
        c = cache.emplace(s, define(d)).first;
      }
      rate = c->second;
    } else {
      continue;  // an input that does not change
    }
    if (rate.is_zero()) continue;
    result += e.diff(s) * rate;
  }
  return result;
}

ex Program::inline_all(const ex& e) const {
  GiNaC::exmap m;
  std::vector<GiNaC::symbol> syms;
  collect_symbols(e, syms);
  for (const auto& s : syms) {
    if (const ex* def = definition_of(s)) {
      auto c = inline_cache_.find(s);
      if (c == inline_cache_.end()) c = inline_cache_.emplace(s, inline_all(*def)).first;
      m[s] = c->second;
    }
  }
  return m.empty() ? e : e.subs(m, GiNaC::subs_options::no_pattern);
}

double Program::evaluate(const ex& e, const GiNaC::exmap& input_values) const {
  GiNaC::exmap values = input_values;
  std::vector<GiNaC::symbol> pending;
  collect_symbols(e, pending);
  // Evaluate the temporaries `e` needs, deepest first.
  std::vector<GiNaC::symbol> order;
  std::set<ex, GiNaC::ex_is_less> visited;
  std::vector<std::pair<GiNaC::symbol, bool>> stack;
  for (const auto& s : pending) stack.push_back({s, false});
  while (!stack.empty()) {
    auto [s, expanded] = stack.back();
    stack.pop_back();
    const ex* def = definition_of(s);
    if (!def) continue;
    if (expanded) {
      order.push_back(s);
      continue;
    }
    if (!visited.insert(s).second) continue;
    stack.push_back({s, true});
    std::vector<GiNaC::symbol> deps;
    collect_symbols(*def, deps);
    for (const auto& d : deps)
      if (definition_of(d) && !visited.count(d)) stack.push_back({d, false});
  }
  for (const auto& s : order) values[s] = GiNaC::evalf(definition_of(s)->subs(values, GiNaC::subs_options::no_pattern));
  const ex v = GiNaC::evalf(e.subs(values, GiNaC::subs_options::no_pattern));
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::runtime_error("evaluate: expression has free symbols left");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace tripodyn::gen
