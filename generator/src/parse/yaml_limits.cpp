// What a model file may be as YAML, checked before the tree is built: text
// (no NUL byte) of at most kMaxFileBytes, one document, no aliases (a few
// hundred bytes of nested aliases expand to billions of nodes when walked),
// collections nested at most kMaxYamlDepth deep.

#include <yaml-cpp/eventhandler.h>

#include <sstream>

#include "model_reader.hpp"

namespace tripodyn::gen::detail {

namespace {

// Watches the parser's events; the first problem found is kept.
class Limits : public YAML::EventHandler {
 public:
  std::optional<std::pair<YAML::Mark, std::string>> problem;

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    note(mark, "YAML aliases (*name) are not supported in a model file: write the value out");
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  std::size_t depth_ = 0;
  void open(const YAML::Mark& mark) {
    if (++depth_ > kMaxYamlDepth)
      note(mark, "YAML collections nest more than " + std::to_string(kMaxYamlDepth) + " deep (a model file needs 5)");
  }
  void note(const YAML::Mark& mark, std::string why) {
    if (!problem) problem = {{mark, std::move(why)}};
  }
};

SourceLocation place(const YAML::Mark& m) { return m.is_null() ? SourceLocation{1, 1} : SourceLocation{m.line + 1, m.column + 1}; }

}  // namespace

std::optional<Diagnostic> ModelReader::yaml_limits(const std::string& text) const {
  auto diagnostic = [&](SourceLocation w, std::string msg) {
    return Diagnostic{file_, w.line, w.column, std::move(msg)};
  };
  if (text.size() > kMaxFileBytes)
    return diagnostic({1, 1}, "the file is too large (" + std::to_string(text.size()) + " bytes; a model file has at most " +
                                  std::to_string(kMaxFileBytes) + ")");
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    int line = 1, column = 1;
    for (std::size_t i = 0; i < nul; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    return diagnostic({line, column}, "the file holds a NUL byte (a model file is text)");
  }
  std::istringstream in(text);
  YAML::Parser parser(in);
  Limits limits;
  bool first_read = false;
  const std::string second_document = "a second YAML document ('---' or '...' ends the first): a model file is one document";
  try {
    parser.HandleNextDocument(limits);
    first_read = true;
    if (limits.problem) return diagnostic(place(limits.problem->first), limits.problem->second);
    // a second document: its start is where the parser stands after the first
    struct Start : Limits {
      std::optional<YAML::Mark> at;
      void OnDocumentStart(const YAML::Mark& m) override { at = m; }
    } second;
    if (parser.HandleNextDocument(second))
      return diagnostic(second.at ? place(*second.at) : SourceLocation{1, 1}, second_document);
  } catch (const YAML::Exception& e) {
    // in the first document a syntax error, which YAML::Load reports with its
    // hints; after it, a second document, broken or not, is refused as such
    if (first_read) return diagnostic(place(e.mark), second_document);
  }
  return std::nullopt;
}

}  // namespace tripodyn::gen::detail
