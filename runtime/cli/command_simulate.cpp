// tripodyn simulate MODEL --q0 .. [--qd0 ..] --t T [--dt DT] [--integrator euler|rk4|dopri5]
//                   [--force ..] [--rtol R] [--atol A] [--max-step H] [--pivot-tol P]
//                   [--param NAME=VALUE].. --out FILE
//
// Integrates the forward dynamics (runtime simulate.hpp, Boost.Odeint) and
// writes a CSV `t,<q names>,<qd names>,energy` (velocity columns `qd_<name>`,
// energy = K + P), one row per output time k*dt from 0 to T. The file is
// written to a temporary in the same folder and renamed at the end. If the
// runtime stops at a singular state, the rows before it are kept, stderr
// says when and why, and the exit code is 3. `--out -` writes the CSV to
// standard output as the run goes (the runtime observes only confirmed
// samples, so no row is ever taken back).

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "model_registry.hpp"

namespace tripodyn::cli {

namespace {

// Bounds on what one run may write: a typo in --t or --dt must not fill the disk.
constexpr double max_rows = 5e7;
constexpr double max_output_bytes = 1024.0 * 1024.0 * 1024.0;  // 1 GiB
/// A CSV row's longest length: 2 nq + 2 numbers of at most 24 characters and their separators.
constexpr double max_row_bytes(int nq) { return (2.0 * nq + 2.0) * 25.0; }

class SimulateCommand final : public Command {
 public:
  explicit SimulateCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("simulate", "Integrate the forward dynamics and write a CSV trajectory");
    app_->footer(
        "CSV: header t,<q names>,qd_<q names>,energy; one row per output time k*dt, energy = K + P (with --force\n"
        "the conserved quantity is K + P - force.q). Written atomically (temporary + rename). A singular or\n"
        "non-finite state stops the run: the rows before it are kept, stderr says when and why, exit code 3.");
    app_->add_option("model", model_, "Model name (see tripodyn list)")->type_name("MODEL")->required();
    app_->add_option("--q0", q0_, "Initial coordinates, comma-separated (nq values)")
        ->type_name("V1,V2,..")
        ->required();
    qd0_opt_ = app_->add_option("--qd0", qd0_, "Initial velocities (default zeros)")->type_name("V1,V2,..");
    app_->add_option("--t", t_, "End time, s (start at 0)")->type_name("NUM")->required();
    app_->add_option("--dt", dt_, "Step (euler, rk4) and output interval (all), s")
        ->type_name("NUM")
        ->capture_default_str();
    app_->add_option("--integrator", integrator_, "euler | rk4 | dopri5 (adaptive)")
        ->type_name("NAME")
        ->capture_default_str();
    force_opt_ = app_->add_option("--force", force_, "Constant generalized force, comma-separated (default zeros)")
                     ->type_name("V1,V2,..");
    app_->add_option("--rtol", rtol_, "dopri5 relative tolerance")->type_name("NUM")->capture_default_str();
    app_->add_option("--atol", atol_, "dopri5 absolute tolerance")->type_name("NUM")->capture_default_str();
    app_->add_option("--max-step", max_step_, "dopri5 largest step, s (0: no limit)")
        ->type_name("NUM")
        ->capture_default_str();
    app_->add_option("--max-steps", max_steps_, "Most integrator steps the run may take (exit 3 beyond)")
        ->type_name("N")
        ->capture_default_str();
    app_->add_option("--pivot-tol", pivot_tol_,
                     "A pivot d_k of D at or below this times D_kk (or a D_kk below this times its initial value) "
                     "is a singular configuration")
        ->type_name("NUM")
        ->capture_default_str();
    add_parameter_option(*app_, params_);
    app_->add_option("--out", out_, "Output CSV file ('-': standard output)")->type_name("FILE")->required();
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const Model& m = find_model(model_);
    const ParameterValues p = parse_parameters(m, params_);
    const SimulationRequest req = request(m);
    if (options_only()) return exit_ok;
    return simulate_and_write(m, p, req);
  }

 private:
  /// The run the options ask for, every bound checked (the time and memory it implies, refused up front).
  SimulationRequest request(const Model& m) const {
    SimulationRequest req;
    req.q0 = m.parse_coordinates(q0_, "--q0");
    req.qd0 = qd0_opt_->count() == 0 ? Eigen::VectorXd::Zero(m.nq()) : m.parse_coordinates(qd0_, "--qd0");
    req.tau = force_opt_->count() == 0 ? Eigen::VectorXd::Zero(m.nq()) : m.parse_coordinates(force_, "--force");
    SimulationOptions& o = req.options;
    req.t_end = parse_number(t_, "--t");
    o.dt = parse_number(dt_, "--dt");
    o.rel_tol = parse_number(rtol_, "--rtol");
    o.abs_tol = parse_number(atol_, "--atol");
    o.max_step = parse_number(max_step_, "--max-step");
    o.relative_pivot_tolerance = parse_number(pivot_tol_, "--pivot-tol");
    if (!(req.t_end > 0.0)) throw UsageError(fmt::format("--t: the end time must be > 0, got {}", t_));
    if (!(o.dt > 0.0)) throw UsageError(fmt::format("--dt: the step must be > 0, got {}", dt_));
    if (req.t_end / o.dt > max_rows)
      throw UsageError(
          fmt::format("--t/--dt: {} / {} would write more than {:g} rows; use a larger --dt", t_, dt_, max_rows));
    if (const double bytes = (req.t_end / o.dt + 1.0) * max_row_bytes(m.nq()); bytes > max_output_bytes)
      throw UsageError(fmt::format("--t/--dt: {} / {} = {:.3g} rows of {} would write up to {:.3g} GB (the limit is "
                                   "{:.3g} GB); use a larger --dt or a shorter --t",
                                   t_, dt_, req.t_end / o.dt + 1.0, m.name(), bytes / 1e9, max_output_bytes / 1e9));
    {
      const double n = parse_number(max_steps_, "--max-steps");
      if (!(n >= 1.0 && n <= 1e12 && n == std::floor(n)))
        throw UsageError(fmt::format("--max-steps: must be a whole number in [1, 1e12], got {}", max_steps_));
      o.max_steps = static_cast<std::size_t>(n);
    }
    if (!(o.rel_tol >= min_relative_tolerance))
      throw UsageError(fmt::format("--rtol: must be >= {:g} (double precision cannot honour less), got {}",
                                   min_relative_tolerance, rtol_));
    if (!(o.abs_tol > 0.0)) throw UsageError(fmt::format("--atol: must be > 0, got {}", atol_));
    if (!(o.relative_pivot_tolerance > 0.0 && o.relative_pivot_tolerance < 1.0))
      throw UsageError(fmt::format("--pivot-tol: must be in (0, 1), got {}", pivot_tol_));
    if (!(o.max_step >= 0.0)) throw UsageError(fmt::format("--max-step: must be >= 0, got {}", max_step_));
    if (o.max_step > 0.0 && req.t_end / o.max_step > static_cast<double>(o.max_steps))
      throw UsageError(fmt::format("--max-step: {} s over --t {} s needs at least {:.3g} steps, more than --max-steps {}",
                                   max_step_, t_, req.t_end / o.max_step, o.max_steps));

    const std::optional<Integrator> integrator = integrator_from_string(integrator_);
    if (!integrator)
      throw UsageError(
          fmt::format("--integrator: unknown integrator '{}' (expected euler, rk4 or dopri5)", integrator_));
    o.integrator = *integrator;
    if (o.integrator != Integrator::dopri5 && req.t_end / o.dt > static_cast<double>(o.max_steps))
      throw UsageError(fmt::format("--dt: {:.3g} fixed steps over --t {} s are more than --max-steps {}",
                                   req.t_end / o.dt, t_, o.max_steps));
    return req;
  }

  /// Integrates, writing each confirmed row as it comes (the file atomically), and reports how the run ended.
  int simulate_and_write(const Model& m, const ParameterValues& p, const SimulationRequest& req) const {
    // Open the output before integrating: a bad path is a usage error. The
    // runtime gives the observer only confirmed samples (strictly before a
    // stop event), so every row written is final.
    std::optional<AtomicFile> file;
    if (out_ != "-") file.emplace(out_);
    std::FILE* sink = file ? file->stream() : stdout;
    const auto put = [&](const std::string& s) {
      if (std::fwrite(s.data(), 1, s.size(), sink) != s.size())
        throw std::runtime_error(fmt::format("cannot write the trajectory: {}", std::strerror(errno)));
    };

    const auto names = m.coordinate_names();
    std::string header = "t";
    for (const auto& n : names) header += "," + n;
    for (const auto& n : names) header += ",qd_" + n;
    put(header + ",energy\n");

    std::size_t n_rows = 0;
    double t_last_row = 0.0;
    const int nq = m.nq();
    std::string line;
    const auto observe = [&](double t, const double* q, const double* qd, double energy) {
      line.clear();
      fmt::format_to(std::back_inserter(line), "{}", t);
      for (int k = 0; k < nq; ++k) fmt::format_to(std::back_inserter(line), ",{}", q[k]);
      for (int k = 0; k < nq; ++k) fmt::format_to(std::back_inserter(line), ",{}", qd[k]);
      fmt::format_to(std::back_inserter(line), ",{}\n", energy);
      put(line);
      ++n_rows;
      t_last_row = t;
    };
    const SimulationOutcome r = m.simulate(p, req, observe);
    if (r.invalid_argument) throw UsageError(r.reason);

    if (file)
      file->commit();
    else if (std::fflush(stdout) != 0)
      throw std::runtime_error("cannot write to standard output");
    const std::string where = file ? out_ : std::string("standard output");

    if (!r.ok) {
      std::string why = r.reason;
      if (r.pivot_index >= 0 && r.pivot_index < nq)
        why += fmt::format("; failing pivot: coordinate {} (q[{}])", names[static_cast<std::size_t>(r.pivot_index)],
                           r.pivot_index);
      std::cerr << fmt::format(
          "tripodyn simulate: stopped at t = {:.6g} s: {}; last good state at t = {:.6g} s; kept {} rows{} in {}\n",
          r.t_event, why, r.t_last_good, n_rows, n_rows ? fmt::format(" (t = 0 .. {:.6g})", t_last_row) : std::string(),
          where);
      return exit_runtime;
    }
    if (file)
      std::cout << fmt::format("wrote {} rows (t = 0 .. {:g} s, {}, {} steps) to {}\n", n_rows, req.t_end, integrator_,
                               r.steps, out_);
    return exit_ok;
  }

  CLI::App* app_ = nullptr;
  CLI::Option* qd0_opt_ = nullptr;
  CLI::Option* force_opt_ = nullptr;
  std::string model_, q0_, qd0_, force_, out_;
  // Defaults: the runtime's own (SimulationOptions), shown in --help.
  static inline const SimulationOptions defaults_{};
  std::string t_, dt_ = fmt::format("{}", defaults_.dt), integrator_ = to_string(defaults_.integrator),
                  rtol_ = fmt::format("{}", defaults_.rel_tol), atol_ = fmt::format("{}", defaults_.abs_tol),
                  max_step_ = fmt::format("{}", defaults_.max_step),
                  pivot_tol_ = fmt::format("{}", defaults_.relative_pivot_tolerance),
                  max_steps_ = fmt::format("{}", defaults_.max_steps);
  std::vector<std::string> params_;
};

}  // namespace

std::unique_ptr<Command> make_simulate_command(CLI::App& parent) { return std::make_unique<SimulateCommand>(parent); }

}  // namespace tripodyn::cli
