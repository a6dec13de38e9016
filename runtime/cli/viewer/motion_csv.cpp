// Reading a CLI trajectory CSV back: header names matched to the model's coordinates.

#include "viewer/motion_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <fstream>

#include "cli_common.hpp"
#include "tripodyn/viewer/page.hpp"

namespace tripodyn::cli {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells(1);
  for (char c : line) {
    if (c == ',') cells.emplace_back();
    else if (c != '\r') cells.back() += c;
  }
  for (auto& s : cells) {
    while (!s.empty() && s.front() == ' ') s.erase(s.begin());
    while (!s.empty() && s.back() == ' ') s.pop_back();
  }
  return cells;
}

void sort_by_time(Motion& m) {
  std::vector<std::size_t> order(m.t.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m.t[a] < m.t[b]; });
  Motion sorted;
  for (std::size_t i : order) {
    sorted.t.push_back(m.t[i]);
    sorted.q.push_back(m.q[i]);
    if (!m.forces.empty()) sorted.forces.push_back(m.forces[i]);
  }
  m.t = std::move(sorted.t);
  m.q = std::move(sorted.q);
  m.forces = std::move(sorted.forces);
}

}  // namespace

Motion read_motion_csv(const std::string& path, const Model& model, const Eigen::VectorXd& posture, int trajectory) {
  std::ifstream in(path);
  if (!in) throw UsageError(fmt::format("{}: cannot open the trajectory CSV", path));
  std::string line;
  if (!std::getline(in, line)) throw UsageError(fmt::format("{}:1: empty file, expected a CSV header", path));
  const std::vector<std::string> header = split(line);
  int t_col = -1, traj_col = -1;
  std::vector<int> coord_col(static_cast<std::size_t>(model.nq()), -1);
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == "t") t_col = static_cast<int>(c);
    if (header[c] == "trajectory") traj_col = static_cast<int>(c);
    const int k = model.find_coordinate(header[c]);
    if (k >= 0 && coord_col[static_cast<std::size_t>(k)] < 0) coord_col[static_cast<std::size_t>(k)] = static_cast<int>(c);
  }
  std::vector<int> force_col(3 * model.contacts().size(), -1);
  for (std::size_t c = 0; c < header.size(); ++c)
    for (std::size_t k = 0; k < force_col.size(); ++k)
      if (header[c] == fmt::format("F_{}_{}", model.contacts()[k / 3].name, "xyz"[k % 3])) force_col[k] = static_cast<int>(c);
  const bool has_forces = std::any_of(force_col.begin(), force_col.end(), [](int c) { return c >= 0; });
  if (t_col < 0) throw UsageError(fmt::format("{}:1: no column 't' in the header", path));
  Motion m;
  for (int k = 0; k < model.nq(); ++k)
    if (coord_col[static_cast<std::size_t>(k)] < 0) m.missing.push_back(model.coordinates()[static_cast<std::size_t>(k)].name);
  if (static_cast<int>(m.missing.size()) == model.nq())
    throw UsageError(fmt::format("{}:1: no column is a coordinate of model {} (expected some of {})", path,
                                 model.name(), join(model.coordinate_names())));
  for (int row = 2; std::getline(in, line); ++row) {
    const std::vector<std::string> cells = split(line);
    if (cells == std::vector<std::string>{""}) continue;  // gnuplot block separators
    const std::string where = fmt::format("{}:{}", path, row);
    if (cells.size() != header.size())
      throw UsageError(fmt::format("{}: {} cells for {} columns", where, cells.size(), header.size()));
    // a cell as the command line's numbers are read: "x.csv:3: column q1: 'nan' is NaN, expected a finite number"
    const auto at = [&](int c) {
      return parse_number(cells[static_cast<std::size_t>(c)], fmt::format("{}: column {}", where, header[static_cast<std::size_t>(c)]));
    };
    if (traj_col >= 0 && at(traj_col) != trajectory) continue;
    const double t = at(t_col);
    if (traj_col < 0 && !m.t.empty() && t < m.t.back())
      throw UsageError(fmt::format("{}: t = {} is before the previous row's {}", where, t, m.t.back()));
    Eigen::VectorXd q = posture;
    for (int k = 0; k < model.nq(); ++k)
      if (coord_col[static_cast<std::size_t>(k)] >= 0) q(k) = at(coord_col[static_cast<std::size_t>(k)]);
    if (has_forces) {
      std::vector<double> f(force_col.size(), 0.0);
      for (std::size_t k = 0; k < f.size(); ++k)
        if (force_col[k] >= 0 && !cells[static_cast<std::size_t>(force_col[k])].empty()) f[k] = at(force_col[k]);
      m.forces.push_back(std::move(f));
    }
    m.t.push_back(t);
    m.q.push_back(std::move(q));
  }
  if (traj_col >= 0) sort_by_time(m);  // a phase-portrait trajectory: its forward run, then its backward one
  if (m.t.empty()) throw UsageError(fmt::format("{}: no data rows{}", path, traj_col >= 0 ? fmt::format(" of trajectory {}", trajectory) : ""));
  return m;
}

void thin_motion(Motion& m, std::size_t max_rows) {
  if (m.t.size() <= max_rows) return;
  Motion kept;
  kept.missing = m.missing;
  for (const std::size_t r : viewer::thinned_rows(m.t.size(), max_rows)) {
    kept.t.push_back(m.t[r]);
    kept.q.push_back(m.q[r]);
    if (!m.forces.empty()) kept.forces.push_back(m.forces[r]);
  }
  m = std::move(kept);
}

}  // namespace tripodyn::cli
