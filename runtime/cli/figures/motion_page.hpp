#pragma once
/// @file motion_page.hpp
/// The viewer page of a motion a figure computed (a push run, a fold run, a
/// run under the thesis' generator, the prototype's stance): q at each time
/// for model M at parameters p, drawn as `tripodyn view` draws a CSV
/// (tripodyn/viewer/model_page.hpp). reproduce writes it beside the figure's
/// CSV and lists it with the figure's files.

#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

#include "figures/figure_registry.hpp"
#include "tripodyn/viewer/model_page.hpp"

namespace tripodyn::cli::figures {

template <viewer::ViewableModel M>
MotionPage motion_page(std::string html, std::string title, const typename M::Params& p, std::vector<double> t,
                       std::vector<Vector<M>> q, std::vector<std::vector<double>> forces = {}) {
  auto scene = [p, t = std::move(t), q = std::move(q), forces = std::move(forces)] {
    return viewer::make_scene<M>(
        p, t.size(), [&](std::size_t r) { return t[r]; }, [&](std::size_t r) { return q[r].data(); },
        [&](std::size_t r) { return forces.empty() ? nullptr : forces[r].data(); }, page_rows);
  };
  return {std::move(html), std::move(title), std::move(scene)};
}

/// "0.05", "8.7": a number in a file name.
inline std::string file_number(double x) {
  std::string s = fmt::format("{:g}", x);
  for (char& c : s)
    if (c == '-') c = 'm';
  return s;
}

}  // namespace tripodyn::cli::figures
