#pragma once
// Running the project's programs from tests: a temporary folder that
// cleans up after itself, and a spawn (no shell) with stdout and stderr
// captured. Shared by the generator and CLI tests.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace tripodyn::test {

/// The whole file, or "" if it cannot be read.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes `text` to `p` as it is (binary, truncating).
inline void spit(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  REQUIRE(out);
  out << text;
}

/// The lines of a text, without their line breaks.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

/// A fresh empty folder, removed with everything in it at the end of the scope.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix = "tripodyn-test") {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

struct Run {
  int status = -1;  ///< exit status, or -1 if the process died of a signal
  std::string out, err;
};

/// Runs a program (no shell) with stdout and stderr captured in files of `scratch`.
inline Run run(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  const std::string out_file = (scratch / "stdout").string(), err_file = (scratch / "stderr").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(rc == 0);
  int wstatus = 0;
  REQUIRE(::waitpid(pid, &wstatus, 0) == pid);
  Run r;
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

/// Runs `program` with `args` (no shell), stdout and stderr captured in files of `scratch`.
inline Run run_program(const std::string& program, const std::vector<std::string>& args,
                       const std::filesystem::path& scratch) {
  std::vector<std::string> all = {program};
  all.insert(all.end(), args.begin(), args.end());
  return run(all, scratch);
}

/// One folder for a test program's outputs, made at first use, removed at exit.
inline const std::filesystem::path& program_scratch() {
  static const TempDir dir("tripodyn-test");
  return dir.path;
}

#ifdef TRIPODYN_GEN_EXE
/// Runs tripodyn-gen (the test's build of it) with `args`.
inline Run gen(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  std::vector<std::string> all = {TRIPODYN_GEN_EXE};
  all.insert(all.end(), args.begin(), args.end());
  return run(all, scratch);
}
#endif

}  // namespace tripodyn::test
