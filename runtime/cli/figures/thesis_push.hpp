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
#include "figures/motion_page.hpp"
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

/// Runs it; the files and numbers of the report, the summary left to the figure; a viewer page of each force's
/// dopri5 run (<prefix>_f<force>.html: the rod at its frozen length, phi1 as the run has it).
inline FigureOutput run_thesis_push(const PushRequest& req) {
  using M = tripodyn::models::pendulum2;
  FigureOutput o;
  const int passive = M::passive_coordinates[0];
  std::vector<analysis::Trajectory> runs;
  o.numbers = run_push<M>(M::Params{}, passive, req, &runs);
  o.files = o.numbers["files"].get<std::vector<std::string>>();
  const Vector<M> frozen = push_detail::frozen_posture<M>(passive, req);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<double> t;
    std::vector<Vector<M>> q;
    for (const auto& x : runs[i].samples) {
      t.push_back(x.t);
      q.push_back(frozen);
      q.back()[passive] = x.s;
    }
    o.pages.push_back(motion_page<M>(*req.out_dir + "/" + req.prefix + "_f" + file_number(req.forces[i]) + ".html",
                                     fmt::format("pendulum2 pushed with {:g} N for {:g} s (dopri5)", req.forces[i], req.duration),
                                     M::Params{}, std::move(t), std::move(q)));
  }
  return o;
}

}  // namespace tripodyn::cli::figures
