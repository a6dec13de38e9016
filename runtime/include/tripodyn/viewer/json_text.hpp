#pragma once
/// @file viewer/json_text.hpp
/// The little JSON the viewer page needs, written without a JSON library
/// (the runtime's package depends on Eigen and Boost only): numbers as the
/// shortest decimal that reads back as the same double (std::to_chars), so
/// that the page holds the computed poses to the last bit; strings escaped.

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

namespace tripodyn::viewer::json {

/// x as the shortest round-trip decimal; a number that is not finite has no JSON form.
inline void number(std::string& out, double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("viewer: a number that is not finite has no JSON form");
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  if (r.ec != std::errc()) throw std::runtime_error("viewer: cannot format a number");
  out.append(buf, r.ptr);
}

inline void number(std::string& out, int x) { out += std::to_string(x); }

inline void string(std::string& out, std::string_view s) {
  static constexpr char hex[] = "0123456789abcdef";
  out += '"';
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  out += '"';
}

/// [a, b, ...] of numbers or strings.
template <class T>
void array(std::string& out, const std::vector<T>& v) {
  out += '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    if constexpr (std::is_convertible_v<const T&, std::string_view>)
      string(out, v[i]);
    else
      number(out, v[i]);
  }
  out += ']';
}

/// [[...], [...]]: one array a row.
inline void rows(std::string& out, const std::vector<std::vector<double>>& v) {
  out += '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    array(out, v[i]);
  }
  out += ']';
}

/// "key": (the caller writes the value); a comma before every key but the first of an object.
inline void key(std::string& out, std::string_view k) {
  if (out.back() != '{') out += ',';
  string(out, k);
  out += ':';
}

}  // namespace tripodyn::viewer::json
