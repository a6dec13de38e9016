#include "plot_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <utility>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cli_common.hpp"

extern char** environ;

namespace tripodyn::cli {

namespace {

/// A temporary file name next to `path` (created empty, 0600).
std::string temp_next_to(const std::string& path, const char* suffix) {
  const auto slash = path.find_last_of('/');
  std::string pattern = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + "." +
                        (slash == std::string::npos ? path : path.substr(slash + 1)) + ".tmp.XXXXXX" + suffix;
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemps(name.data(), static_cast<int>(std::strlen(suffix)));
  if (fd < 0) throw std::runtime_error(fmt::format("cannot create a file next to {}: {}", path, std::strerror(errno)));
  ::close(fd);
  return std::string(name.data());
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void write_csv(const std::string& path, const CsvTable& table) {
  AtomicFile f(path);
  std::string line;
  for (std::size_t i = 0; i < table.columns.size(); ++i) line += (i ? "," : "") + table.columns[i];
  line += "\n";
  f.write(line);
  std::size_t next_block = 0;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (row.size() != table.columns.size())
      throw std::logic_error(fmt::format("{}: row {} has {} values for {} columns", path, r, row.size(),
                                         table.columns.size()));
    line.clear();
    for (std::size_t i = 0; i < row.size(); ++i) fmt::format_to(std::back_inserter(line), "{}{}", i ? "," : "", row[i]);
    line += "\n";
    while (next_block < table.block_ends.size() && table.block_ends[next_block] < r) ++next_block;
    if (next_block < table.block_ends.size() && table.block_ends[next_block] == r) line += "\n";
    f.write(line);
  }
  f.commit();
}

std::string gnuplot_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "''";
    else q += c;
  }
  return q + "'";
}

std::string gnuplot_symbol(const std::string& name) {
  for (const auto& [prefix, symbol] : {std::pair<std::string, std::string>{"theta", "q"}, {"phi", "f"}, {"psi", "y"}}) {
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string sub = name.substr(prefix.size());
    if (sub.empty()) return "{/Symbol " + symbol + "}";
    return "{/Symbol " + symbol + "}_" + (sub.size() == 1 ? sub : "{" + sub + "}");
  }
  return name;
}

std::string gnuplot_angle(double x) {
  if (x == 0.0) return "0";
  for (int n = 1; n <= 12; ++n)
    for (int k = -12; k <= 12; ++k) {
      if (k == 0 || std::abs(x - k * M_PI / n) > 1e-12) continue;
      // fmt, not std::string +: g++ 12 warns falsely (-Wrestrict) on the concatenation
      const std::string num = k == 1 ? "" : k == -1 ? "-" : std::to_string(k);
      return n == 1 ? fmt::format("{}{{/Symbol p}}", num) : fmt::format("{}{{/Symbol p}}/{}", num, n);
    }
  return fmt::format("{:.4g}", x);
}

void write_png(const std::string& path, const std::string& body, int width, int height) {
  const std::string png = temp_next_to(path, ".png");
  const std::string script = temp_next_to(path, ".gp");
  const std::string log = temp_next_to(path, ".log");
  const auto cleanup = [&] {
    ::unlink(script.c_str());
    ::unlink(log.c_str());
  };
  {
    std::ofstream s(script);
    s << fmt::format("set terminal pngcairo size {},{} enhanced font 'Sans,11'\nset output {}\n", width, height,
                     gnuplot_quote(png))
      << "set datafile separator ','\n"
      << body << "\nset output\n";
    if (!s) {
      cleanup();
      ::unlink(png.c_str());
      throw std::runtime_error(fmt::format("cannot write the gnuplot script {}", script));
    }
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_TRUNC, 0600);
  const char* argv[] = {"gnuplot", script.c_str(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, "gnuplot", &actions, nullptr, const_cast<char* const*>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (rc == 0) ::waitpid(pid, &status, 0);
  const std::string errors = slurp(log);
  struct stat st {};
  const bool made = ::stat(png.c_str(), &st) == 0 && st.st_size > 0;
  cleanup();
  if (rc != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || !made) {
    ::unlink(png.c_str());
    if (rc != 0)
      throw std::runtime_error(fmt::format("cannot run gnuplot for {} ({}); install gnuplot-nox", path, std::strerror(rc)));
    throw std::runtime_error(fmt::format("gnuplot failed for {}: {}", path, errors));
  }
  if (std::rename(png.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(png.c_str());
    throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", png, path, std::strerror(e)));
  }
}

}  // namespace tripodyn::cli
