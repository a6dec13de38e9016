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
// standard output at the end of the run.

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

constexpr double max_rows = 5e7;

struct RowScan {
  long cut = -1;  ///< byte offset of the first row at or past t_keep, -1 if none
  std::size_t kept = 0;
  double last_t = 0.0;
};

/// Reads a CSV (header, then rows starting with t) from `in`, copying the
/// header and the rows with t < t_keep to `copy` if not null.
RowScan scan_rows(std::FILE* in, double t_keep, std::FILE* copy) {
  RowScan scan;
  char* buf = nullptr;
  std::size_t cap = 0;
  long offset = 0;
  bool header = true;
  for (ssize_t n; (n = ::getline(&buf, &cap, in)) > 0; offset += static_cast<long>(n)) {
    if (!header) {
      const double t = std::strtod(buf, nullptr);
      if (!(t < t_keep)) {
        scan.cut = offset;
        break;
      }
      ++scan.kept;
      scan.last_t = t;
    }
    header = false;
    if (copy && std::fwrite(buf, 1, static_cast<std::size_t>(n), copy) != static_cast<std::size_t>(n)) {
      std::free(buf);
      throw std::runtime_error("cannot write to standard output");
    }
  }
  std::free(buf);
  return scan;
}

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
    app_->add_option("--pivot-tol", pivot_tol_,
                     "A pivot of D at or below this times max D_ii is a singular configuration")
        ->type_name("NUM")
        ->capture_default_str();
    app_->add_option("--param", params_, "Runtime parameter NAME=VALUE (repeatable)")
        ->type_name("NAME=VALUE")
        ->allow_extra_args(false);
    app_->add_option("--out", out_, "Output CSV file ('-': standard output)")->type_name("FILE")->required();
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const Model& m = find_model(model_);
    const ParameterValues p = parse_parameters(m, params_);
    SimulationRequest req;
    req.q0 = m.parse_coordinates(q0_, "--q0");
    req.qd0 = qd0_opt_->count() == 0 ? Eigen::VectorXd::Zero(m.nq()) : m.parse_coordinates(qd0_, "--qd0");
    req.tau = force_opt_->count() == 0 ? Eigen::VectorXd::Zero(m.nq()) : m.parse_coordinates(force_, "--force");
    req.t_end = parse_number(t_, "--t");
    req.dt = parse_number(dt_, "--dt");
    req.rel_tol = parse_number(rtol_, "--rtol");
    req.abs_tol = parse_number(atol_, "--atol");
    req.max_step = parse_number(max_step_, "--max-step");
    req.pivot_tolerance = parse_number(pivot_tol_, "--pivot-tol");
    if (!(req.t_end > 0.0)) throw UsageError(fmt::format("--t: the end time must be > 0, got {}", t_));
    if (!(req.dt > 0.0)) throw UsageError(fmt::format("--dt: the step must be > 0, got {}", dt_));
    if (req.t_end / req.dt > max_rows)
      throw UsageError(
          fmt::format("--t/--dt: {} / {} would write more than {:g} rows; use a larger --dt", t_, dt_, max_rows));
    if (!(req.rel_tol > 0.0)) throw UsageError(fmt::format("--rtol: must be > 0, got {}", rtol_));
    if (!(req.abs_tol > 0.0)) throw UsageError(fmt::format("--atol: must be > 0, got {}", atol_));
    if (!(req.pivot_tolerance > 0.0 && req.pivot_tolerance < 1.0))
      throw UsageError(fmt::format("--pivot-tol: must be in (0, 1), got {}", pivot_tol_));
    if (!(req.max_step >= 0.0)) throw UsageError(fmt::format("--max-step: must be >= 0, got {}", max_step_));
    if (integrator_ == "euler")
      req.integrator = IntegratorKind::euler;
    else if (integrator_ == "rk4")
      req.integrator = IntegratorKind::rk4;
    else if (integrator_ == "dopri5")
      req.integrator = IntegratorKind::dopri5;
    else
      throw UsageError(
          fmt::format("--integrator: unknown integrator '{}' (expected euler, rk4 or dopri5)", integrator_));

    // Open the output before integrating: a bad path is a usage error.
    // Standard output gets the rows through an anonymous temporary, so that
    // rows at or past a stop event can be dropped there as well.
    std::optional<AtomicFile> file;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> spool(nullptr, &std::fclose);
    if (out_ != "-") {
      file.emplace(out_);
    } else {
      spool.reset(std::tmpfile());
      if (!spool) throw std::runtime_error("cannot create a temporary file for standard output");
    }
    std::FILE* sink = file ? file->stream() : spool.get();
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

    // Keep only the rows strictly before a stop event: the runtime may have
    // observed outputs past an event that it found by zooming in. The rows
    // are re-read from the temporary (no per-row bookkeeping).
    const double t_keep = r.ok ? std::numeric_limits<double>::infinity() : r.t_event;
    if (file) {
      if (!r.ok) {
        file->flush();
        std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file->temp_path().c_str(), "rb"), &std::fclose);
        if (!in) throw std::runtime_error(fmt::format("cannot read back {}", file->temp_path()));
        const RowScan scan = scan_rows(in.get(), t_keep, nullptr);
        if (scan.cut >= 0) file->truncate(scan.cut);
        n_rows = scan.kept;
        t_last_row = scan.last_t;
      }
      file->commit();
    } else {
      if (std::fflush(spool.get()) != 0 || std::fseek(spool.get(), 0, SEEK_SET) != 0)
        throw std::runtime_error("cannot read back the temporary file");
      const RowScan scan = scan_rows(spool.get(), t_keep, stdout);
      if (std::fflush(stdout) != 0) throw std::runtime_error("cannot write to standard output");
      n_rows = scan.kept;
      t_last_row = scan.last_t;
    }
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

 private:
  CLI::App* app_ = nullptr;
  CLI::Option* qd0_opt_ = nullptr;
  CLI::Option* force_opt_ = nullptr;
  std::string model_, q0_, qd0_, force_, out_;
  std::string t_, dt_ = "1e-3", integrator_ = "dopri5", rtol_ = "1e-10", atol_ = "1e-10", max_step_ = "0",
                  pivot_tol_ = "1e-8";
  std::vector<std::string> params_;
};

}  // namespace

std::unique_ptr<Command> make_simulate_command(CLI::App& parent) { return std::make_unique<SimulateCommand>(parent); }

}  // namespace tripodyn::cli
