// tripodyn walk tripod15 --steps N [--from-gait | --q0 .. [--qd0 ..]] [--perturb EPS [--perturb-direction D,..]]
//               [--feedback | --travel L [--travel-direction RAD]] [--dt DT] [--friction MU] [--min-height H] [--plot FILE.png] [--param ..].. --out FILE.csv
//               [--json]
//
// N kick-and-swing steps of tripod15 in the hybrid simulator (runtime
// gait/walk.hpp, docs/gait.md): the kick leg C, A, B, C, .. in turn (the
// gait's relabelling), the world frame kept. --from-gait --travel L starts on
// the travelling gait (gait/travelling_gait.hpp) and walks its three steps'
// parameters in turn. Writes FILE.csv (one row per
// output time: t, step, mode, q, q̇, q̈, τ and the feet's forces; walk_csv.hpp)
// and FILE_events.csv (one row per event with its state and impulses) next
// to it, both moved into place together (OutputSet) once complete, with the
// plot if asked for. A walk that stops (fall, slip, Zeno, a step that is not
// lift-off then touchdown of the kick foot) keeps its rows, says why on
// stderr and exits 3. The last line of stdout is the JSON with --json:
//   {"model", "steps", "steps_walked", "walked", "status", "reason", "t_end", "platform_start", "platform_end",
//    "distance_m", "rows", "events", "files", "start", ["perturbation"], ["section_deviation"], ["feedback"],
//    ["travel"]}

#include <fmt/format.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <optional>

#include "cli_common.hpp"
#include "gait_report.hpp"
#include "model_registry.hpp"
#include "output_set.hpp"
#include "plot_output.hpp"
#include "tripod15_gait.hpp"
#include "walk_csv.hpp"

namespace tripodyn::cli {

namespace {

using W = models::tripod15;
using WVec = Vector<W>;

constexpr double max_walk_steps = 1e6;
constexpr double max_output_bytes = 1024.0 * 1024.0 * 1024.0;  // 1 GiB, both tables
/// A step of the gait lasts 0.45 s; the output bound assumes at most this.
constexpr double nominal_step_time = 0.5;
/// A walk row's longest length: 4 nq + 3 n_contacts numbers of at most 25 characters, and t, step, mode.
constexpr double max_row_bytes = (4.0 * W::nq + 3.0 * W::n_contacts + 2.0) * 25.0 + 40.0;

/// The platform coordinates a perturbation can name, in the order of q̇'s first six.
constexpr std::array<const char*, 6> platform_rates{"x", "y", "z", "yaw", "pitch", "roll"};

class WalkCommand final : public Command {
 public:
  explicit WalkCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("walk", "Walk N kick-and-swing steps in the hybrid simulator and write the run");
    app_->footer(
        "Rows: t,step,mode,<q>,qd_<q>,qdd_<q>,tau_<q>,F_<foot>_x/y/z at each step's start and every --dt after it\n"
        "(mode: the stance feet joined by '+'; a free foot's force is 0). FILE_events.csv: one row per event with its\n"
        "q, qd before and after and the impulses. --perturb EPS adds EPS times the largest |rate| of each named platform\n"
        "coordinate over the unperturbed first step to the start's rate (the legs' rates keep the feet at rest).\n"
        "Exit 3 (rows kept) if the walk stops: fall, slip, Zeno, a step that is not lift-off then touchdown.");
    app_->add_option("model", model_, "Model (tripod15)")->type_name("MODEL")->required();
    app_->add_option("--steps", steps_, "Steps to walk")->type_name("N")->required();
    from_gait_opt_ = app_->add_flag("--from-gait", from_gait_, "Start on the periodic gait's section state (Newton)");
    q0_opt_ = app_->add_option("--q0", q0_, "Start configuration, three feet on the ground (default: the stance posture)")
                  ->type_name("V1,V2,..");
    qd0_opt_ = app_->add_option("--qd0", qd0_, "Start velocities, feet at rest (default zeros)")->type_name("V1,V2,..");
    q0_opt_->excludes(from_gait_opt_);
    qd0_opt_->excludes(from_gait_opt_);
    app_->add_option("--perturb", perturb_, "Relative size of the start's velocity perturbation (0.05: 5 %)")
        ->type_name("EPS")
        ->capture_default_str();
    app_->add_option("--perturb-direction", direction_, "Platform rates perturbed: x,y,z,yaw,pitch,roll (a '-' turns one)")
        ->type_name("NAME,..")
        ->capture_default_str();
    app_->add_flag("--feedback", feedback_,
                   "Correct each step's kick, landing tilt and step length from the section state (needs --from-gait)");
    travel_opt_ = app_->add_option("--travel", travel_,
                                   "With --from-gait: the travelling gait advancing this much a step, m (a cycle of three "
                                   "steps, their parameters walked in turn)")
                      ->type_name("L");
    app_->add_option("--travel-direction", travel_direction_, "Its direction in the first step's frame, rad")
        ->type_name("RAD")
        ->needs(travel_opt_)
        ->capture_default_str();
    app_->add_option("--dt", dt_, "Output interval within a step, s")->type_name("DT")->capture_default_str();
    app_->add_option("--friction", friction_, "Friction coefficient mu ('inf': no slip check)")
        ->type_name("MU")
        ->capture_default_str();
    min_height_opt_ = app_->add_option("--min-height", min_height_,
                                       "A platform below this height is a fall, m (default: half the stance height, 0.3)")
                          ->type_name("H");
    app_->add_option("--plot", plot_, "Also draw the platform's path and tilt into this PNG (same folder as --out)")
        ->type_name("FILE.png");
    add_parameter_option(*app_, params_);
    app_->add_option("--out", out_, "Output CSV (the events go to <stem>_events.csv beside it)")
        ->type_name("FILE.csv")
        ->required();
    app_->add_flag("--json", json_, "Print a summary as JSON (last line of stdout)");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const Model& m = find_model(model_);
    if (m.name() != "tripod15")
      throw UsageError(fmt::format("walk: the kick-and-swing gait is built for tripod15, not {}", m.name()));
    (void)parse_parameters(m, params_);  // tripod15 has none settable: any --param is an error that names them
    Request req = request(m);
    if (options_only()) return exit_ok;
    return walk_and_write(m, req);
  }

 private:
  struct Request {
    int steps = 0;
    gait::WalkOptions<W> options{};
    std::optional<WVec> q0, qd0;
    double perturb = 0.0;
    double travel = 0.0, travel_direction = 0.0;  ///< --travel (0: the period-1 gait)
    std::array<double, 6> direction{};  ///< sign per platform rate (0: not perturbed)
    std::string dir, csv, events, png;  ///< the output folder and file names in it
  };

  Request request(const Model& m) const {
    Request r;
    const double n = parse_number(steps_, "--steps");
    if (!(n >= 1.0 && n <= max_walk_steps && n == std::floor(n)))
      throw UsageError(fmt::format("--steps: must be a whole number in [1, {:g}], got {}", max_walk_steps, steps_));
    r.steps = static_cast<int>(n);
    r.options.dt = parse_number(dt_, "--dt");
    if (!(r.options.dt >= 1e-5 && r.options.dt <= 1.0))
      throw UsageError(fmt::format("--dt: the output interval must be in [1e-5, 1] s, got {}", dt_));
    if (const double bytes = r.steps * (nominal_step_time / r.options.dt + 2.0) * max_row_bytes; bytes > max_output_bytes)
      throw UsageError(fmt::format("--steps/--dt: {} steps of about {} s at {} s would write up to {:.3g} GB (the limit is "
                                   "{:.3g} GB); use a larger --dt or fewer steps",
                                   r.steps, nominal_step_time, dt_, bytes / 1e9, max_output_bytes / 1e9));
    r.options.friction = friction_ == "inf" ? std::numeric_limits<double>::infinity() : parse_number(friction_, "--friction");
    if (!(r.options.friction >= 0.0)) throw UsageError(fmt::format("--friction: must be >= 0 or 'inf', got {}", friction_));
    if (min_height_opt_->count() > 0) {
      r.options.min_height = parse_number(min_height_, "--min-height");
      if (!(r.options.min_height > 0.0 && r.options.min_height < 1.5))
        throw UsageError(fmt::format("--min-height: must be in (0, 1.5) m, got {}", min_height_));
    }
    if (q0_opt_->count() > 0) r.q0 = m.parse_coordinates(q0_, "--q0");
    if (qd0_opt_->count() > 0) {
      if (!r.q0) throw UsageError("--qd0: give --q0 with it (the default start is at rest)");
      r.qd0 = m.parse_coordinates(qd0_, "--qd0");
    }
    if (feedback_ && !from_gait_)
      throw UsageError("--feedback: needs --from-gait (the correction is about the gait's fixed point)");
    if (travel_opt_->count() > 0) {
      if (!from_gait_) throw UsageError("--travel: needs --from-gait (the walk starts on the travelling gait's orbit)");
      if (feedback_)
        throw UsageError("--travel: not with --feedback (the correction is designed about a period-1 gait; the "
                         "travelling gait is stable open-loop)");
      const TravelArguments t = parse_travel(travel_, travel_direction_);
      r.travel = t.step_length;
      r.travel_direction = t.direction;
    }
    r.perturb = parse_number(perturb_, "--perturb");
    if (!(std::abs(r.perturb) <= 1.0))
      throw UsageError(fmt::format("--perturb: the relative size must be in [-1, 1], got {}", perturb_));
    for (const std::string& name : parse_names(direction_, "--perturb-direction")) {
      const bool minus = name.front() == '-';
      const std::string base = minus ? name.substr(1) : name;
      const auto it = std::find(platform_rates.begin(), platform_rates.end(), base);
      if (it == platform_rates.end())
        throw UsageError(fmt::format("--perturb-direction: unknown '{}' (expected some of x, y, z, yaw, pitch, roll, each "
                                     "with an optional '-')",
                                     name));
      const auto i = static_cast<std::size_t>(it - platform_rates.begin());
      if (r.direction[i] != 0.0) throw UsageError(fmt::format("--perturb-direction: '{}' is named twice", base));
      r.direction[i] = minus ? -1.0 : 1.0;
    }
    split_output(r);
    return r;
  }

  /// --out's folder and the names of the events table and the plot in it.
  void split_output(Request& r) const {
    const auto slash = out_.rfind('/');
    r.dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : out_.substr(0, slash));
    r.csv = slash == std::string::npos ? out_ : out_.substr(slash + 1);
    if (r.csv.empty() || r.csv == "." || r.csv == "..") throw UsageError(fmt::format("--out: '{}' names no file", out_));
    const auto dot = r.csv.rfind('.');
    const std::string stem = dot == std::string::npos || dot == 0 ? r.csv : r.csv.substr(0, dot);
    r.events = stem + "_events.csv";
    struct stat st {};
    if (::stat(r.dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      throw UsageError(fmt::format("--out: the folder '{}' does not exist", r.dir));
    if (!plot_.empty()) {
      const auto ps = plot_.rfind('/');
      const std::string pdir = ps == std::string::npos ? "." : (ps == 0 ? "/" : plot_.substr(0, ps));
      r.png = ps == std::string::npos ? plot_ : plot_.substr(ps + 1);
      if (pdir != r.dir) throw UsageError(fmt::format("--plot: '{}' must be in --out's folder '{}'", plot_, r.dir));
      if (r.png.size() < 5 || r.png.substr(r.png.size() - 4) != ".png")
        throw UsageError(fmt::format("--plot: '{}' must name a .png file", plot_));
    }
    if (r.events == r.csv || r.png == r.csv || r.png == r.events)
      throw UsageError(fmt::format("--out/--plot: the walk, its events and the plot need three different names"));
  }

  int walk_and_write(const Model& m, Request& req) const;

  CLI::App* app_ = nullptr;
  CLI::Option *from_gait_opt_ = nullptr, *q0_opt_ = nullptr, *qd0_opt_ = nullptr, *min_height_opt_ = nullptr;
  CLI::Option* travel_opt_ = nullptr;
  std::string model_, steps_, q0_, qd0_, out_, plot_, travel_;
  std::string travel_direction_ = fmt::format("{}", gait::travel_direction_least_side);
  std::string perturb_ = "0", direction_ = "pitch", dt_ = "0.005", friction_ = "inf", min_height_;
  bool from_gait_ = false, feedback_ = false, json_ = false;
  std::vector<std::string> params_;
};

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
    if (bytes_ > max_output_bytes) throw RuntimeFailure("the walk's tables passed 1 GiB: use a larger --dt");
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

int WalkCommand::walk_and_write(const Model& m, Request& req) const {
  const Start st = start_state(
      req.options, {req.q0, req.qd0, from_gait_, req.perturb, req.direction, req.travel, req.travel_direction});
  std::optional<gait::StepFeedbackDesign> design;
  if (feedback_) {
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
  if (json_) {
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
    j["start"] = from_gait_ ? "gait" : (req.q0 ? "q0" : "posture");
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

}  // namespace

std::unique_ptr<Command> make_walk_command(CLI::App& parent) { return std::make_unique<WalkCommand>(parent); }

}  // namespace tripodyn::cli
