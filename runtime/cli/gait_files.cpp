// The files of `tripodyn gait --out DIR` (gait_report.hpp): the CSV of one
// step of the periodic orbit and its three plots, written as one set.

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "cli_common.hpp"
#include "gait_report.hpp"
#include "output_set.hpp"
#include "plot_output.hpp"
#include "tripodyn/analysis/motor_table.hpp"
#include "tripodyn/gait/prototype_joint_limits.hpp"

namespace tripodyn::cli {

namespace {

constexpr const char* foot_letters[3] = {"A", "B", "C"};
constexpr const char* leg_joint_names[3] = {"hip yaw", "hip pitch", "knee"};

// CSV columns (1-based, as gnuplot counts): t, mode, q1..q15, qd1..qd15, tau1..tau15, normal force and friction
// ratio of feet A, B, C.
constexpr int col_q = 3, col_qd = col_q + 15, col_tau = col_qd + 15, col_normal = col_tau + 15, col_ratio = col_normal + 3;

CsvTable gait_table(const GaitReport& r) {
  CsvTable t;
  t.columns = {"t", "mode"};
  for (const char* v : {"q", "qd", "tau"})
    for (int i = 1; i <= 15; ++i) t.columns.push_back(fmt::format("{}{}", v, i));
  for (const char* f : foot_letters) t.columns.push_back(fmt::format("normal_force_{}", f));
  for (const char* f : foot_letters) t.columns.push_back(fmt::format("friction_ratio_{}", f));
  t.empty_cell_means = "the foot is off the ground (or lifting off at this sample)";
  for (const GaitSample& s : r.samples) {
    std::vector<double> row{s.t, static_cast<double>(s.mode)};
    for (const auto* a : {&s.q, &s.qd, &s.tau}) row.insert(row.end(), a->begin(), a->end());
    row.insert(row.end(), s.normal_force.begin(), s.normal_force.end());
    row.insert(row.end(), s.friction_ratio.begin(), s.friction_ratio.end());
    t.rows.push_back(std::move(row));
  }
  return t;
}

/// Vertical lines at the events, labelled.
std::string event_marks(const GaitReport& r) {
  std::string s;
  for (const GaitEvent& e : r.events)
    s += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead dt 3 lc 'gray40'\n"
                     "set label {1} at {0},graph 0.97 right rotate by 90 font ',9' tc 'gray40'\n",
                     e.t, gnuplot_string(e.kind));
  return s;
}

std::string tilt_plot(const GaitReport& r, const std::string& csv) {
  const GaitSample& first = r.samples.front();
  const std::size_t last = r.samples.size() - 1;
  std::string s = fmt::format(
      "set datafile columnheaders\nset title {}\nset grid\nset key outside below\nset xlabel {}\nset ylabel {}\n",
      gnuplot_string(fmt::format("{}: {} in the (tilt, tilt rate) plane\n"
                                 "tilt = platform pitch q5 (about the A-B foot line in the swing), period {:.4f} s",
                                 r.robot,
                                 r.cycle_steps > 1 ? fmt::format("the {} steps of the travelling gait", r.cycle_steps)
                                                   : std::string("one step of the periodic gait"),
                                 r.period)),
      gnuplot_string("tilt q5 [rad]"), gnuplot_string("tilt rate dq5/dt [rad/s]"));
  // the impact (rate jump at the touchdown's tilt) and the relabelling that maps its state onto the section's
  s += fmt::format("set arrow from {0},{1} to {0},{2} lw 2 lc 'red'\n", r.touchdown_pitch, r.touchdown_pitch_rate_before,
                   r.touchdown_pitch_rate_after);
  s += fmt::format("set arrow from {},{} to {},{} dt 2 lc 'dark-green'\n", r.touchdown_pitch, r.touchdown_pitch_rate_after,
                   first.q[4], first.qd[4]);
  // one line a step: the travelling gait's next step starts at the section, not where the last one landed
  const std::string data = gnuplot_file(csv);
  std::string steps;
  const std::vector<std::size_t>& starts = r.step_first_sample;
  for (std::size_t k = 0; k < std::max<std::size_t>(starts.size(), 1); ++k) {
    const std::size_t from = starts.empty() ? 0 : starts[k], to = k + 1 < starts.size() ? starts[k + 1] - 1 : last;
    steps += fmt::format("{} using {}:{} every ::{}::{} with lines lw 2 lc 'blue' {}, ", k == 0 ? data : "''",
                         col_q + 4, col_qd + 4, from, to,
                         k == 0 ? "title 'section to touchdown (three-leg stance, then two)'" : "notitle");
  }
  s += fmt::format(
      "plot {4}"
      "'' using {1}:{2} every ::0::0 with points pt 7 ps 2 lc 'black' title 'the section (just after the touchdown, relabelled)', "
      "'' using {1}:{2} every ::{3}::{3} with points pt 5 ps 1.5 lc 'red' title 'touchdown; the red arrow: the impact', "
      "NaN with lines dt 2 lc 'dark-green' title 'relabelling (A, B, C) <- (B, C, A): back to the section'\n",
      data, col_q + 4, col_qd + 4, last, steps);
  return s;
}

std::string torque_plot(const GaitReport& r, const std::string& csv) {
  const double motor = analysis::max_working_torque(), effort = gait::prototype_joint_limits[0].effort;
  std::string s = fmt::format(
      "set datafile columnheaders\nset title {}\nset grid\nset key outside below horizontal maxrows 4\nset logscale y\n"
      "set xlabel 'time [s]'\nset ylabel {}\n",
      gnuplot_string(fmt::format("{}: joint torques along the gait against the motors\n"
                                 "largest {:.2f} N m = {:.1f} x Table 3.10's working torque (no gear ratio given)",
                                 r.robot, r.max_joint_torque, r.motor_limit_ratio)),
      gnuplot_string("|tau| [N m]"));
  s += fmt::format("set yrange [{}:{}]\n", 1e-3, 2.0 * std::max(r.max_joint_torque, effort));
  s += event_marks(r);
  const std::string data = gnuplot_file(csv);
  s += "plot ";
  for (int leg = 0; leg < 3; ++leg)
    for (int j = 0; j < 3; ++j) {
      const int c = col_tau + 6 + 3 * leg + j;
      s += fmt::format("{}{} using 1:(abs(${}) > 0 ? abs(${}) : 1/0) with lines lw {} lc {} dt {} title {}, ",
                       leg + j == 0 ? "" : "'' ", leg + j == 0 ? data : "", c, c, leg == 2 ? 2 : 1, j + 1, leg + 1,
                       gnuplot_string(fmt::format("{} {}", foot_letters[leg], leg_joint_names[j])));
    }
  s += fmt::format("{} with lines lw 3 lc 'red' title {}, {} with lines lw 2 dt 4 lc 'black' title {}\n", motor,
                   gnuplot_string(fmt::format("motor, Table 3.10 T1 at 12 V ({:.3f} N m)", motor)), effort,
                   gnuplot_string(fmt::format("prototype.urdf effort ({:g} N m)", effort)));
  return s;
}

std::string feet_plot(const GaitReport& r, const std::string& csv) {
  const std::string data = gnuplot_file(csv);
  std::string s = "set datafile columnheaders\nset multiplot layout 2,1\nset grid\nset key outside right\nset xlabel 'time [s]'\n";
  s += fmt::format("set title {}\nset ylabel {}\n",
                   gnuplot_string(fmt::format("{}: the ground's normal force on each stance foot (smallest {:.2f} N)",
                                              r.robot, r.min_normal_force_all)),
                   gnuplot_string("lambda_n [N]"));
  s += event_marks(r);
  s += fmt::format("plot {} using 1:{} with lines lw 2 title 'foot A', '' using 1:{} with lines lw 2 title 'foot B', "
                   "'' using 1:{} with lines lw 2 title 'foot C', 0 with lines lc 'black' notitle\n",
                   data, col_normal, col_normal + 1, col_normal + 2);
  s += fmt::format("set title {}\nset ylabel {}\n",
                   gnuplot_string(fmt::format("friction ratio |lambda_t| / lambda_n each foot needs (largest {:.2f}: mu >= that)",
                                              r.max_friction_ratio_all)),
                   gnuplot_string("|lambda_t| / lambda_n"));
  s += fmt::format("plot {} using 1:{} with lines lw 2 title 'foot A', '' using 1:{} with lines lw 2 title 'foot B', "
                   "'' using 1:{} with lines lw 2 title 'foot C', 1 with lines dt 4 lc 'black' title 'mu = 1'\n",
                   data, col_ratio, col_ratio + 1, col_ratio + 2);
  return s + "unset multiplot\n";
}

}  // namespace

std::vector<std::string> write_gait_files(const GaitReport& r, const std::string& dir, const std::string& prefix) {
  if (!r.found || r.samples.empty()) throw RuntimeFailure("gait: no orbit to write (the step from the fixed point failed)");
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw UsageError(fmt::format("--out: '{}' exists and is not a folder", dir));
  } else if (::mkdir(dir.c_str(), 0755) != 0) {
    throw UsageError(fmt::format("--out: cannot create folder '{}': {}", dir, std::strerror(errno)));
  }
  OutputSet files(dir);  // the CSV and its plots replace the old ones all together or not at all
  const std::string csv = files.staged(prefix + ".csv");
  write_csv(csv, gait_table(r));
  write_png(files.staged(prefix + "_tilt.png"), tilt_plot(r, csv), 900, 650);
  write_png(files.staged(prefix + "_torques.png"), torque_plot(r, csv), 1000, 700);
  write_png(files.staged(prefix + "_feet.png"), feet_plot(r, csv), 1000, 800);
  files.commit();
  const std::string base = dir + "/" + prefix;
  return {base + ".csv", base + "_tilt.png", base + "_torques.png", base + "_feet.png"};
}

}  // namespace tripodyn::cli
