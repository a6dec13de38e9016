#pragma once
/// @file cli_common.hpp
/// Shared pieces of the tripodyn command-line program: errors and exit
/// codes, strict parsing of numbers and comma-separated vectors, the argv
/// rewrite that lets vector options start with a minus sign, atomic output
/// files and JSON helpers.

#include <Eigen/Core>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tripodyn/atomic_file.hpp"

namespace CLI {
class App;
}

namespace tripodyn::cli {

/// Exit codes of the program.
enum ExitCode : int {
  exit_ok = 0,
  exit_internal = 1,  ///< I/O failure or a bug
  exit_usage = 2,     ///< bad input: the message says what and how to fix it
  exit_runtime = 3,   ///< the runtime reported a singular or inconsistent state
};

/// Bad input: reported as one line on stderr, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The runtime could not give a meaningful result (a singular matrix, a
/// number beyond double precision): reported as one line, exit code 3.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One subcommand: registers its options on construction, runs after parsing.
class Command {
 public:
  virtual ~Command() = default;
  virtual CLI::App* app() const = 0;
  /// Runs the command; throws UsageError for bad input.
  virtual int run() = 0;
};

/// `--param NAME=VALUE` (repeatable, or comma-separated), registered the same
/// way on every subcommand that takes a model; read by parse_parameters().
void add_parameter_option(CLI::App& app, std::vector<std::string>& params);

std::unique_ptr<Command> make_list_command(CLI::App& parent);
std::unique_ptr<Command> make_eval_command(CLI::App& parent);
std::unique_ptr<Command> make_simulate_command(CLI::App& parent);
std::unique_ptr<Command> make_impact_command(CLI::App& parent);
std::unique_ptr<Command> make_torques_command(CLI::App& parent);
std::unique_ptr<Command> make_push_command(CLI::App& parent);
std::unique_ptr<Command> make_phase_portrait_command(CLI::App& parent);
std::unique_ptr<Command> make_reproduce_command(CLI::App& parent);
std::unique_ptr<Command> make_view_command(CLI::App& parent);
std::unique_ptr<Command> make_gait_command(CLI::App& parent);
std::unique_ptr<Command> make_walk_command(CLI::App& parent);

/// The whole command line (args[0] the program's name): parsed, the
/// subcommand run, its exit code returned; every error is a message on
/// stderr and an exit code (command_line.cpp; main() and the options fuzz
/// target call it).
int run_command_line(std::vector<std::string> args);

/// When set (the options fuzz target, fuzz/fuzz_cli_options.cpp), the
/// commands that compute for long or write files (simulate, torques, push, gait,
/// phase-portrait, reproduce) check every
/// option as usual and then return exit_ok where they would start to compute
/// or write anything.
bool& options_only();

/// A finite double, the whole of `text` (surrounding blanks allowed);
/// `what` names the value in the error message ("--dt", "--q element 2").
double parse_number(std::string_view text, std::string_view what);

/// Comma-separated finite doubles. An empty text is an error.
std::vector<double> parse_numbers(std::string_view text, std::string_view what);

/// Comma-separated names, blanks trimmed; empty items are an error.
std::vector<std::string> parse_names(std::string_view text, std::string_view what);

/// "a, b, c".
std::string join(const std::vector<std::string>& items, std::string_view sep = ", ");

/// The long names (without "--") of every option of `app` and its subcommands that takes a value.
std::set<std::string, std::less<>> value_option_names(const CLI::App& app);
/// Rewrites `--opt -0.5,1` into `--opt=-0.5,1` for the options in
/// `value_options` (names without dashes): CLI11 would take a value that
/// starts with '-' for an option name. Any next argument that does not
/// start with "--" is attached (a value is always expected there).
std::vector<std::string> attach_dash_values(const std::vector<std::string>& args,
                                            const std::set<std::string, std::less<>>& value_options);

/// The permissions of every output file (tables, plots, JSON): 0644 less the process's umask.
unsigned output_mode();

/// tripodyn::AtomicFile (atomic_file.hpp: a temporary in the same folder,
/// renamed over the target on commit(), removed without it), with a bad
/// target as a UsageError of --out ("--out: folder 'x' does not exist") and
/// its temporary removed on a signal too (remove_temporaries_on_signals).
class AtomicFile : public tripodyn::AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  /// Flushes, syncs and renames onto the target; throws std::runtime_error on failure.
  void commit();
};

/// AtomicFile's temporaries (and an OutputSet's staged files and folder) are
/// also removed when the program is stopped by SIGINT, SIGTERM, SIGHUP or
/// SIGPIPE (main installs the handler; at most 16 at a time are tracked).
void remove_temporaries_on_signals();
void register_temporary(const char* path);
void forget_temporary(const char* path);

/// JSON of a vector: [x0, x1, ...].
nlohmann::ordered_json to_json(const Eigen::VectorXd& v);
/// JSON of a matrix as an array of rows (row-major nesting): [[row 0], [row 1], ...].
nlohmann::ordered_json to_json_rows(const Eigen::MatrixXd& m);

/// Throws RuntimeFailure naming the first number of `result` that is not
/// finite ("D[1][2] = nan"), with `context` (what was computed, from what):
/// JSON has no NaN or infinity (nlohmann writes null), and a table of -nan
/// is no result either.
void require_finite(const nlohmann::ordered_json& result, std::string_view context);

/// Readable fixed-width number.
std::string fmt_num(double x);

}  // namespace tripodyn::cli
