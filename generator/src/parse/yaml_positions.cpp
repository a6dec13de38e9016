// Places in a model file: the file:line:column of a YAML node, of one
// character inside a scalar, and of an unclosed flow collection that
// yaml-cpp reports far from where it was opened.

#include <cstdlib>

#include "model_reader.hpp"

namespace tripodyn::gen::detail {

using GiNaC::ex;

SourceLocation ModelReader::at(const YAML::Node& n) const {
  if (!n) return {1, 1};  // a node that does not exist has no place; callers avoid this
  YAML::Mark m = n.Mark();
  if (n.IsNull()) {
    const auto k = null_value_key_.find({m.line, m.column});
    if (k != null_value_key_.end()) m = k->second;
  }
  if (m.is_null()) return {1, 1};
  return {m.line + 1, m.column + 1};
}

// Where character `index` of a scalar's value stands in the file. The value
// is what yaml-cpp made of the source (quotes removed, escapes decoded, lines
// folded), so the source is walked from the scalar's mark, matching the
// value's non-blank characters one by one; blanks and line breaks may differ.
// Where the walk does not add up, the scalar's own place is the answer.
SourceLocation ModelReader::locate(const YAML::Node& n, std::size_t index) const {
  const SourceLocation fallback = at(n);
  const std::string value = n.Scalar();
  const YAML::Mark m = n.Mark();
  if (m.is_null() || index >= value.size() || m.line < 0 || static_cast<std::size_t>(m.line) >= lines_.size())
    return fallback;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::size_t want = 0;  // non-blank characters of the value before `index`
  for (std::size_t i = 0; i < index; ++i)
    if (!blank(value[i])) ++want;
  if (blank(value[index])) return fallback;

  std::size_t line = static_cast<std::size_t>(m.line), col = static_cast<std::size_t>(m.column);
  auto here = [&]() -> char { return col < lines_[line].size() ? lines_[line][col] : '\n'; };
  auto next_line = [&]() -> bool {
    if (line + 1 >= lines_.size()) return false;
    ++line;
    col = 0;
    return true;
  };
  // node properties (&anchor, !tag) come before the scalar itself
  while (here() == '&' || here() == '!') {
    while (!blank(here())) ++col;
    while (here() == ' ' || here() == '\t') ++col;
  }
  const char style = here();
  if (style == '"' || style == '\'') {
    ++col;
  } else if (style == '|' || style == '>') {
    if (!next_line()) return fallback;  // the header line holds only indicators and a comment
  }
  for (std::size_t seen = 0;;) {
    // skip blanks and line breaks of the source
    while (blank(here())) {
      if (col >= lines_[line].size()) {
        if (!next_line()) return fallback;
      } else {
        ++col;
      }
    }
    // one character of the value, as written in the source
    std::size_t width = 1;
    bool value_blank = false;
    if (style == '"' && here() == '\\') {
      const char e = col + 1 < lines_[line].size() ? lines_[line][col + 1] : '\n';
      if (e == '\n') {  // an escaped line break joins the lines
        if (!next_line()) return fallback;
        continue;
      }
      width = e == 'x' ? 4 : e == 'u' ? 6 : e == 'U' ? 10 : 2;
      value_blank = e == 'n' || e == 't' || e == 'r' || e == ' ' || e == '\t';
      if (e == 'x' || e == 'u' || e == 'U') {
        const std::string hex = lines_[line].substr(col + 2, width - 2);
        const long code = std::strtol(hex.c_str(), nullptr, 16);
        value_blank = code == ' ' || code == '\t' || code == '\n' || code == '\r';
      }
    } else if (style == '\'' && here() == '\'' && col + 1 < lines_[line].size() && lines_[line][col + 1] == '\'') {
      width = 2;  // '' stands for one quote
    } else if ((style == '"' || style == '\'') && here() == style) {
      return fallback;  // the closing quote: the walk went wrong
    }
    if (!value_blank) {
      if (seen == want) {
        if (width == 1 && here() != value[index]) return fallback;
        return {static_cast<int>(line) + 1, static_cast<int>(col) + 1};
      }
      ++seen;
    }
    col += width;
  }
}

void ModelReader::note_null_values(const YAML::Node& n, int depth) {
  if (depth > 64) return;  // aliases could make the tree deep; a model file is shallow
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (kv.second.IsNull()) {
        const YAML::Mark m = kv.second.Mark();
        null_value_key_.emplace(std::make_pair(m.line, m.column), kv.first.Mark());
      } else {
        note_null_values(kv.second, depth + 1);
      }
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n) note_null_values(item, depth + 1);
  }
}

// yaml-cpp reports an unclosed '{' or '[' where it gives up, often lines
// later (the next lines are read as part of the collection). The brackets
// are matched here, skipping quoted scalars and comments; a flow collection
// that is open where yaml-cpp stopped and never closed is the mistake.
std::optional<Diagnostic> ModelReader::unclosed_flow(const YAML::Mark& stop, const std::string& why) const {
  struct Open {
    char c;
    std::size_t line, col;
  };
  std::vector<Open> stack, open_at_stop;
  bool stopped = false;
  char quote = 0;
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const std::string& s = lines_[l];
    char prev = 0;  // the previous token character on this line; 0 at its start
    bool mismatch = false;
    for (std::size_t c = 0; c <= s.size() && !mismatch; ++c) {
      if (!stopped && (static_cast<int>(l) > stop.line || (static_cast<int>(l) == stop.line && static_cast<int>(c) >= stop.column))) {
        open_at_stop = stack;
        stopped = true;
      }
      if (c == s.size()) break;
      const char ch = s[c];
      if (quote) {
        if (quote == '"' && ch == '\\') {
          ++c;
        } else if (quote == '\'' && ch == '\'' && c + 1 < s.size() && s[c + 1] == '\'') {
          ++c;
        } else if (ch == quote) {
          quote = 0;
          prev = ch;
        }
        continue;
      }
      if (ch == ' ' || ch == '\t') continue;
      const bool after_blank = c > 0 && (s[c - 1] == ' ' || s[c - 1] == '\t');
      if (ch == '#' && (c == 0 || after_blank)) break;  // a comment
      const bool node_start = prev == 0 || prev == '[' || prev == '{' || prev == ',' ||
                              ((prev == ':' || prev == '-' || prev == '?') && after_blank);
      if ((ch == '"' || ch == '\'') && node_start) {
        quote = ch;
      } else if ((ch == '[' || ch == '{') && (node_start || !stack.empty())) {
        stack.push_back({ch, l, c});
      } else if ((ch == ']' || ch == '}') && !stack.empty()) {
        if (ch == (stack.back().c == '[' ? ']' : '}'))
          stack.pop_back();
        else
          mismatch = true;  // the innermost open collection is never closed
      }
      prev = ch;
    }
    if (mismatch) break;
  }
  if (!stopped) open_at_stop = stack;
  // the innermost collection open both where yaml-cpp stopped and at the end
  std::size_t common = 0;
  while (common < stack.size() && common < open_at_stop.size() && stack[common].line == open_at_stop[common].line &&
         stack[common].col == open_at_stop[common].col)
    ++common;
  if (common == 0) return std::nullopt;
  const Open& o = stack[common - 1];
  return Diagnostic{file_, static_cast<int>(o.line) + 1, static_cast<int>(o.col) + 1,
                    std::string("YAML syntax: '") + o.c + "' is never closed by a matching '" + (o.c == '[' ? ']' : '}') +
                        "' (the YAML parser stopped at line " + std::to_string(stop.line + 1) + ", column " +
                        std::to_string(stop.column + 1) + ": " + why + ")"};
}
}  // namespace tripodyn::gen::detail
