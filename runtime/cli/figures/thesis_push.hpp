#pragma once
/// @file thesis_push.hpp
/// The push both Fig. 4.9 and Fig. 4.10 start from: pendulum2 with its rod
/// at d = 0.9 m, from φ1(0) = π/4 at rest, pushed for 0.5 s with the
/// thesis' four forces (push_report.hpp's defaults). Each figure sets what
/// it plots and reads its own numbers.

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "figures/figure_registry.hpp"
#include "pendulum2.hpp"
#include "push_report.hpp"

namespace tripodyn::cli::figures {

/// The request of the thesis' push, writing <prefix>_* into the figure's folder.
inline PushRequest thesis_push_request(const FigureContext& ctx, std::string prefix) {
  PushRequest req;
  req.frozen = {0.9};  // d, the rod length
  req.s0 = M_PI / 4;
  req.out_dir = ctx.out_dir;
  req.prefix = std::move(prefix);
  return req;
}

/// Runs it; the files and numbers of the report, the summary left to the figure.
inline FigureOutput run_thesis_push(const PushRequest& req) {
  using M = tripodyn::models::pendulum2;
  FigureOutput o;
  o.numbers = run_push<M>(M::Params{}, M::passive_coordinates[0], req);
  o.files = o.numbers["files"].get<std::vector<std::string>>();
  return o;
}

}  // namespace tripodyn::cli::figures
