#pragma once
/// @file analysis/message_text.hpp
/// The text of the analysis layer's error messages, without a formatting
/// library (the runtime depends on Eigen and Boost only).

#include <charconv>
#include <cstdio>
#include <string>
#include <type_traits>

namespace tripodyn::analysis {

namespace detail {
/// A number as printf's %g with `digits` significant digits.
struct General {
  double x;
  int digits = 6;
};
inline std::string to_text(const std::string& s) { return s; }
inline std::string to_text(const char* s) { return s; }
inline std::string to_text(General g) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", g.digits, g.x);
  return b;
}
template <class T>
  requires std::is_arithmetic_v<T>
std::string to_text(T x) {
  if constexpr (std::is_floating_point_v<T>) {
    char b[32];
    return std::string(b, std::to_chars(b, b + sizeof b, x).ptr);  // the shortest text that reads back as x
  } else {
    return std::to_string(x);
  }
}
/// The message of an error: its pieces as text, in order.
template <class... T>
std::string message(const T&... parts) {
  return (std::string{} + ... + to_text(parts));
}
}  // namespace detail

}  // namespace tripodyn::analysis
