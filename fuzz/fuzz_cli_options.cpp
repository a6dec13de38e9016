// libFuzzer target: any bytes as a `tripodyn` command line (one argument a
// line; the program's name is put first), through the same parsing and
// option checks as the program (run_command_line), with options_only() set:
// simulate, torques, push, phase-portrait and gait return before they compute or
// write anything. The contract (README, "Bad input"): an exit code of 0, 1,
// 2 or 3 and at most messages; never a crash, a hang, a leak or undefined
// behaviour. stdout and stderr are closed by the smoke run (-close_fd_mask=3).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tripodyn::cli::options_only() = true;
  std::vector<std::string> args{"tripodyn"};
  std::string arg;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      args.push_back(arg);
      arg.clear();
    } else if (c != '\0') {  // no argument of a real argv holds a NUL
      arg += c;
    }
  }
  if (!arg.empty()) args.push_back(arg);
  if (args.size() > 64) return 0;  // a real command line of these commands has a few dozen arguments
  const int code = tripodyn::cli::run_command_line(args);
  if (code < 0 || code > 3) std::abort();
  return 0;
}
