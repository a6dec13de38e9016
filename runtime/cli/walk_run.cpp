// The run of `tripodyn walk` (walk_run.hpp): the start, the walk of tripod15
// in the hybrid simulator (runtime gait/walk.hpp), its tables, plot and JSON.
// command_walk.cpp reads and checks the options.

#include "walk_run.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "cli_common.hpp"
#include "output_set.hpp"
#include "plot_output.hpp"
#include "walk_csv.hpp"

namespace tripodyn::cli {

namespace {

using W = WalkModel;
using WVec = Vector<W>;

/// The tables being written and what the run has seen (rows, bytes, the platform's path).
class WalkWriter {
 public:
  WalkWriter(const Model& m, std::FILE* rows, std::FILE* events) : rows_(rows), events_(events) {
    cols_.coordinates = m.coordinate_names();
    cols_.contacts = m.contact_names();
    put(rows_, walk_header(cols_));
    put(events_, walk_events_header(cols_));
  }

  void sample(const gait::WalkSample<W>& s) {
    if (bytes_ > walk_max_output_bytes) throw RuntimeFailure("the walk's tables passed 1 GiB: use a larger --dt");
    std::array<double, 3 * W::n_contacts> f{};
    for (int k = 0; k < W::n_contacts; ++k)
      for (int a = 0; a < 3; ++a) f[static_cast<std::size_t>(3 * k + a)] = s.force[static_cast<std::size_t>(k)](a);
    line_.clear();
    const std::string mode = mode_name(cols_, feet(s.mode));
    append_walk_row(line_, cols_, {s.t, s.step, mode, s.q.data(), s.qd.data(), s.qdd.data(), s.tau.data(), f.data()});
    put(rows_, line_);
    ++rows_written_;
  }

  void event(int step, const HybridEvent<W>& e) {
    std::array<double, 3 * W::n_contacts> imp{};
    for (int k = 0; k < W::n_contacts; ++k)
      for (int a = 0; a < 3; ++a) imp[static_cast<std::size_t>(3 * k + a)] = e.impulse[static_cast<std::size_t>(k)](a);
    const bool is_foot = e.kind == EventKind::touchdown || e.kind == EventKind::lift_off || e.kind == EventKind::slip;
    const std::string foot = is_foot && e.foot >= 0 ? cols_.contacts[static_cast<std::size_t>(e.foot)]
                             : e.foot >= 0         ? cols_.coordinates[static_cast<std::size_t>(e.foot)]
                                                   : std::string();
    const std::string before = mode_name(cols_, feet(e.before)), after = mode_name(cols_, feet(e.after));
    line_.clear();
    append_walk_event_row(line_, cols_,
                          {step, e.t, to_string(e.kind), foot, before, after, e.kinetic_energy_before,
                           e.kinetic_energy_after, e.table_3_8_row, e.q.data(), e.qd_before.data(), e.qd_after.data(),
                           imp.data()});
    put(events_, line_);
    ++events_written_;
  }

  std::size_t rows() const { return rows_written_; }
  std::size_t events() const { return events_written_; }

 private:
  static std::vector<int> feet(Mode<W> s) {
    std::vector<int> v;
    for (int k : s) v.push_back(k);
    return v;
  }
  void put(std::FILE* f, const std::string& s) {
    if (std::fwrite(s.data(), 1, s.size(), f) != s.size())
      throw std::runtime_error(fmt::format("cannot write the walk: {}", std::strerror(errno)));
    bytes_ += static_cast<double>(s.size());
  }

  std::FILE *rows_, *events_;
  WalkColumns cols_;
  std::string line_;
  std::size_t rows_written_ = 0, events_written_ = 0;
  double bytes_ = 0.0;
};

/// The platform's x-y path (with the feet where they land) and its pitch and roll against time.
std::string plot_body(const std::string& csv, const std::string& events, int steps) {
  // columns: t 1, step 2, mode 3, q1.. 4.. (x 4, y 5, yaw 7, pitch 8, roll 9); events: q1 10, kind 3, foot 4
  return fmt::format(
      "set datafile separator ','\nset multiplot layout 1,2 title {}\n"
      "set title 'platform path (x, y)'\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
      "set size ratio -1\nset grid\nset key bottom right\n"
      "plot {} using 4:5 every ::1 with lines lw 2 lc rgb '#1f77b4' title 'platform centre', "
      "{} using (strcol(3) eq 'touchdown' ? $10 : NaN):11 every ::1 with points pt 7 ps 0.8 lc rgb '#d62728' "
      "title 'platform at each touchdown'\n"
      "set size noratio\nset title 'platform tilt'\nset xlabel 'time (s)'\nset ylabel 'angle (rad)'\nset key top right\n"
      "plot {} using 1:8 every ::1 with lines lw 1.5 lc rgb '#2ca02c' title 'pitch', "
      "{} using 1:9 every ::1 with lines lw 1.5 lc rgb '#9467bd' title 'roll'\n"
      "unset multiplot\n",
      gnuplot_string(fmt::format("tripod15: {} kick-and-swing steps", steps)), gnuplot_file(csv), gnuplot_file(events),
      gnuplot_file(csv), gnuplot_file(csv));
}

/// The start state: the gait's section state, --q0/--qd0, or the stance posture at rest; perturbed.
struct Start {
  WVec q = WVec::Zero(), qd = WVec::Zero();
  std::optional<gait::SectionCoordinates> s_star;  ///< with --from-gait
  std::vector<gait::SectionCoordinates> orbit;     ///< the section state of each step of the cycle (s* alone: period 1)
  std::optional<gait::TravellingGait> travel;      ///< with --travel
  std::array<double, 6> peak_rate{};               ///< with --perturb: the unperturbed first step's largest |rates|
  Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
};

/// The largest |q̇_i| of the platform's six rates over one step from (q, q̇); UsageError if the step cannot start.
std::array<double, 6> peak_platform_rates(const WVec& q, const WVec& qd, const gait::WalkOptions<W>& opt) {
  std::array<double, 6> peak{};
  const auto r = gait::walk<W>(
      q, qd, 1, opt, [](const auto&) {},
      [&](const gait::WalkSample<W>& s) {
        for (std::size_t i = 0; i < 6; ++i) peak[i] = std::max(peak[i], std::abs(s.qd(static_cast<int>(i))));
        return true;
      },
      [](int, const auto&) {});
  if (r.status == Status::invalid_argument) throw UsageError(fmt::format("walk: the start state: {}", r.reason));
  return peak;
}

/// The gait's section state (the travelling gait's with travel > 0: its step cycle then set in opt).
void start_on_gait(Start& st, gait::WalkOptions<W>& opt, double travel, double travel_direction) {
  if (travel > 0.0) {
    gait::TravelOptions to;
    to.step_length = travel;
    to.direction = travel_direction;
    st.travel = gait::find_travelling_gait<W>(to, opt.model);
    if (!st.travel->newton.converged || !st.travel->cycle.ok)
      throw RuntimeFailure(fmt::format("walk --from-gait --travel: no travelling gait: {}", st.travel->newton.reason));
    st.s_star = st.travel->section;
    st.orbit = {st.travel->section, st.travel->cycle.steps[0].next, st.travel->cycle.steps[1].next};
    opt.step_cycle.assign(st.travel->steps.begin(), st.travel->steps.end());
  } else {
    const gait::GaitFixedPoint g = gait::find_gait_fixed_point<W>(opt.params, opt.model);
    if (!g.newton.converged) throw RuntimeFailure(fmt::format("walk --from-gait: no fixed point: {}", g.newton.reason));
    st.s_star = gait::SectionCoordinates(g.newton.x);
    st.orbit = {*st.s_star};
  }
  Data<W> d(opt.model);
  if (!gait::section_lift<W>(*st.s_star, st.q, st.qd, d)) throw RuntimeFailure("walk --from-gait: the fixed point has no lift");
}

/// What the walk starts from: the options (with --from-gait --travel, the step cycle is set in them) and the request's
/// start, perturbation and travel.
struct StartRequest {
  const std::optional<WVec>& q0;
  const std::optional<WVec>& qd0;
  bool from_gait;
  double eps;
  const std::array<double, 6>& direction;
  double travel, travel_direction;
};

Start start_state(gait::WalkOptions<W>& opt, const StartRequest& req) {
  Start st;
  st.q = gait::posture<W>(opt.model);
  if (req.from_gait) start_on_gait(st, opt, req.travel, req.travel_direction);
  if (req.q0) st.q = *req.q0;
  if (req.qd0) st.qd = *req.qd0;
  if (req.eps != 0.0) {
    st.peak_rate = peak_platform_rates(st.q, st.qd, opt);
    for (std::size_t i = 0; i < 6; ++i) st.delta(static_cast<int>(i)) = req.eps * req.direction[i] * st.peak_rate[i];
    Data<W> d(opt.model);
    st.qd = gait::perturbed_velocity<W>(d, st.q, st.qd, st.delta);
  }
  return st;
}

nlohmann::ordered_json platform_json(const WVec& q) { return to_json(Eigen::VectorXd(q.head<3>())); }

}  // namespace

int run_walk(const Model& m, WalkRequest& req) {
  const Start st = start_state(
      req.options, {req.q0, req.qd0, req.from_gait, req.perturb, req.direction, req.travel, req.travel_direction});
  std::optional<gait::StepFeedbackDesign> design;
  if (req.feedback) {
    design = gait::design_step_feedback<W>(*st.s_star, req.options.params, 1.0, req.options.model);
    if (!design->ok) throw RuntimeFailure(fmt::format("walk --feedback: {}", design->reason));
    req.options.feedback = &design->feedback;
  }
  OutputSet files(req.dir);  // the walk, its events and the plot replace the old ones together or not at all
  const std::string csv = files.staged(req.csv), events = files.staged(req.events);
  AtomicFile rows_file(csv), events_file(events);
  WalkWriter writer(m, rows_file.stream(), events_file.stream());
  std::vector<double> deviation;
  const auto on_step = [&](const gait::WalkStepStart<W>& s) {
    if (st.s_star) deviation.push_back((s.section - st.orbit[static_cast<std::size_t>(s.step) % st.orbit.size()]).norm());
  };
  const auto on_sample = [&](const gait::WalkSample<W>& s) { return writer.sample(s), true; };
  const auto on_event = [&](int step, const HybridEvent<W>& e) { writer.event(step, e); };
  const gait::WalkResult<W> r = gait::walk<W>(st.q, st.qd, req.steps, req.options, on_step, on_sample, on_event);
  if (r.status == Status::invalid_argument) throw UsageError(fmt::format("walk: the start state: {}", r.reason));
  rows_file.commit();
  events_file.commit();
  if (!req.png.empty()) write_png(files.staged(req.png), plot_body(csv, events, r.steps_walked), 1400, 650);
  files.commit();

  const double distance = (r.q.head<2>() - st.q.head<2>()).norm();
  const std::string where = fmt::format("{}/{} ({} rows), {}/{} ({} events){}", req.dir, req.csv, writer.rows(), req.dir,
                                        req.events, writer.events(), req.png.empty() ? "" : ", " + req.dir + "/" + req.png);
  if (!r.walked())
    std::cerr << fmt::format("tripodyn walk: stopped in step {} at t = {:.6g} s after {} of {} steps: {}; kept {}\n",
                             r.steps_walked, r.t, r.steps_walked, req.steps, r.reason, where);
  else
    std::cout << fmt::format("walked {} steps in {:.6g} s; the platform moved {:.4g} m; wrote {}\n", r.steps_walked, r.t,
                             distance, where);
  if (req.json) {
    nlohmann::ordered_json j;
    j["model"] = std::string(m.name());
    j["steps"] = req.steps;
    j["steps_walked"] = r.steps_walked;
    j["walked"] = r.walked();
    j["status"] = r.not_a_step ? std::string("not_a_step") : std::string(to_string(r.status));
    j["reason"] = r.reason;
    j["t_end"] = r.t;
    j["platform_start"] = platform_json(st.q);
    j["platform_end"] = platform_json(r.q);
    j["distance_m"] = distance;
    j["rows"] = writer.rows();
    j["events"] = writer.events();
    j["files"] = {req.dir + "/" + req.csv, req.dir + "/" + req.events};
    if (!req.png.empty()) j["files"].push_back(req.dir + "/" + req.png);
    j["start"] = req.from_gait ? "gait" : (req.q0 ? "q0" : "posture");
    if (req.perturb != 0.0)
      j["perturbation"] = {{"eps", req.perturb},
                           {"peak_rates", st.peak_rate},
                           {"delta_qd", to_json(Eigen::VectorXd(st.delta))}};
    if (st.s_star) j["section_deviation"] = deviation;
    if (design) {
      nlohmann::ordered_json mu = nlohmann::ordered_json::array();
      for (const auto& z : design->closed_loop_multipliers) mu.push_back({z.real(), z.imag()});
      j["feedback"] = {{"closed_loop_multipliers", mu}, {"gain", to_json_rows(Eigen::MatrixXd(design->feedback.K))}};
    }
    if (st.travel)
      j["travel"] = {{"step_length_m", st.travel->cycle.translation.norm() / gait::cycle_steps},
                     {"cycle_translation_m", to_json(Eigen::VectorXd(st.travel->cycle.translation))},
                     {"cycle_heading_change_rad", st.travel->cycle.heading_change}};
    require_finite(j, "walk");
    std::cout << j.dump() << "\n";
  }
  return r.walked() ? exit_ok : exit_runtime;
}

}  // namespace tripodyn::cli
