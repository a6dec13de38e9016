// The structure of a URDF file checked in one pass over its text, before
// TinyXML (which recurses once per nested element and accepts several root
// elements and unknown entities) reads it: see urdf_reader.hpp.

#include <cstring>

#include "urdf_reader.hpp"

namespace tripodyn::gen::urdf_detail {
namespace {

class Scanner {
 public:
  Scanner(const std::string& text, const std::string& file) : t_(text), file_(file) {}

  std::optional<Diagnostic> run() {
    while (i_ < t_.size()) {
      if (t_[i_] == '&') {
        if (auto d = entity()) return d;
      } else if (t_[i_] == '<') {
        if (auto d = markup()) return d;
      } else {
        advance(1);
      }
    }
    return std::nullopt;
  }

 private:
  const std::string& t_;
  const std::string& file_;
  std::size_t i_ = 0;
  int line_ = 1, column_ = 1;
  std::size_t depth_ = 0, elements_ = 0;
  bool seen_root_ = false;

  Diagnostic at(int line, int column, std::string message) const { return {file_, line, column, std::move(message)}; }
  bool starts(const char* s) const { return t_.compare(i_, std::strlen(s), s) == 0; }
  void advance(std::size_t n) {
    for (std::size_t k = 0; k < n && i_ < t_.size(); ++k, ++i_) {
      if (t_[i_] == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
    }
  }
  /// Moves past `end`; false if the text ends first.
  bool skip_past(const char* end) {
    const std::size_t at = t_.find(end, i_);
    if (at == std::string::npos) return false;
    advance(at + std::strlen(end) - i_);
    return true;
  }

  /// &name; : the five entities of XML and character references only (no DTD is read).
  std::optional<Diagnostic> entity() {
    const int line = line_, column = column_;
    const std::size_t semi = t_.find(';', i_);
    const std::string name = semi == std::string::npos || semi - i_ > 12 ? "" : t_.substr(i_ + 1, semi - i_ - 1);
    bool ok = name == "lt" || name == "gt" || name == "amp" || name == "quot" || name == "apos";
    if (!ok && name.size() >= 2 && name[0] == '#') {
      const bool hex = name[1] == 'x';
      const std::string digits = name.substr(hex ? 2 : 1);
      ok = !digits.empty() && digits.find_first_not_of(hex ? "0123456789abcdefABCDEF" : "0123456789") == std::string::npos;
    }
    if (!ok)
      return at(line, column, name.empty() ? "XML: '&' that does not start an entity (write &amp;)"
                                           : "XML: undefined entity '&" + name +
                                                 ";' (a URDF file may use &lt; &gt; &amp; &quot; &apos; and character references)");
    advance(semi + 1 - i_);
    return std::nullopt;
  }

  std::optional<Diagnostic> markup() {
    const int line = line_, column = column_;
    if (starts("<!--")) {
      if (!skip_past("-->")) return at(line, column, "XML: the comment is never closed (no -->)");
      return std::nullopt;
    }
    if (starts("<![CDATA[")) {
      if (!skip_past("]]>")) return at(line, column, "XML: the CDATA section is never closed (no ]]>)");
      return std::nullopt;
    }
    if (starts("<?")) {
      if (!skip_past("?>")) return at(line, column, "XML: the processing instruction is never closed (no ?>)");
      return std::nullopt;
    }
    if (starts("<!")) {
      const std::size_t end = t_.find('>', i_);
      if (end == std::string::npos || t_.substr(i_, end - i_).find('[') != std::string::npos)
        return at(line, column, "XML: a DOCTYPE with declarations is not supported in a URDF file (no entity may be defined)");
      advance(end + 1 - i_);
      return std::nullopt;
    }
    const bool closing = starts("</");
    // the tag, with its attribute values (which may hold '>' and entities)
    advance(1);
    char quote = 0;
    bool empty_element = false;
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (quote) {
        if (c == quote) quote = 0;
        if (c == '&') {
          if (auto d = entity()) return d;
          continue;
        }
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '<') {
        return at(line, column, "XML: a tag is not closed before the next '<'");
      } else if (c == '>') {
        empty_element = i_ > 0 && t_[i_ - 1] == '/';
        break;
      }
      advance(1);
    }
    if (i_ >= t_.size()) return at(line, column, "XML: the tag is never closed (no '>')");
    advance(1);
    if (closing) {
      if (depth_ > 0) --depth_;  // a mismatched end tag is TinyXML's to report
      return std::nullopt;
    }
    if (depth_ == 0 && seen_root_)
      return at(line, column, "XML: a second root element (an XML file has one root element, <robot>)");
    seen_root_ = true;
    if (++elements_ > kMaxXmlElements)
      return at(line, column, "XML: more than " + std::to_string(kMaxXmlElements) + " elements (the limit of a URDF file)");
    if (!empty_element && ++depth_ > kMaxXmlDepth)
      return at(line, column, "XML: elements nest more than " + std::to_string(kMaxXmlDepth) + " deep (a URDF file needs 4)");
    return std::nullopt;
  }
};

}  // namespace

std::optional<Diagnostic> xml_structure_problem(const std::string& text, const std::string& file) {
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    return Diagnostic{file, 1, 1, "the file holds a NUL byte (a URDF file is text)"};
  return Scanner(text, file).run();
}

}  // namespace tripodyn::gen::urdf_detail
