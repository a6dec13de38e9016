#include "cli_common.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>

namespace tripodyn::cli {

namespace {

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t pos = text.find(sep, start);
    out.push_back(text.substr(start, pos == std::string_view::npos ? std::string_view::npos : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

}  // namespace

double parse_number(std::string_view text, std::string_view what) {
  const std::string_view t = trim(text);
  if (t.empty()) throw UsageError(fmt::format("{}: empty value, expected a number", what));
  const std::string s(t);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') throw UsageError(fmt::format("{}: '{}' is not a number", what, s));
  if (std::isnan(v)) throw UsageError(fmt::format("{}: '{}' is NaN, expected a finite number", what, s));
  if (std::isinf(v) || (errno == ERANGE && std::fabs(v) > 1.0))
    throw UsageError(fmt::format("{}: '{}' is not finite (overflow or infinity), expected a finite number", what, s));
  return v;
}

std::vector<double> parse_numbers(std::string_view text, std::string_view what) {
  if (trim(text).empty()) throw UsageError(fmt::format("{}: empty value, expected comma-separated numbers", what));
  std::vector<double> out;
  const auto items = split(text, ',');
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (trim(items[i]).empty()) throw UsageError(fmt::format("{}: element {} is empty in '{}'", what, i + 1, text));
    out.push_back(
        parse_number(items[i], items.size() > 1 ? fmt::format("{} element {}", what, i + 1) : std::string(what)));
  }
  return out;
}

std::vector<std::string> parse_names(std::string_view text, std::string_view what) {
  if (trim(text).empty()) throw UsageError(fmt::format("{}: empty value, expected comma-separated names", what));
  std::vector<std::string> out;
  for (std::string_view item : split(text, ',')) {
    item = trim(item);
    if (item.empty()) throw UsageError(fmt::format("{}: empty name in '{}'", what, text));
    out.emplace_back(item);
  }
  return out;
}

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) s += sep;
    s += items[i];
  }
  return s;
}

std::set<std::string, std::less<>> value_option_names(const CLI::App& app) {
  std::set<std::string, std::less<>> names;
  for (const CLI::Option* o : app.get_options())
    if (!o->get_positional() && o->get_items_expected_max() > 0)
      for (const std::string& n : o->get_lnames()) names.insert(n);
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.merge(value_option_names(*sub));
  return names;
}

std::vector<std::string> attach_dash_values(const std::vector<std::string>& args,
                                            const std::set<std::string, std::less<>>& value_options) {
  std::vector<std::string> out;
  out.reserve(args.size());
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") {  // end of options: copy the rest unchanged
      out.insert(out.end(), args.begin() + static_cast<std::ptrdiff_t>(i), args.end());
      break;
    }
    const bool is_value_option = a.size() > 2 && a.compare(0, 2, "--") == 0 && a.find('=') == std::string::npos &&
                                 value_options.count(std::string_view(a).substr(2)) > 0;
    if (is_value_option && i + 1 < args.size()) {
      const std::string& next = args[i + 1];
      if (next.size() > 1 && next[0] == '-' && next[1] != '-') {
        out.push_back(a + "=" + next);
        ++i;
        continue;
      }
    }
    out.push_back(a);
  }
  return out;
}

// ---------------------------------------------------------------------------
// AtomicFile
// ---------------------------------------------------------------------------

unsigned output_mode() { return static_cast<unsigned>(tripodyn::new_file_mode()); }

AtomicFile::AtomicFile(std::string path) try : tripodyn::AtomicFile(std::move(path)) {
  register_temporary(temp_path().c_str());
} catch (const tripodyn::AtomicFileTargetError& e) {
  throw UsageError(fmt::format("--out: {}", e.what()));
}

AtomicFile::~AtomicFile() {
  discard();
  forget_temporary(temp_path().c_str());
}

void AtomicFile::commit() {
  tripodyn::AtomicFile::commit();
  forget_temporary(temp_path().c_str());
}

// ---------------------------------------------------------------------------
// Temporaries removed on SIGINT / SIGTERM (destructors do not run then)
// ---------------------------------------------------------------------------

namespace {
constexpr int kMaxTemporaries = 16;
constexpr std::size_t kMaxPath = 4096;
// Plain arrays: the handler may only use async-signal-safe calls (unlink, raise).
char g_temporaries[kMaxTemporaries][kMaxPath];
volatile std::sig_atomic_t g_in_use[kMaxTemporaries];

extern "C" void remove_temporaries_and_die(int sig) {
  for (int i = 0; i < kMaxTemporaries; ++i)
    if (g_in_use[i]) ::unlink(g_temporaries[i]);
  for (int i = 0; i < kMaxTemporaries; ++i)  // then the folders (an OutputSet's), now empty
    if (g_in_use[i]) ::rmdir(g_temporaries[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}
}  // namespace

void register_temporary(const char* path) {
  if (std::strlen(path) >= kMaxPath) return;  // mkstemp names in a folder that exists: never this long in practice
  for (int i = 0; i < kMaxTemporaries; ++i)
    if (!g_in_use[i]) {
      std::strcpy(g_temporaries[i], path);
      g_in_use[i] = 1;
      return;
    }
}

void forget_temporary(const char* path) {
  for (int i = 0; i < kMaxTemporaries; ++i)
    if (g_in_use[i] && std::strcmp(g_temporaries[i], path) == 0) g_in_use[i] = 0;
}

void remove_temporaries_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) std::signal(sig, remove_temporaries_and_die);
}

// ---------------------------------------------------------------------------
// JSON and text
// ---------------------------------------------------------------------------

namespace {
/// Path ("D[1][2]", "contacts.foot.p[0]") and value of the first non-finite number, if any.
bool find_non_finite(const nlohmann::ordered_json& j, const std::string& path, std::string& where, double& value) {
  if (j.is_number_float()) {
    value = j.get<double>();
    if (std::isfinite(value)) return false;
    where = path.empty() ? "the result" : path;
    return true;
  }
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      if (find_non_finite(j[i], path + "[" + std::to_string(i) + "]", where, value)) return true;
  } else if (j.is_object()) {
    for (const auto& [key, item] : j.items())
      if (find_non_finite(item, path.empty() ? key : path + "." + key, where, value)) return true;
  }
  return false;
}
}  // namespace

void require_finite(const nlohmann::ordered_json& result, std::string_view context) {
  std::string where;
  double value = 0;
  if (find_non_finite(result, "", where, value))
    throw RuntimeFailure(fmt::format("{}: {} = {} is not a finite number (the inputs are beyond what double "
                                     "precision can evaluate; no result is written)",
                                     context, where, value));
}

nlohmann::ordered_json to_json(const Eigen::VectorXd& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

nlohmann::ordered_json to_json_rows(const Eigen::MatrixXd& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string fmt_num(double x) { return fmt::format("{:>14.7g}", x + 0.0); }  // + 0.0: no "-0"

void add_parameter_option(CLI::App& app, std::vector<std::string>& params) {
  app.add_option("--param", params, "Runtime parameter NAME=VALUE (repeatable)")
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);
}

bool& options_only() {
  static bool only = false;
  return only;
}

}  // namespace tripodyn::cli
