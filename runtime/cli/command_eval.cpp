// tripodyn eval MODEL --q .. [--qd ..] [--qdd ..] [--param NAME=VALUE].. [--json]
//
// The JSON is a contract:
//   {"model", "q", "qd", "qdd", "D", "C", "Cqd", "g", "tau", "kinetic", "potential",
//    "contacts": {NAME: {"p", "J", "Jdot_qd"}}}
// with matrices as arrays of rows (the generated arrays are column-major;
// the registry hands out (row, column)-indexed Eigen matrices) and every
// number at full double precision (shortest round-trip form).

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli_common.hpp"
#include "model_registry.hpp"

namespace tripodyn::cli {

namespace {

void print_vector_row(std::string_view label, const Eigen::VectorXd& v) {
  std::string s = fmt::format("  {:<9}", label);
  for (Eigen::Index i = 0; i < v.size(); ++i) s += fmt_num(v(i));
  std::cout << s << "\n";
}

void print_matrix(std::string_view label, const Eigen::MatrixXd& m, const std::vector<std::string>& row_names) {
  std::cout << fmt::format("  {} ({} x {}):\n", label, m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::string s = fmt::format("    {:<7}", row_names.at(static_cast<std::size_t>(i)));
    for (Eigen::Index j = 0; j < m.cols(); ++j) s += fmt_num(m(i, j));
    std::cout << s << "\n";
  }
}

class EvalCommand final : public Command {
 public:
  explicit EvalCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("eval",
                                 "Evaluate D, C, C qd, g, tau = D qdd + C qd + g, energies and contacts at one state");
    app_->add_option("model", model_, "Model name (see tripodyn list)")->type_name("MODEL")->required();
    app_->add_option("--q", q_, "Coordinates, comma-separated (nq values)")->type_name("V1,V2,..")->required();
    qd_opt_ = app_->add_option("--qd", qd_, "Velocities (default zeros)")->type_name("V1,V2,..");
    qdd_opt_ = app_->add_option("--qdd", qdd_, "Accelerations (default zeros)")->type_name("V1,V2,..");
    add_parameter_option(*app_, params_);
    app_->add_flag("--json", json_, "Print JSON (the documented contract) instead of a table");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const Model& m = find_model(model_);
    const ParameterValues p = parse_parameters(m, params_);
    const Eigen::VectorXd q = m.parse_coordinates(q_, "--q");
    const Eigen::VectorXd qd = qd_opt_->count() == 0 ? Eigen::VectorXd::Zero(m.nq()) : m.parse_coordinates(qd_, "--qd");
    const Eigen::VectorXd qdd =
        qdd_opt_->count() == 0 ? Eigen::VectorXd::Zero(m.nq()) : m.parse_coordinates(qdd_, "--qdd");
    const EvalResult r = m.eval(p, q, qd, qdd);

    {
      nlohmann::ordered_json j;
      j["model"] = std::string(m.name());
      j["q"] = to_json(q);
      j["qd"] = to_json(qd);
      j["qdd"] = to_json(qdd);
      j["D"] = to_json_rows(r.D);
      j["C"] = to_json_rows(r.C);
      j["Cqd"] = to_json(r.Cqd);
      j["g"] = to_json(r.g);
      j["tau"] = to_json(r.tau);
      j["kinetic"] = r.kinetic;
      j["potential"] = r.potential;
      j["contacts"] = nlohmann::ordered_json::object();
      for (const auto& c : r.contacts) {
        nlohmann::ordered_json cj;
        cj["p"] = to_json(c.p);
        cj["J"] = to_json_rows(c.J);
        cj["Jdot_qd"] = to_json(c.jdot_qd);
        j["contacts"][c.name] = std::move(cj);
      }
      // the table and the JSON show the same numbers: neither is written when one is not finite
      require_finite(j, fmt::format("eval {}", m.name()));
      if (json_) {
        std::cout << j.dump() << "\n";
        return exit_ok;
      }
    }

    const auto names = m.coordinate_names();
    std::cout << fmt::format("model {} (nq = {})\n", m.name(), m.nq());
    std::string head = fmt::format("  {:<9}", "");
    for (const auto& n : names) head += fmt::format("{:>14}", n);
    std::cout << head << "\n";
    print_vector_row("q", q);
    print_vector_row("qd", qd);
    print_vector_row("qdd", qdd);
    print_vector_row("C qd", r.Cqd);
    print_vector_row("g", r.g);
    print_vector_row("tau", r.tau);
    print_matrix("D", r.D, names);
    print_matrix("C", r.C, names);
    std::cout << fmt::format("  kinetic   {:.17g}\n  potential {:.17g}\n", r.kinetic, r.potential);
    for (const auto& c : r.contacts) {
      std::cout << fmt::format("  contact {}:\n", c.name);
      std::cout << fmt::format("    {:<7}{}{}{}\n", "", fmt::format("{:>14}", "x"), fmt::format("{:>14}", "y"),
                               fmt::format("{:>14}", "z"));
      std::cout << fmt::format("    {:<7}{}{}{}\n", "p", fmt_num(c.p(0)), fmt_num(c.p(1)), fmt_num(c.p(2)));
      std::cout << fmt::format("    {:<7}{}{}{}\n", "Jdot_qd", fmt_num(c.jdot_qd(0)), fmt_num(c.jdot_qd(1)),
                               fmt_num(c.jdot_qd(2)));
      std::string jh = fmt::format("    J {:<5}", "");
      for (const auto& n : names) jh += fmt::format("{:>14}", n);
      std::cout << jh << "\n";
      const char* axes[] = {"x", "y", "z"};
      for (int i = 0; i < 3; ++i) {
        std::string s = fmt::format("    {:<7}", axes[i]);
        for (Eigen::Index j = 0; j < c.J.cols(); ++j) s += fmt_num(c.J(i, j));
        std::cout << s << "\n";
      }
    }
    return exit_ok;
  }

 private:
  CLI::App* app_ = nullptr;
  CLI::Option* qd_opt_ = nullptr;
  CLI::Option* qdd_opt_ = nullptr;
  std::string model_, q_, qd_, qdd_;
  std::vector<std::string> params_;
  bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_eval_command(CLI::App& parent) { return std::make_unique<EvalCommand>(parent); }

}  // namespace tripodyn::cli
