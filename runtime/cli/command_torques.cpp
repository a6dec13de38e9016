// tripodyn torques three-leg [--theta2-0 A] [--theta3-0 A] [--theta3-1 A] [--duration T] [--steps N]
//                            [--mass M] [--leg-masses m1,m2,m3] [--lengths d1,d2,d3] [--push F] [--hc H] [--ab-width W]
//                            [--knee up|down] [--back-leg-only] [--allow-pull] [--title TEXT] [--prefix NAME] --out DIR [--json]
//
// The three-leg-stance torques of thesis §3.2.2-3.2.3 (Fig. 4.1-4.8) on
// tripod15_rt (runtime/include/tripodyn/analysis/three_leg_stance.hpp): the
// back leg C moves by eq. 3.43-3.46 while all three feet stay on the ground.
// Torques by the thesis' method (massless legs, CoP split of M g, tau = J^T f)
// and by the whole robot's inverse dynamics with the feet pinned (static and
// dynamic), checked against the runtime's constrained dynamics. Writes
// DIR/<prefix>.csv and three PNG plots (gnuplot) of the CoP distance, the
// angles and the torques, prints the peak |tau| per joint against the motor
// torques of thesis Table 3.10, and with --json a last line of JSON.
// Bad input (a CoP outside the support triangle, a foot out of reach, a
// bad number) is exit 2 with nothing written.

#include <fmt/format.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "output_set.hpp"
#include "plot_output.hpp"
#include "tripod15_rt.hpp"
#include "tripodyn/analysis/motor_table.hpp"
#include "tripodyn/analysis/three_leg_stance.hpp"
#include "tripodyn/constrained_dynamics.hpp"

namespace tripodyn::cli {

namespace {

using StanceModel = models::tripod15_rt;
using namespace tripodyn::analysis;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr std::array<const char*, 3> method_names{"thesis", "full_static", "full_dynamic"};
constexpr std::array<const char*, 9> joint_names{"A1", "A2", "A3", "B1", "B2", "B3", "C1", "C2", "C3"};
constexpr double max_steps = 1e5;  ///< --steps: about 90 MB of CSV, 10 s
constexpr std::array<const char*, 3> plot_suffixes{"_distance.png", "_angles.png", "_torques.png"};

/// An angle: a number (radians) or [-][NUM*]pi[/NUM], e.g. pi/6, 2*pi/3, -pi/3.
double parse_angle(std::string text, std::string_view what) {
  text.erase(0, text.find_first_not_of(" \t"));
  text.erase(text.find_last_not_of(" \t") + 1);
  const auto p = text.find("pi");
  if (p == std::string::npos) return parse_number(text, what);
  std::string head = text.substr(0, p), tail = text.substr(p + 2);
  double value = std::numbers::pi;
  if (!head.empty()) {
    if (head == "-")
      value = -value;
    else if (head.back() == '*')
      value *= parse_number(head.substr(0, head.size() - 1), what);
    else
      throw UsageError(fmt::format("{}: cannot read '{}' (expected a number or [NUM*]pi[/NUM])", what, text));
  }
  if (!tail.empty()) {
    if (tail[0] != '/')
      throw UsageError(fmt::format("{}: cannot read '{}' (expected a number or [NUM*]pi[/NUM])", what, text));
    const double den = parse_number(tail.substr(1), what);
    if (den == 0.0) throw UsageError(fmt::format("{}: division by zero in '{}'", what, text));
    value /= den;
  }
  return value;
}

/// The largest |tau| of a joint and when (the first sample if it is 0 throughout).
struct Peak {
  double value = -1.0, time = 0.0;
};

class TorquesCommand final : public Command {
 public:
  explicit TorquesCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("torques", "Joint torques of a gait phase (thesis chapter 4)");
    app_->require_subcommand(1);
    three_ = app_->add_subcommand(
        "three-leg",
        "Three-leg stance while the back leg moves the platform (thesis eq. 3.43-3.46, Fig. 4.1-4.8): CSV, plots,\n"
        "peak torques against the motors of thesis Table 3.10");
    three_->footer(
        "Angles are radians or [NUM*]pi[/NUM]. Model: tripod15_rt (tripod15 with runtime masses, lengths). World frame: origin on\n"
        "the ground below the platform centre at t = 0, x towards leg C. Feet A, B stand on the line at h_C from foot C,\n"
        "at y = +-W/2 (default: where legs A, B reach in the initial posture). Torques: motor torque in the model's\n"
        "joint convention, N m. Bad input (CoP outside the support triangle, a foot out of reach) is exit 2 and\n"
        "nothing is written.");
    three_->add_option("--theta2-0", theta2_0_, "Leg C hip pitch at t = 0")->capture_default_str();
    three_->add_option("--theta3-0", theta3_0_, "Leg C knee at t = 0")->capture_default_str();
    three_->add_option("--theta3-1", theta3_1_, "Leg C knee at the end (the thesis' script: pi/6)")->capture_default_str();
    three_->add_option("--duration", duration_, "Duration of the motion, s")->capture_default_str();
    three_->add_option("--steps", steps_, "Sample intervals, at most 1e5 (the thesis: 10000)")->capture_default_str();
    three_->add_option("--mass", mass_, "Platform mass M, kg")->capture_default_str();
    three_->add_option("--leg-masses", leg_masses_, "m1,m2,m3 of every leg, kg")->capture_default_str();
    three_->add_option("--lengths", lengths_,
                       "d1,d2,d3 of every leg (hip link, thigh, shank), m (the prototype, models/prototype.urdf: "
                       "0.04,0.2,0.2); the links' inertias follow")
        ->capture_default_str();
    three_->add_option("--push", push_,
                       "Extra horizontal ground force f_p along x, N, a third on each foot (eq. 3.79-3.80; Fig. 4.7: "
                       "-1); the full model applies -f_p to the platform centre")
        ->capture_default_str();
    three_->add_option("--hc", hc_, "Height h_C of the support triangle at foot C, m (default: initial stance)");
    three_->add_option("--ab-width", ab_width_, "Distance between feet A and B, m (default: initial stance)");
    three_->add_option("--knee", knee_, "Knee branch of legs A and B: up (q3 >= 0) | down")->capture_default_str();
    three_->add_flag("--back-leg-only", back_leg_only_,
                     "The thesis' own computation: leg C only, thesis method only (feet A, B need not be reachable)");
    three_->add_flag("--allow-pull", allow_pull_,
                     "The thesis' method: its script's split of M g when the platform centre leaves the triangle, a "
                     "negative n_C (foot C pulls on the ground; the thesis' Fig. 4.3 and its saved Fig. 4.4-4.6); "
                     "the whole robot's static CoP must still be inside");
    three_->add_option("--title", title_, "Plot title prefix, e.g. 'Fig. 4.4'");
    three_->add_option("--prefix", prefix_, "Output file names: <prefix>.csv, <prefix>_{distance,angles,torques}.png")
        ->capture_default_str();
    three_->add_option("--out", out_, "Output folder (created if missing)")->required();
    three_->add_flag("--json", json_, "Print a JSON summary as the last line");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const ThreeLegStanceSetup s = setup();
    const StanceModel::Params p = params();
    if (prefix_.empty() || prefix_.find('/') != std::string::npos)
      throw UsageError(fmt::format("--prefix: a file name without '/', got '{}'", prefix_));
    if (options_only()) return exit_ok;
    const StanceModel::Constants k = StanceModel::constants(p);
    const auto res = three_leg_stance<StanceModel>(p, k, s);
    if (!res.ok()) throw UsageError(res.message);
    const bool massive_legs = p.m1 > 0 && p.m2 > 0 && p.m3 > 0;
    const ConstrainedCheck check = !s.back_leg_only && massive_legs ? check_constrained(res, s, p) : ConstrainedCheck{};
    const Summary sum = summarise(res);
    write_files(res, s, p);  // all numbers are known
    print_report(res, s, p, sum, check);
    if (json_) {
      nlohmann::ordered_json j = json_summary(res, s, p, sum, check);
      require_finite(j, "torques three-leg");
      std::cout << j.dump() << "\n";
    }
    return exit_ok;
  }

 private:
  /// The runtime's constrained dynamics with the computed torques and the feet pinned against the prescribed
  /// motion and forces (largest relative differences, samples compared).
  struct ConstrainedCheck {
    double qdd = 0.0, lambda = 0.0;
    int checked = 0;
  };
  /// Peaks per method and joint (the dynamic one only where its CoP is inside), d_C ranges, friction, residuals.
  struct Summary {
    std::array<std::array<Peak, 9>, 3> peak{};
    std::array<std::array<double, 2>, 3> d_range{{{nan, nan}, {nan, nan}, {nan, nan}}};
    std::array<double, 3> friction{0, 0, 0}, residual{0, 0, 0};
    int dynamic_outside = 0, singular = 0;
    double last_outside = nan;
  };

  ThreeLegStanceSetup setup() const {
    ThreeLegStanceSetup s;
    s.theta2_0 = parse_angle(theta2_0_, "--theta2-0");
    s.theta3_0 = parse_angle(theta3_0_, "--theta3-0");
    s.theta3_1 = parse_angle(theta3_1_, "--theta3-1");
    s.duration = parse_number(duration_, "--duration");
    if (!(s.duration > 0.0)) throw UsageError(fmt::format("--duration: must be > 0, got {}", duration_));
    const double steps = parse_number(steps_, "--steps");
    if (!(steps >= 1 && steps == std::floor(steps)))
      throw UsageError(fmt::format("--steps: a whole number >= 1, got {}", steps_));
    // a sample is the whole robot's inverse dynamics three ways and a CSV row of about 0.9 kB
    if (steps > max_steps)
      throw UsageError(fmt::format("--steps: {} samples would write about {:.3g} MB of CSV and take minutes; at most {:g}",
                                   steps_, (steps + 1) * 0.9e-3, max_steps));
    s.steps = static_cast<int>(steps);
    s.push = parse_number(push_, "--push");
    if (!hc_.empty()) {
      s.hc = parse_number(hc_, "--hc");
      if (!(s.hc > 0.0)) throw UsageError(fmt::format("--hc: must be > 0, got {}", hc_));
    }
    if (!ab_width_.empty()) {
      s.ab_width = parse_number(ab_width_, "--ab-width");
      if (!(s.ab_width > 0.0)) throw UsageError(fmt::format("--ab-width: must be > 0, got {}", ab_width_));
    }
    if (knee_ == "up")
      s.knee_ab = KneeBranch::up;
    else if (knee_ == "down")
      s.knee_ab = KneeBranch::down;
    else
      throw UsageError(fmt::format("--knee: expected up or down, got '{}'", knee_));
    s.back_leg_only = back_leg_only_;
    s.allow_pull = allow_pull_;
    return s;
  }

  StanceModel::Params params() const {
    StanceModel::Params p;
    p.M = parse_number(mass_, "--mass");
    if (!(p.M > 0.0)) throw UsageError(fmt::format("--mass: must be > 0, got {}", mass_));
    const auto lm = parse_numbers(leg_masses_, "--leg-masses");
    if (lm.size() != 3) throw UsageError(fmt::format("--leg-masses: expected 3 values m1,m2,m3, got {}", lm.size()));
    for (double m : lm)
      if (!(m >= 0.0)) throw UsageError(fmt::format("--leg-masses: masses must be >= 0, got '{}'", leg_masses_));
    p.m1 = lm[0];
    p.m2 = lm[1];
    p.m3 = lm[2];
    const auto len = parse_numbers(lengths_, "--lengths");
    if (len.size() != 3) throw UsageError(fmt::format("--lengths: expected 3 values d1,d2,d3, got {}", len.size()));
    for (double d : len)
      if (!(d > 0.0 && d <= 10.0)) throw UsageError(fmt::format("--lengths: lengths must be in (0, 10] m, got '{}'", lengths_));
    p.d1 = len[0];
    p.d2 = len[1];
    p.d3 = len[2];

    return p;
  }

  static ConstrainedCheck check_constrained(const ThreeLegStanceResult<StanceModel>& res, const ThreeLegStanceSetup& s,
                                            const StanceModel::Params& p) {
    ConstrainedCheck c;
    Data<StanceModel> data(p);
    const auto S = ContactSet<StanceModel>::all();
    for (const auto& smp : res.samples) {
      if (!smp.full_dynamic.valid) continue;
      Vector<StanceModel> tau = Vector<StanceModel>::Zero();
      tau(0) = -s.push;
      tau.tail<9>() = smp.full_dynamic.tau;
      const auto r = constrained_dynamics<StanceModel>(data, smp.q, smp.qd, tau, S);
      if (!r.ok()) continue;
      c.qdd = std::fmax(c.qdd, (data.qdd - smp.qdd).cwiseAbs().maxCoeff() / std::fmax(1.0, smp.qdd.cwiseAbs().maxCoeff()));
      c.lambda = std::fmax(c.lambda, (data.lambda - smp.full_dynamic.lambda).cwiseAbs().maxCoeff() /
                                           std::fmax(1.0, smp.full_dynamic.lambda.cwiseAbs().maxCoeff()));
      ++c.checked;
    }
    return c;
  }

  static Summary summarise(const ThreeLegStanceResult<StanceModel>& res) {
    Summary m_;
    for (const auto& smp : res.samples) {
      if (!smp.regular) ++m_.singular;
      const std::array<const StanceForces*, 3> f{&smp.thesis, &smp.full_static, &smp.full_dynamic};
      for (int m = 0; m < 3; ++m) {
        if (!f[m]->valid) continue;
        if (m == 2 && f[m]->support.status != SupportStatus::ok) {
          ++m_.dynamic_outside;
          m_.last_outside = smp.leg.t;
          continue;
        }
        const double d = f[m]->support.depth[leg_C];
        m_.d_range[m][0] = std::isnan(m_.d_range[m][0]) ? d : std::fmin(m_.d_range[m][0], d);
        m_.d_range[m][1] = std::isnan(m_.d_range[m][1]) ? d : std::fmax(m_.d_range[m][1], d);
        m_.friction[m] = std::fmax(m_.friction[m], f[m]->friction);
        m_.residual[m] = std::fmax(m_.residual[m], f[m]->residual);
        for (int j = 0; j < 9; ++j) {
          const double v = std::abs(f[m]->tau(j));
          if (std::isfinite(v) && v > m_.peak[m][j].value) m_.peak[m][j] = {v, smp.leg.t};
        }
      }
    }

    for (auto& method : m_.peak)
      for (Peak& pk : method)
        if (pk.value < 0.0) pk = {0.0, 0.0};  // a joint with no torque computed (legs A, B with --back-leg-only)

    return m_;
  }

  void write_files(const ThreeLegStanceResult<StanceModel>& res, const ThreeLegStanceSetup& s, const StanceModel::Params& p) const {
    struct stat st {};
    if (::stat(out_.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) throw UsageError(fmt::format("--out: '{}' exists and is not a folder", out_));
    } else if (::mkdir(out_.c_str(), 0755) != 0) {
      throw UsageError(fmt::format("--out: cannot create folder '{}': {}", out_, std::strerror(errno)));
    }
    OutputSet files(out_);  // the CSV and its three plots replace the old ones all four or not at all
    const std::string csv = files.staged(prefix_ + ".csv");
    write_csv(csv, table(res));
    const std::array<std::string, 3> bodies = plot_bodies(csv, res, s, p);
    for (std::size_t i = 0; i < bodies.size(); ++i)
      write_png(files.staged(prefix_ + plot_suffixes[i]), bodies[i], 900, 560);
    files.commit();

  }

  void print_report(const ThreeLegStanceResult<StanceModel>& res, const ThreeLegStanceSetup& s, const StanceModel::Params& p,
                    const Summary& sum, const ConstrainedCheck& check) const {
    const std::string base = out_ + "/" + prefix_;
    const double motor = max_working_torque();
    std::cout << fmt::format(
        "three-leg stance, tripod15_rt: M = {} kg, legs {}/{}/{} kg (total {:.4g} kg), links {}/{}/{} m, theta2_0 = {:.6g}, theta3: {:.6g} -> "
        "{:.6g} in {} s, {} steps\n",
        p.M, p.m1, p.m2, p.m3, res.total_mass, p.d1, p.d2, p.d3, s.theta2_0, s.theta3_0, s.theta3_1, s.duration, s.steps);
    std::cout << fmt::format("platform height z0 = {:.4f} m; support triangle h_C = {:.4f} m, A-B width {:.4f} m{}\n",
                             res.depth, res.hc, res.ab_width, s.back_leg_only ? " (back leg only)" : "");
    for (int m = 0; m < 3; ++m)
      if (!std::isnan(sum.d_range[m][0]))
        std::cout << fmt::format("  d_C ({:12s}): {:.4f} .. {:.4f} m  (d_C/h_C up to {:.3f}; friction |f_t|/f_n up to {:.3f})\n",
                                 method_names[m], sum.d_range[m][0], sum.d_range[m][1], sum.d_range[m][1] / res.hc, sum.friction[m]);
    if (sum.singular)
      std::cout << fmt::format("  {} sample(s) at a singular leg configuration (rates unbounded): no dynamic torques there\n",
                               sum.singular);
    if (sum.dynamic_outside)
      std::cout << fmt::format(
          "  full_dynamic: the CoP leaves the triangle at {} sample(s), last at t = {:.4g} s: the motion as parametrized "
          "would tip the robot there (excluded from the peaks)\n",
          sum.dynamic_outside, sum.last_outside);
    if (check.checked)
      std::cout << fmt::format(
          "  constrained dynamics with these torques, feet pinned: max relative |qdd - prescribed| = {:.2e}, |lambda - "
          "lambda| = {:.2e} ({} samples)\n",
          check.qdd, check.lambda, check.checked);
    if (std::abs(s.push) > 0 && !s.back_leg_only)
      std::cout << fmt::format(
          "  thesis eq. 3.79 leaves the platform moment of the push unbalanced: up to {:.4g} N m (f_p z0 = {:.4g})\n",
          sum.residual[0], std::abs(s.push) * res.depth);
    std::cout << fmt::format("peak |tau| per joint, N m (motor: working torque T1 <= {:.4f} N m at 12 V, stall T2 <= {:.4f} "
                             "N m, thesis Table 3.10)\n",
                             motor, max_stall_torque());
    std::cout << fmt::format("  {:12s}", "joint");
    for (const char* j : joint_names) std::cout << fmt::format(" {:>8s}", j);
    std::cout << "   max/T1\n";
    for (int m = 0; m < 3; ++m) {
      if (std::isnan(sum.d_range[m][0])) continue;
      std::cout << fmt::format("  {:12s}", method_names[m]);
      double worst = 0.0;
      for (int j = 0; j < 9; ++j) {
        const bool shown = !(s.back_leg_only && j < 6);
        std::cout << (shown ? fmt::format(" {:8.4f}", sum.peak[m][j].value) : fmt::format(" {:>8s}", "-"));
        if (shown) worst = std::fmax(worst, sum.peak[m][j].value);
      }
      std::cout << fmt::format("   {:.2f}{}\n", worst / motor, worst > motor ? "  too weak" : "");
    }
    std::cout << fmt::format("wrote {0}.csv, {0}_distance.png, {0}_angles.png, {0}_torques.png\n", base);

  }

  nlohmann::ordered_json json_summary(const ThreeLegStanceResult<StanceModel>& res, const ThreeLegStanceSetup& s,
                                      const StanceModel::Params& p, const Summary& sum, const ConstrainedCheck& check) const {
    const double motor = max_working_torque();
    nlohmann::ordered_json j;
    j["model"] = StanceModel::name;
    j["mass"] = p.M;
    j["leg_masses"] = {p.m1, p.m2, p.m3};
    j["lengths"] = {p.d1, p.d2, p.d3};
    j["total_mass"] = res.total_mass;
    j["theta2_0"] = s.theta2_0;
    j["theta3_0"] = s.theta3_0;
    j["theta3_1"] = s.theta3_1;
    j["duration"] = s.duration;
    j["steps"] = s.steps;
    j["push"] = s.push;
    j["depth"] = res.depth;
    j["hc"] = res.hc;
    j["ab_width"] = res.ab_width;
    j["back_leg_only"] = s.back_leg_only;
    j["motor_working_torque"] = motor;
    j["motor_stall_torque"] = max_stall_torque();
    nlohmann::ordered_json methods;
    for (int m = 0; m < 3; ++m) {
      if (std::isnan(sum.d_range[m][0])) continue;
      nlohmann::ordered_json mj, pk, tm;
      for (int k = 0; k < 9; ++k) {
        if (s.back_leg_only && k < 6) continue;
        pk[joint_names[k]] = sum.peak[m][k].value;
        tm[joint_names[k]] = sum.peak[m][k].time;
      }
      mj["d_C"] = {sum.d_range[m][0], sum.d_range[m][1]};
      const double r = StanceModel::param::r(p);  // the thesis' plotted d: without the platform radius
      mj["d_C_minus_r"] = {sum.d_range[m][0] - r, sum.d_range[m][1] - r};
      mj["peak_tau"] = pk;
      mj["peak_time"] = tm;
      mj["friction"] = sum.friction[m];
      mj["leg_C"] = back_leg_curve(res, m);
      mj["platform_residual"] = sum.residual[m];
      methods[method_names[m]] = mj;
    }
    j["methods"] = methods;
    j["singular_samples"] = sum.singular;
    j["dynamic_cop_outside_samples"] = sum.dynamic_outside;
    j["constrained_dynamics_check"] = {{"samples", check.checked}, {"qdd", check.qdd}, {"lambda", check.lambda}};
    return j;
  }

  /// Leg C's hip-pitch torque along the run (min, max, end, sign changes) and
  /// the smallest n_C, for method m (0 thesis, 1 full static, 2 full dynamic
  /// where its CoP is inside).
  static nlohmann::ordered_json back_leg_curve(const ThreeLegStanceResult<StanceModel>& res, int m) {
    double lo = nan, hi = nan, end = nan, n_min = nan, prev = nan, prev_t = nan;
    std::vector<double> crossings, n_crossings;
    double prev_n = nan;
    for (const auto& smp : res.samples) {
      const std::array<const StanceForces*, 3> f{&smp.thesis, &smp.full_static, &smp.full_dynamic};
      if (!f[m]->valid || (m == 2 && !f[m]->support.ok())) continue;
      const double v = f[m]->tau(7), n = f[m]->support.normal[leg_C], t = smp.leg.t;
      if (!std::isfinite(v)) continue;
      lo = std::isnan(lo) ? v : std::fmin(lo, v);
      hi = std::isnan(hi) ? v : std::fmax(hi, v);
      n_min = std::isnan(n_min) ? n : std::fmin(n_min, n);
      // a sign change between two samples, at the linear interpolation's zero
      if (!std::isnan(prev) && (prev < 0) != (v < 0) && v != prev) crossings.push_back(prev_t + (t - prev_t) * prev / (prev - v));
      if (!std::isnan(prev_n) && (prev_n < 0) != (n < 0) && n != prev_n)
        n_crossings.push_back(prev_t + (t - prev_t) * prev_n / (prev_n - n));
      prev = end = v;
      prev_n = n;
      prev_t = t;
    }
    nlohmann::ordered_json j;
    j["tau_C2_min"] = lo;
    j["tau_C2_max"] = hi;
    j["tau_C2_end"] = end;
    j["tau_C2_sign_changes"] = crossings;
    j["n_C_min"] = n_min;
    j["n_C_sign_changes"] = n_crossings;
    return j;
  }

  /// The CSV: one row per sample; an empty cell where a value is not computed (module comment).
  static CsvTable table(const ThreeLegStanceResult<StanceModel>& res) {
    CsvTable t;
    t.columns = {"t", "theta2_C", "theta3_C", "theta2d_C", "theta3d_C", "platform_x", "platform_xd", "platform_xdd", "h_C"};
    for (const char* m : method_names) {
      for (const char* c : {"d_C", "n_A", "n_B", "n_C"}) t.columns.push_back(fmt::format("{}_{}", c, m));
      for (const char* j : joint_names) t.columns.push_back(fmt::format("tau_{}_{}", j, m));
      t.columns.push_back(fmt::format("friction_{}", m));
      t.columns.push_back(fmt::format("cop_inside_{}", m));
    }
    // the whole configuration and the ground's force on each foot (whole-robot dynamics), for `tripodyn view`
    for (const char* q : StanceModel::coordinate_names) t.columns.emplace_back(q);
    for (const char* c : StanceModel::contact_names)
      for (const char* axis : {"x", "y", "z"}) t.columns.push_back(fmt::format("F_{}_{}", c, axis));
    t.empty_cell_means = "not computed at this sample: a method not run, or the rates at a singular leg configuration";
    for (const auto& smp : res.samples) {
      std::vector<double> row{smp.leg.t, smp.leg.theta2, smp.leg.theta3, smp.leg.theta2_d, smp.leg.theta3_d,
                              smp.q(0),   smp.qd(0),      smp.qdd(0),     res.hc};
      for (const StanceForces* fm : {&smp.thesis, &smp.full_static, &smp.full_dynamic}) {
        if (!fm->valid) {
          row.insert(row.end(), 4 + 9 + 2, nan);
          continue;
        }
        row.insert(row.end(), {fm->support.depth[leg_C], fm->support.normal[0], fm->support.normal[1], fm->support.normal[2]});
        for (int j = 0; j < 9; ++j) row.push_back(fm->tau(j));
        row.insert(row.end(), {fm->friction, fm->support.ok() ? 1.0 : 0.0});
      }
      for (int i = 0; i < StanceModel::nq; ++i) row.push_back(smp.q(i));
      for (int i = 0; i < 9; ++i) row.push_back(smp.full_dynamic.valid ? smp.full_dynamic.lambda(i) : nan);
      t.rows.push_back(std::move(row));
    }
    return t;
  }

  /// The gnuplot scripts of the three plots (distance, angles, torques), reading `csv`.
  std::array<std::string, 3> plot_bodies(const std::string& csv, const ThreeLegStanceResult<StanceModel>& res,
                                         const ThreeLegStanceSetup& s, const StanceModel::Params& p) const {
    const std::string caption = fmt::format(
        "M = {:g} kg, d_1/d_2/d_3 = {:g}/{:g}/{:g} m, {{/Symbol q}}_{{2_0}} = {}, {{/Symbol q}}_{{3_0}} = {}, h_C = {:.3g} m{}{}",
        p.M, p.d1, p.d2, p.d3, gnuplot_angle(s.theta2_0), gnuplot_angle(s.theta3_0), res.hc, s.push != 0 ? fmt::format(", f_p = {:g} N", s.push) : "",
        s.back_leg_only ? ", massless legs" : fmt::format(", legs {:g}/{:g}/{:g} kg", p.m1, p.m2, p.m3));
    const std::string t0 = title_.empty() ? std::string() : title_ + ": ";
    const std::string data = gnuplot_file(csv);
    // Column numbers: 9 leading columns, then per method 4 + 9 + 2.
    const auto col = [](int method, int offset) { return 10 + method * 15 + offset; };
    const std::string preamble =
        "set datafile columnheaders\nset grid\nset key outside below horizontal maxrows 3\nset xlabel 'time [s]'\n";
    std::array<std::string, 3> g{preamble, preamble, preamble};
    // 1. distance between the back foot and the CoP.
    double dmax = res.hc;
    for (const auto& smp : res.samples)
      for (const StanceForces* f : {&smp.thesis, &smp.full_static})
        if (f->valid) dmax = std::fmax(dmax, f->support.depth[leg_C]);
    auto out = std::back_inserter(g[0]);
    fmt::format_to(out, "set title {}\nset ylabel 'd_C [m]'\nset yrange [0:{}]\n",
                   gnuplot_string(t0 + "distance between the back foot and the centre of pressure\n" + caption), 1.1 * dmax);
    fmt::format_to(out, "plot {} using 1:{} with lines lw 2 title 'thesis: platform centre'", data, col(0, 0));
    // the thesis' plots of d(t) leave out the platform radius: d_1 + the leg's reach
    fmt::format_to(out, ", '' using 1:(${} - {}) with lines lw 2 dt 5 lc 1 title 'the thesis plots d - r = d_1 + reach (r = {:g} m)'",
                   col(0, 0), StanceModel::param::r(p), StanceModel::param::r(p));
    if (!s.back_leg_only)
      fmt::format_to(out,
                     ", '' using 1:{} with lines lw 2 dt 2 title 'full model, static (ZMP)', '' using "
                     "1:(${} > 0 ? ${} : 1/0) with lines lw 1 dt 3 title 'full model, dynamic'",
                     col(1, 0), col(2, 14), col(2, 0));
    fmt::format_to(out, ", {} with lines lc 'black' dt 4 title 'h_C: side A-B'\n", res.hc);
    // 2. angles of the back leg.
    out = std::back_inserter(g[1]);
    fmt::format_to(out, "set title {}\nset ylabel 'angle [rad]'\n",
                   gnuplot_string(t0 + "angles of the back leg C (eq. 3.43-3.46)\n" + caption));
    fmt::format_to(out, "set ytics ('0' 0, '{{/Symbol p}}/12' pi/12, '{{/Symbol p}}/6' pi/6, '{{/Symbol p}}/4' pi/4, "
                        "'{{/Symbol p}}/3' pi/3, '5{{/Symbol p}}/12' 5*pi/12, '{{/Symbol p}}/2' pi/2)\nset yrange [0:pi/2]\n");
    fmt::format_to(out, "plot {} using 1:2 with lines lw 2 title '{{/Symbol q}}_2', '' using 1:3 with "
                        "lines lw 2 title '{{/Symbol q}}_3'\n",
                   data);
    // 3. torques of the back leg, with the motors' working torque.
    // y range: the plotted torques (dynamic ones where the CoP is inside) and the motor line(s).
    double lo = 0.0, hi = 0.0;
    for (const auto& smp : res.samples)
      for (const StanceForces* f : {&smp.thesis, &smp.full_static, &smp.full_dynamic}) {
        if (!f->valid || (f == &smp.full_dynamic && !f->support.ok())) continue;
        for (int j : {7, 8})
          if (std::isfinite(f->tau(j))) {
            lo = std::fmin(lo, f->tau(j));
            hi = std::fmax(hi, f->tau(j));
          }
      }
    const double motor = max_working_torque();
    if (hi > 0.0) hi = std::fmax(hi, motor);
    if (lo < 0.0) lo = std::fmin(lo, -motor);
    const double pad = 0.08 * (hi - lo);
    hi += pad;
    lo -= lo < 0.0 ? pad : 0.0;
    out = std::back_inserter(g[2]);
    fmt::format_to(out, "set title {}\nset ylabel 'torque [N m]'\nset yrange [{}:{}]\n",
                   gnuplot_string(t0 + "torques of the back leg C\n" + caption), lo, hi);
    fmt::format_to(out, "plot {0} using 1:{1} with lines lw 2 lc 1 title 'thesis {{/Symbol t}}_2', '' "
                        "using 1:{2} with lines lw 2 lc 2 title 'thesis {{/Symbol t}}_3'",
                   data, col(0, 4 + 7), col(0, 4 + 8));
    if (!s.back_leg_only)  // the dynamic curves wide and light under the dashed static ones, so both stay visible
      fmt::format_to(out,
                     ", '' using 1:(${} > 0 ? ${} : 1/0) with lines lw 7 lc rgb '#d9b3f0' title 'full dynamic {{/Symbol t}}_2', '' "
                     "using 1:(${} > 0 ? ${} : 1/0) with lines lw 7 lc rgb '#a8e6cf' title 'full dynamic {{/Symbol t}}_3', '' "
                     "using 1:{} with lines lw 2 dt 2 lc 1 title 'full static {{/Symbol t}}_2', '' "
                     "using 1:{} with lines lw 2 dt 2 lc 2 title 'full static {{/Symbol t}}_3'",
                     col(2, 14), col(2, 4 + 7), col(2, 14), col(2, 4 + 8), col(1, 4 + 7), col(1, 4 + 8));
    fmt::format_to(out, ", {0} with lines lc 'black' dt 4 title 'motor T1 = {0:.3f} N m (12 V, Table 3.10)', -{0} with "
                        "lines lc 'black' dt 4 notitle\n",
                   motor);
    return g;
  }

  CLI::App* app_ = nullptr;
  CLI::App* three_ = nullptr;
  std::string theta2_0_ = "pi/6", theta3_0_ = "pi/3", theta3_1_ = "pi/6", duration_ = "2", steps_ = "10000";
  std::string mass_ = "1", leg_masses_ = "0.1,0.5,0.5", lengths_ = "0.1,0.4,0.4", push_ = "0", hc_, ab_width_, knee_ = "up", title_;
  std::string prefix_ = "three_leg", out_;
  bool back_leg_only_ = false, allow_pull_ = false, json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_torques_command(CLI::App& parent) { return std::make_unique<TorquesCommand>(parent); }

}  // namespace tripodyn::cli
