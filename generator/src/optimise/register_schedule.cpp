// Greedy list scheduling of straight-line code for few live values (see
// register_schedule.hpp).

#include "tripodyn/gen/register_schedule.hpp"

#include <algorithm>
#include <stdexcept>

namespace tripodyn::gen {

std::vector<int> register_pressure_order(const std::vector<ScheduledStatement>& statements) {
  const int n = static_cast<int>(statements.size());
  std::vector<std::vector<int>> operands(static_cast<std::size_t>(n));  // distinct, sorted
  std::vector<std::vector<int>> users(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    auto& ops = operands[static_cast<std::size_t>(k)];
    ops = statements[static_cast<std::size_t>(k)].operands;
    std::sort(ops.begin(), ops.end());
    ops.erase(std::unique(ops.begin(), ops.end()), ops.end());
    for (int j : ops) {
      if (j < 0 || j >= k) throw std::logic_error("register_pressure_order: an operand must come before its user");
      users[static_cast<std::size_t>(j)].push_back(k);
    }
  }
  std::vector<int> unscheduled_users(static_cast<std::size_t>(n)), waiting_for(static_cast<std::size_t>(n));
  std::vector<int> ready;
  for (int k = 0; k < n; ++k) {
    unscheduled_users[static_cast<std::size_t>(k)] = static_cast<int>(users[static_cast<std::size_t>(k)].size());
    waiting_for[static_cast<std::size_t>(k)] = static_cast<int>(operands[static_cast<std::size_t>(k)].size());
    if (waiting_for[static_cast<std::size_t>(k)] == 0) ready.push_back(k);
  }
  // Change in the number of live values if k were written now.
  const auto growth = [&](int k) {
    const auto uk = static_cast<std::size_t>(k);
    int g = statements[uk].defines_value && !users[uk].empty() ? 1 : 0;
    for (int j : operands[uk])
      if (unscheduled_users[static_cast<std::size_t>(j)] == 1) --g;
    return g;
  };
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(n));
  while (!ready.empty()) {
    std::size_t best = 0;
    int best_growth = growth(ready[0]);
    for (std::size_t r = 1; r < ready.size(); ++r) {
      const int g = growth(ready[r]);
      if (g < best_growth || (g == best_growth && ready[r] < ready[best])) {
        best = r;
        best_growth = g;
      }
    }
    const int k = ready[best];
    ready[best] = ready.back();
    ready.pop_back();
    order.push_back(k);
    for (int j : operands[static_cast<std::size_t>(k)]) --unscheduled_users[static_cast<std::size_t>(j)];
    for (int u : users[static_cast<std::size_t>(k)])
      if (--waiting_for[static_cast<std::size_t>(u)] == 0) ready.push_back(u);
  }
  return order;
}

}  // namespace tripodyn::gen
