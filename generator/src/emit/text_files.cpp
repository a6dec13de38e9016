// Atomic output files (one or all), checks of output paths, and unified diffs.

#include "tripodyn/gen/text_files.hpp"

#include <climits>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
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

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temporaries;
  auto remove_temporaries = [&] {
    for (const auto& t : temporaries) std::remove(t.c_str());
  };
  std::vector<std::pair<std::string, std::string>> changed;  // a file already holding its text is left alone
  for (const auto& f : files)
    if (read_file(f.first) != f.second) changed.push_back(f);
  for (const auto& [path, text] : changed) {
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      const std::string why = std::strerror(errno);
      remove_temporaries();
      throw std::runtime_error("cannot write " + tmp + ": " + why);
    }
    temporaries.push_back(tmp);
    out << text;
    out.flush();
    out.close();
    if (!out) {
      const std::string why = std::strerror(errno);
      remove_temporaries();
      throw std::runtime_error("cannot write " + tmp + ": " + why);
    }
  }
  for (std::size_t i = 0; i < changed.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), changed[i].first.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      for (std::size_t j = i; j < temporaries.size(); ++j) std::remove(temporaries[j].c_str());
      throw std::runtime_error("cannot rename " + temporaries[i] + " to " + changed[i].first + ": " + why);
    }
  }
}

namespace {
// A name component longer than the file system takes, or a path longer than PATH_MAX.
std::string name_length_problem(const std::filesystem::path& p) {
  if (p.native().size() >= PATH_MAX) return "the path is too long (" + std::to_string(p.native().size()) + " characters)";
  for (const auto& part : p)
    if (part.native().size() > NAME_MAX)
      return "the name '" + part.native().substr(0, 40) + "...' is too long for the file system (" +
             std::to_string(part.native().size()) + " characters; at most " + std::to_string(NAME_MAX) + ")";
  return "";
}
}  // namespace

std::string output_folder_problem(const std::string& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) return "the folder name is empty";
  const fs::path p(dir);
  if (auto why = name_length_problem(p); !why.empty()) return why;
  std::error_code ec;
  // the folder itself, or the nearest part of it that exists, must be a writable folder
  fs::path existing = p;
  while (!existing.empty() && !fs::exists(existing, ec)) {
    if (fs::is_symlink(fs::symlink_status(existing, ec))) return existing.string() + " is a dangling symbolic link";
    existing = existing.has_parent_path() && existing.parent_path() != existing ? existing.parent_path() : fs::path();
  }
  if (existing.empty()) existing = ".";
  if (!fs::is_directory(existing, ec)) return existing.string() + " exists and is not a folder";
  if (::access(existing.c_str(), W_OK | X_OK) != 0) return "cannot write into " + existing.string() + ": " + std::strerror(errno);
  return "";
}

std::string output_file_problem(const std::string& path) {
  namespace fs = std::filesystem;
  if (auto why = name_length_problem(path); !why.empty()) return why;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) return path + " exists and is not a regular file";
  return "";
}

std::optional<std::size_t> non_finite_number(const std::string& cpp) {
  auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t i = 0; i < cpp.size();) {
    if (cpp.compare(i, 2, "//") == 0) {
      i = cpp.find('\n', i);
      if (i == std::string::npos) break;
      continue;
    }
    if (cpp.compare(i, 2, "/*") == 0) {
      i = cpp.find("*/", i + 2);
      if (i == std::string::npos) break;
      i += 2;
      continue;
    }
    if (cpp[i] == '"' || cpp[i] == '\'') {
      const char quote = cpp[i++];
      while (i < cpp.size() && cpp[i] != quote) i += cpp[i] == '\\' ? 2 : 1;
      ++i;
      continue;
    }
    if (ident(cpp[i])) {
      std::size_t end = i;
      while (end < cpp.size() && ident(cpp[end])) ++end;
      const std::string token = cpp.substr(i, end - i);
      const bool member = (i >= 1 && cpp[i - 1] == '.') || (i >= 2 && cpp.compare(i - 2, 2, "::") == 0);  // std::nan
      if (!member && (token == "inf" || token == "nan")) return i;
      i = end;
      continue;
    }
    ++i;
  }
  return std::nullopt;
}

std::string comment_safe(std::string text) {
  for (auto& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  while (!text.empty() && (text.back() == '\\' || text.back() == ' ')) text.pop_back();
  return text;
}

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

BoundedRead read_bounded_file(const std::string& path, std::size_t limit, const std::string& what) {
  BoundedRead r;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    r.problem = "cannot open the file";
    return r;
  }
  std::string text;
  char block[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(block, 1, sizeof block, f);
    text.append(block, n);
    if (text.size() > limit) {
      std::fclose(f);
      r.problem = "the file is too large (more than " + std::to_string(limit) + " bytes; " + what + " has at most " +
                  std::to_string(limit) + ")";
      return r;
    }
    if (n < sizeof block) break;
  }
  const bool failed = std::ferror(f) != 0;
  const std::string why = std::strerror(errno);
  std::fclose(f);
  if (failed) {
    r.problem = "cannot read the file: " + why;
    return r;
  }
  r.text = std::move(text);
  return r;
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
