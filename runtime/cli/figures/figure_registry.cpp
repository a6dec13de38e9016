#include "figures/figure_registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <tuple>

namespace tripodyn::cli::figures {

namespace {

// A function-local static: registrars in other files may run first.
std::vector<std::unique_ptr<Figure>>& storage() {
  static std::vector<std::unique_ptr<Figure>> all;
  return all;
}

/// "4.10b" -> (4, 10, "b"): thesis order, not string order.
std::tuple<long, long, std::string> sort_key(const std::string& id) {
  char* end = nullptr;
  const long chapter = std::strtol(id.c_str(), &end, 10);
  long number = 0;
  if (*end == '.') number = std::strtol(end + 1, &end, 10);
  return {chapter, number, std::string(end)};
}

}  // namespace

std::string FigureContext::path(std::string_view name) const { return out_dir + "/" + std::string(name); }

void add_portrait_motion(FigureOutput& o, const std::string& model) {
  const std::string tail = "_trajectories.csv";
  for (const auto& f : o.files)
    if (f.size() > tail.size() && f.compare(f.size() - tail.size(), tail.size(), tail) == 0) o.motions.emplace_back(model, f);
}

bool register_figure(Figure f) {
  for (const auto& g : storage())
    if (g->id == f.id) throw std::logic_error("figure " + f.id + " registered twice");
  storage().push_back(std::make_unique<Figure>(std::move(f)));
  return true;
}

std::vector<const Figure*> registered_figures() {
  std::vector<const Figure*> v;
  for (const auto& f : storage()) v.push_back(f.get());
  std::stable_sort(v.begin(), v.end(),
                   [](const Figure* a, const Figure* b) { return sort_key(a->id) < sort_key(b->id); });
  return v;
}

}  // namespace tripodyn::cli::figures
