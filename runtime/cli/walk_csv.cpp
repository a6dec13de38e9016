// The tables of `tripodyn walk` (walk_csv.hpp).

#include "walk_csv.hpp"

#include <fmt/format.h>

#include <iterator>

namespace tripodyn::cli {

namespace {

void add_names(std::string& h, const std::vector<std::string>& names, std::string_view prefix) {
  for (const auto& n : names) fmt::format_to(std::back_inserter(h), ",{}{}", prefix, n);
}

void add_vector_names(std::string& h, const std::vector<std::string>& contacts, std::string_view prefix) {
  for (const auto& n : contacts)
    for (const char* axis : {"x", "y", "z"}) fmt::format_to(std::back_inserter(h), ",{}{}_{}", prefix, n, axis);
}

void add_numbers(std::string& line, const double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) fmt::format_to(std::back_inserter(line), ",{}", v[i]);
}

}  // namespace

std::string walk_header(const WalkColumns& c) {
  std::string h = "t,step,mode";
  add_names(h, c.coordinates, "");
  add_names(h, c.coordinates, "qd_");
  add_names(h, c.coordinates, "qdd_");
  add_names(h, c.coordinates, "tau_");
  add_vector_names(h, c.contacts, "F_");
  return h + "\n";
}

void append_walk_row(std::string& line, const WalkColumns& c, const WalkRow& r) {
  const std::size_t nq = c.coordinates.size();
  fmt::format_to(std::back_inserter(line), "{},{},{}", r.t, r.step, r.mode);
  add_numbers(line, r.q, nq);
  add_numbers(line, r.qd, nq);
  add_numbers(line, r.qdd, nq);
  add_numbers(line, r.tau, nq);
  add_numbers(line, r.force, 3 * c.contacts.size());
  line += '\n';
}

std::string walk_events_header(const WalkColumns& c) {
  std::string h = "step,t,kind,foot,before,after,kinetic_before,kinetic_after,table_3_8_row";
  add_names(h, c.coordinates, "");
  add_names(h, c.coordinates, "qd_before_");
  add_names(h, c.coordinates, "qd_after_");
  add_vector_names(h, c.contacts, "Lambda_");
  return h + "\n";
}

void append_walk_event_row(std::string& line, const WalkColumns& c, const WalkEventRow& r) {
  const std::size_t nq = c.coordinates.size();
  fmt::format_to(std::back_inserter(line), "{},{},{},{},{},{},{},{},{}", r.step, r.t, r.kind, r.foot, r.before, r.after,
                 r.kinetic_before, r.kinetic_after, r.table_3_8_row);
  add_numbers(line, r.q, nq);
  add_numbers(line, r.qd_before, nq);
  add_numbers(line, r.qd_after, nq);
  add_numbers(line, r.impulse, 3 * c.contacts.size());
  line += '\n';
}

std::string mode_name(const WalkColumns& c, const std::vector<int>& feet) {
  std::string s;
  for (int k : feet) {
    if (!s.empty()) s += '+';
    s += c.contacts[static_cast<std::size_t>(k)];
  }
  return s;
}

}  // namespace tripodyn::cli
