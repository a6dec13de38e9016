// The command line of `tripodyn` (main.cpp) parsed and run: the subcommands,
// their options, the exit codes; also what fuzz/fuzz_cli_options.cpp calls.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"

namespace tripodyn::cli {

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

int run_command_line(std::vector<std::string> args) {
  if (args.empty()) args.emplace_back("tripodyn");
  CLI::App app{
      "tripodyn: dynamics of the bundled legged-robot models (generated code + runtime).\n"
      "Vectors are comma-separated, e.g. --q -0.5,1.2,0. Exit codes: 0 ok, 1 I/O error, 2 bad input,\n"
      "3 singular or inconsistent state reported by the runtime.",
      "tripodyn"};
  app.require_subcommand(1);
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(make_list_command(app));
  commands.push_back(make_eval_command(app));
  commands.push_back(make_simulate_command(app));
  commands.push_back(make_impact_command(app));
  commands.push_back(make_torques_command(app));
  commands.push_back(make_push_command(app));
  commands.push_back(make_phase_portrait_command(app));
  commands.push_back(make_reproduce_command(app));
  commands.push_back(make_view_command(app));
  commands.push_back(make_gait_command(app));
  commands.push_back(make_walk_command(app));
  // every option that takes a value may be given one that starts with '-' (a negative number), as declared
  args = attach_dash_values(args, value_option_names(app));

  // CLI11 reports an unknown subcommand as "a subcommand is required": say which.
  std::string where = "tripodyn";
  if (args.size() > 1 && !args[1].empty() && args[1][0] != '-') {
    bool known = false;
    std::vector<std::string> names;
    for (const auto& c : commands) {
      names.push_back(c->app()->get_name());
      known = known || c->app()->get_name() == args[1];
    }
    if (!known) {
      std::cerr << "tripodyn: error: unknown subcommand '" << args[1] << "' (expected " << join(names, ", ")
                << "; see tripodyn --help)\n";
      return exit_usage;
    }
    where += " " + args[1];
  }

  std::vector<const char*> cargs;
  for (const auto& a : args) cargs.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(cargs.size()), cargs.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << where << ": error: " << one_line(e.what()) << " (see " << where << " --help)\n";
    return exit_usage;
  }

  for (const auto& c : commands) {
    if (!c->app()->parsed()) continue;
    const std::string prefix = "tripodyn " + c->app()->get_name();
    try {
      return c->run();
    } catch (const UsageError& e) {
      std::cerr << prefix << ": error: " << one_line(e.what()) << "\n";
      return exit_usage;
    } catch (const RuntimeFailure& e) {
      std::cerr << prefix << ": error: " << one_line(e.what()) << "\n";
      return exit_runtime;
    } catch (const std::exception& e) {
      std::cerr << prefix << ": error: " << one_line(e.what()) << "\n";
      return exit_internal;
    }
  }
  std::cerr << "tripodyn: error: no subcommand (see tripodyn --help)\n";
  return exit_usage;
}

}  // namespace tripodyn::cli
