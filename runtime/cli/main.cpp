// tripodyn: the command-line program on the bundled generated models.
//
//   tripodyn list     [--json]
//   tripodyn eval     MODEL --q .. [--qd ..] [--qdd ..] [--param NAME=VALUE].. [--json]
//   tripodyn simulate MODEL --q0 .. [--qd0 ..] --t T [--dt DT] [--integrator euler|rk4|dopri5]
//                     [--force ..] [--rtol R] [--atol A] [--max-step H] [--pivot-tol P] [--param ..].. --out FILE
//   tripodyn impact   MODEL --q .. --qd .. --contacts A,B [--e E] [--param ..].. [--json]
//   tripodyn torques  three-leg [--theta2-0 A] [--theta3-0 A] [--hc H] [--mass M] [--push F] .. --out DIR [--json]
//   tripodyn push     MODEL --<coordinate> V.. --phi0 S0 [--duration T] [--critical] [--out-dir DIR] [--json]
//   tripodyn phase-portrait MODEL [--frozen V,..|--constraint KIND ..] [--out-dir DIR] [--json]
//   tripodyn reproduce --out DIR [--only ID,..] [--list] [--json]
//   tripodyn view     MODEL TRAJECTORY.csv --out FILE.html [--trajectory N] [--max-rows N] [--param ..]..
//   tripodyn walk     tripod15 --steps N [--from-gait | --q0 .. [--qd0 ..]] [--perturb EPS [--perturb-direction D,..]]
//                     [--feedback] [--dt DT] [--friction MU] [--min-height H] [--plot FILE.png] --out FILE.csv [--json]
//
// Exit codes: 0 success, 1 I/O or internal error, 2 bad input (one line on
// stderr saying what is wrong), 3 the runtime reported a singular or
// inconsistent state (simulate keeps the rows computed before it), or a walk
// stopped (fall, slip, Zeno, a failed step; walk keeps its rows).

#include <string>
#include <vector>

#include "cli_common.hpp"

int main(int argc, char** argv) {
  tripodyn::cli::remove_temporaries_on_signals();  // an interrupted run leaves no half-written temporary behind
  std::vector<std::string> args;
  for (int i = 0; i < argc; ++i) args.emplace_back(argv[i]);
  return tripodyn::cli::run_command_line(std::move(args));
}
