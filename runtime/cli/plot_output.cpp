#include "plot_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "cli_common.hpp"

extern char** environ;

namespace tripodyn::cli {

namespace {

/// A temporary file name next to `path`, created empty (0600) and removed if the program is stopped by a signal.
std::string temp_next_to(const std::string& path, const char* suffix) {
  const auto slash = path.find_last_of('/');
  std::string pattern = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + "." +
                        (slash == std::string::npos ? path : path.substr(slash + 1)) + ".tmp.XXXXXX" + suffix;
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemps(name.data(), static_cast<int>(std::strlen(suffix)));
  if (fd < 0) throw std::runtime_error(fmt::format("cannot create a file next to {}: {}", path, std::strerror(errno)));
  ::close(fd);
  register_temporary(name.data());
  return std::string(name.data());
}

void remove_temporary(const std::string& p) {
  ::unlink(p.c_str());
  forget_temporary(p.c_str());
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
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) line += ',';
      if (std::isfinite(row[i]))
        fmt::format_to(std::back_inserter(line), "{}", row[i]);
      else if (table.empty_cell_means.empty())
        throw RuntimeFailure(fmt::format("{}: row {}, column {} = {} is not a finite number (nothing is written)",
                                         path, r + 1, table.columns[i], row[i]));
    }
    line += "\n";
    while (next_block < table.block_ends.size() && table.block_ends[next_block] < r) ++next_block;
    if (next_block < table.block_ends.size() && table.block_ends[next_block] == r) line += "\n";
    f.write(line);
  }
  f.commit();
}

std::string gnuplot_string(std::string_view text) {
  std::string q = "\"";
  bool after_escape = false;  // gnuplot reads every octal digit after a backslash: "\0567" is one byte
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0) continue;
    const bool plain = u < 0x80 && (std::isalpha(u) || c == ' ' || (std::isdigit(u) && !after_escape));
    if (plain)
      q += c;
    else
      q += fmt::format("\\{:03o}", u);
    after_escape = !plain;
  }
  return q + "\"";
}

std::string gnuplot_file(std::string_view path) {
  if (!path.empty() && path.front() == '/') return gnuplot_string(path);
  return gnuplot_string("./" + std::string(path));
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
  // Every string came in through gnuplot_string(): a backquote (command substitution) or an '@' (macro)
  // left in the script is a string that did not.
  if (const auto bad = body.find_first_of("`@"); bad != std::string::npos)
    throw std::logic_error(fmt::format("gnuplot script for {} holds a '{}' outside a string literal", path, body[bad]));
  const std::string png = temp_next_to(path, ".png");
  const std::string script = temp_next_to(path, ".gp");
  const std::string log = temp_next_to(path, ".log");
  const auto cleanup = [&] {
    remove_temporary(script);
    remove_temporary(log);
  };
  {
    std::ofstream s(script);
    s << fmt::format("set terminal pngcairo size {},{} enhanced font 'Sans,11'\nset output {}\n", width, height,
                     gnuplot_file(png))
      << "set datafile separator ','\n"
      << body << "\nset output\n";
    if (!s) {
      cleanup();
      remove_temporary(png);
      throw std::runtime_error(fmt::format("cannot write the gnuplot script {}", script));
    }
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_TRUNC, 0600);
  // gnuplot loads an argument '<command' from a pipe: the script by a path that cannot start with '<'
  const std::string script_arg = script.front() == '/' ? script : "./" + script;
  const char* argv[] = {"gnuplot", script_arg.c_str(), nullptr};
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
    remove_temporary(png);
    if (rc != 0)
      throw std::runtime_error(fmt::format("cannot run gnuplot for {} ({}); install gnuplot-nox", path, std::strerror(rc)));
    throw std::runtime_error(fmt::format("gnuplot failed for {}: {}", path, errors));
  }
  // the same permissions as every other output (mkstemps made the temporary 0600)
  if (::chmod(png.c_str(), static_cast<mode_t>(output_mode())) != 0 || std::rename(png.c_str(), path.c_str()) != 0) {
    const int e = errno;
    remove_temporary(png);
    throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", png, path, std::strerror(e)));
  }
  forget_temporary(png.c_str());
}

}  // namespace tripodyn::cli
