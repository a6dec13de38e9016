// Atomic output files and unified diffs.

#include "tripodyn/gen/text_files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace tripodyn::gen {

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + why);
  }
}

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}
}  // namespace

std::string unified_diff(const std::string& before, const std::string& after, const std::string& before_label,
                         const std::string& after_label) {
  if (before == after) return "";
  const auto a = lines_of(before), b = lines_of(after);
  // Common prefix and suffix first; an LCS table on what is left in between
  // (a changed model usually changes a small part; a huge middle is shown whole).
  std::size_t pre = 0;
  while (pre < a.size() && pre < b.size() && a[pre] == b[pre]) ++pre;
  std::size_t suf = 0;
  while (suf < a.size() - pre && suf < b.size() - pre && a[a.size() - 1 - suf] == b[b.size() - 1 - suf]) ++suf;
  const std::size_t n = a.size() - pre - suf, m = b.size() - pre - suf;
  // edit script: ' ' keep, '-' remove, '+' add, as (op, line index in a or b)
  std::vector<std::pair<char, std::size_t>> script;
  for (std::size_t i = 0; i < pre; ++i) script.push_back({' ', i});
  if (n * m <= 16'000'000) {
    std::vector<std::vector<int>> L(n + 1, std::vector<int>(m + 1, 0));
    for (std::size_t i = n; i-- > 0;)
      for (std::size_t j = m; j-- > 0;)
        L[i][j] = a[pre + i] == b[pre + j] ? L[i + 1][j + 1] + 1 : std::max(L[i + 1][j], L[i][j + 1]);
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {
      if (i < n && j < m && a[pre + i] == b[pre + j]) {
        script.push_back({' ', pre + i});
        ++i;
        ++j;
      } else if (i < n && (j == m || L[i + 1][j] >= L[i][j + 1])) {
        script.push_back({'-', pre + i++});  // removals before additions, as diff -u prints them
      } else {
        script.push_back({'+', pre + j++});
      }
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) script.push_back({'-', pre + i});
    for (std::size_t j = 0; j < m; ++j) script.push_back({'+', pre + j});
  }
  for (std::size_t i = 0; i < suf; ++i) script.push_back({' ', a.size() - suf + i});

  std::ostringstream out;
  out << "--- " << before_label << "\n+++ " << after_label << "\n";
  const std::size_t context = 3;
  std::size_t k = 0;
  while (k < script.size()) {
    if (script[k].first == ' ') {
      ++k;
      continue;
    }
    // a hunk from k - context to the last change followed by > 2*context keeps
    std::size_t start = k >= context ? k - context : 0;
    std::size_t end = k;
    std::size_t keeps = 0;
    for (std::size_t x = k; x < script.size(); ++x) {
      if (script[x].first == ' ') {
        if (++keeps > 2 * context) break;
      } else {
        keeps = 0;
        end = x;
      }
    }
    const std::size_t stop = std::min(script.size(), end + 1 + context);
    // line numbers of the hunk
    std::size_t a_line = 0, b_line = 0;
    for (std::size_t x = 0; x < start; ++x) {
      if (script[x].first != '+') ++a_line;
      if (script[x].first != '-') ++b_line;
    }
    std::size_t a_count = 0, b_count = 0;
    for (std::size_t x = start; x < stop; ++x) {
      if (script[x].first != '+') ++a_count;
      if (script[x].first != '-') ++b_count;
    }
    out << "@@ -" << (a_line + 1) << "," << a_count << " +" << (b_line + 1) << "," << b_count << " @@\n";
    for (std::size_t x = start; x < stop; ++x) {
      const auto [op, idx] = script[x];
      out << op << (op == '+' ? b[idx] : a[idx]) << "\n";
    }
    k = stop;
  }
  return out.str();
}

}  // namespace tripodyn::gen
