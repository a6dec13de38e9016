#include "header_comment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cli_common.hpp"

namespace tripodyn::cli {

namespace {

std::string trim_copy(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return std::string(s);
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

double number_or_nan(const std::string& text) {
  try {
    return parse_number(text, "value");
  } catch (const UsageError&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

/// "//   g          = 9.81                   runtime gravity" (fmt "{:<10} = {:<22} {:<8}{}").
bool parse_parameter_line(std::string_view body, ParameterInfo& out) {
  const auto eq = body.find(" = ");
  if (eq == std::string_view::npos) return false;
  out.name = trim_copy(body.substr(0, eq));
  const std::string_view rest = body.substr(eq + 3);
  // The kind follows the value field, which is at least 22 characters wide.
  std::size_t kind_at = std::string_view::npos;
  std::string kind;
  for (std::size_t from : {std::size_t{22}, std::size_t{0}}) {
    for (std::size_t i = std::min(from, rest.size()); i < rest.size() && kind_at == std::string_view::npos; ++i) {
      if (rest[i] != ' ') continue;
      for (const char* k : {"runtime", "baked"}) {
        const std::string_view kv(k);
        if (rest.substr(i + 1, kv.size()) == kv &&
            (i + 1 + kv.size() == rest.size() || rest[i + 1 + kv.size()] == ' ')) {
          kind_at = i;
          kind = k;
          break;
        }
      }
    }
    if (kind_at != std::string_view::npos) break;
  }
  if (kind_at == std::string_view::npos) return false;
  out.value_text = trim_copy(rest.substr(0, kind_at));
  out.baked = kind == "baked";
  const std::size_t doc_at = std::min(rest.size(), kind_at + 1 + std::max<std::size_t>(8, kind.size()));
  out.doc = trim_copy(rest.substr(doc_at));
  out.value = number_or_nan(out.value_text);
  return !out.name.empty();
}

}  // namespace

HeaderInfo parse_header_comment(std::string_view text) {
  HeaderInfo info;
  enum class Section { none, coordinates, parameters, derived, contacts, counts } sec = Section::none;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) {
    std::string_view l(line);
    if (!starts_with(l, "//")) continue;
    l.remove_prefix(2);
    if (starts_with(l, " Model: ")) {
      const auto dash = l.find(" - ");
      if (dash != std::string_view::npos) info.description = trim_copy(l.substr(dash + 3));
      sec = Section::none;
    } else if (starts_with(l, " Coordinates:")) {
      sec = Section::coordinates;
    } else if (starts_with(l, " Parameters")) {
      sec = Section::parameters;
    } else if (starts_with(l, " Derived parameters")) {
      sec = Section::derived;
    } else if (starts_with(l, " Contacts:")) {
      sec = Section::contacts;
    } else if (starts_with(l, " Operation counts")) {
      sec = Section::counts;
    } else if (starts_with(l, "   ")) {
      const std::string_view body = l.substr(3);
      if (sec == Section::coordinates) {
        // "q[0] = q1 (hip yaw)"
        const auto eq = body.find(" = ");
        if (eq == std::string_view::npos) continue;
        std::string_view rest = body.substr(eq + 3);
        NamedItem c;
        const auto paren = rest.find(" (");
        if (paren != std::string_view::npos && rest.back() == ')') {
          c.name = trim_copy(rest.substr(0, paren));
          c.doc = trim_copy(rest.substr(paren + 2, rest.size() - paren - 3));
        } else {
          c.name = trim_copy(rest);
        }
        info.coordinates.push_back(std::move(c));
      } else if (sec == Section::parameters) {
        ParameterInfo p;
        if (parse_parameter_line(body, p)) info.parameters.push_back(std::move(p));
      } else if (sec == Section::contacts) {
        // "0 foot: a point of frame shank"
        const auto sp = body.find(' ');
        const auto colon = body.find(':');
        if (sp == std::string_view::npos || colon == std::string_view::npos || colon < sp) continue;
        info.contacts.push_back({trim_copy(body.substr(sp + 1, colon - sp - 1)), trim_copy(body.substr(colon + 1))});
      }
    } else {
      sec = Section::none;
    }
  }
  return info;
}

}  // namespace tripodyn::cli
