#pragma once
/// @file viewer/model_page.hpp
/// The viewer page of a generated model along a trajectory, for any model M
/// generated with frame_transforms (every bundled one, and a model of your
/// own through the installed package):
///
///     std::vector<double> t;                    // the times, not going back
///     std::vector<tripodyn::Vector<M>> q;       // q at each time
///     tripodyn::viewer::write_page<M>("motion.html", M::Params{}, t, q);
///
/// Every row's frame poses and foot positions are computed here by the
/// generated frame_transforms and contact_position, at the parameters
/// given; the page only interpolates between rows. `tripodyn view` and the
/// Python models' view() write their pages through this header.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"
#include "tripodyn/viewer/atomic_write.hpp"
#include "tripodyn/viewer/page.hpp"

namespace tripodyn::viewer {

/// A model the page can draw: generated with frame_transforms and its frames' names and parents.
template <class M>
concept ViewableModel = GeneratedModel<M> && requires(const typename M::Trig& t, const double* q,
                                                       const typename M::Constants& k, double* out) {
  M::frame_transforms(t, q, k, out);
  M::frame_names;
  M::frame_parents;
  M::contact_frames;
};

struct PageOptions {
  std::size_t max_rows = 2000;  ///< at most this many rows in the page: every k-th kept, and the last
  std::string title;            ///< the page's title ("tripodyn: <model>" if empty)
  std::string three_js_dir;     ///< three.js's folder (three_js_dir() if empty)
};

/// Link thickness: the model's parameter `t` (link thickness in the bundled models), runtime or baked; else 0.
template <ViewableModel M>
double link_thickness(const typename M::Params& p) {
  for (std::size_t i = 0; i < M::param_names.size(); ++i)
    if (std::string_view(M::param_names[i]) == "t") return p.*M::param_members[i];
  if constexpr (requires { M::parameters; })
    for (const auto& info : M::parameters)
      if (std::string_view(info.name) == "t") return info.value;
  return 0.0;
}

/// The scene of M along the rows kept of `rows` (thinned_rows): time(r), q_row(r) (nq doubles) and
/// force_row(r) (3 a contact, the ground's force on it in world axes; nullptr for none) give row r.
template <ViewableModel M, class Time, class QRow, class ForceRow>
Scene make_scene(const typename M::Params& p, std::size_t rows, Time&& time, QRow&& q_row, ForceRow&& force_row,
                 std::size_t max_rows = 2000) {
  Scene s;
  s.model = M::name;
  for (const char* f : M::frame_names) s.frames.emplace_back(f);
  for (int f : M::frame_parents) s.parents.push_back(f);
  for (const char* c : M::contact_names) s.contacts.emplace_back(c);
  for (int f : M::contact_frames) s.contact_frames.push_back(f);
  if constexpr (requires { M::pinned_contacts; })
    for (const char* c : M::pinned_contacts) s.pinned.emplace_back(c);
  s.thickness = link_thickness<M>(p);
  const typename M::Constants k = M::constants(p);
  typename M::Trig trig{};
  for (const std::size_t r : thinned_rows(rows, max_rows)) {
    const double* q = q_row(r);
    M::trig(q, trig);
    std::vector<double> frames(12 * static_cast<std::size_t>(M::n_frames)), feet(3 * static_cast<std::size_t>(M::n_contacts));
    M::frame_transforms(trig, q, k, frames.data());
    for (int c = 0; c < M::n_contacts; ++c) M::contact_position(c, trig, q, k, feet.data() + 3 * c);
    s.t.push_back(time(r));
    s.T.push_back(std::move(frames));
    s.P.push_back(std::move(feet));
    if (const double* f = force_row(r)) s.F.emplace_back(f, f + 3 * M::n_contacts);
  }
  if (!s.F.empty() && s.F.size() != s.t.size()) throw ViewerError("viewer: forces given for some rows only");
  return s;
}

/// The page of M along (t[i], q[i]) written to `path` (a temporary, then renamed); `forces`, if not empty,
/// one per row, 3 a contact. Throws ViewerError for a bad motion (sizes, times going back, a value that is
/// not finite), ThreeJsMissing without three.js; nothing is written then.
template <ViewableModel M>
void write_page(const std::string& path, const typename M::Params& p, const std::vector<double>& t,
                const std::vector<Vector<M>>& q, const PageOptions& options = {},
                const std::vector<std::vector<double>>& forces = {}) {
  if (q.size() != t.size())
    throw ViewerError("viewer: " + std::to_string(t.size()) + " times but " + std::to_string(q.size()) + " states");
  if (!forces.empty() && forces.size() != t.size())
    throw ViewerError("viewer: " + std::to_string(t.size()) + " times but " + std::to_string(forces.size()) + " force rows");
  for (const auto& f : forces)
    if (f.size() != 3 * static_cast<std::size_t>(M::n_contacts))
      throw ViewerError("viewer: a force row has " + std::to_string(f.size()) + " values, expected 3 a contact (" +
                        std::to_string(3 * M::n_contacts) + ")");
  for (std::size_t r = 0; r < q.size(); ++r)
    if (!q[r].allFinite()) throw ViewerError("viewer: q at row " + std::to_string(r + 1) + " is not finite");
  const Scene s = make_scene<M>(
      p, t.size(), [&](std::size_t r) { return t[r]; }, [&](std::size_t r) { return q[r].data(); },
      [&](std::size_t r) { return forces.empty() ? nullptr : forces[r].data(); }, options.max_rows);
  const std::string title = options.title.empty() ? std::string("tripodyn: ") + M::name : options.title;
  write_file_atomically(path, page_html(s, title, options.three_js_dir));
}

}  // namespace tripodyn::viewer
