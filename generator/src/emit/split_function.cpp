// A function too long for the compiler written as a chain of parts
// (split_function.hpp). g++ -O3 takes time superlinear in the length of one
// straight-line function: romeo's (37 coordinates) inverse dynamics
// derivatives, 16 300 statements, took 118 s and 1.56 GB in one piece and
// 23 s and 377 MB as 33 parts of 500 statements (docs/build-time.md).

#include "split_function.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace tripodyn::gen::detail {

namespace {

bool is_comment(const std::string& line) { return line.rfind("//", 0) == 0; }

// The name a statement declares ("const double x12 = ..." -> "x12"); empty for an output or a comment.
std::string declared_name(const std::string& line) {
  if (line.rfind("const ", 0) != 0) return "";
  const auto eq = line.find(" = ");
  if (eq == std::string::npos) return "";
  const auto space = line.rfind(' ', eq - 1);
  return line.substr(space + 1, eq - space - 1);
}

// The identifiers a statement reads, outside comments and member accesses
// (`t.s[3]` reads t, not s), numbers skipped whole (1e-05 names no e).
std::set<std::string> identifiers_read(const std::string& line) {
  std::set<std::string> out;
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t i = 0; i < line.size();) {
    const char c = line[i];
    if (c == '/' && i + 1 < line.size() && line[i + 1] == '/') {  // to the end of this physical line
      i = line.find('\n', i);
      if (i == std::string::npos) break;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < line.size() && std::isdigit(static_cast<unsigned char>(line[i + 1])))) {
      while (i < line.size() && (word(line[i]) || line[i] == '.' ||
                                 ((line[i] == '-' || line[i] == '+') && (line[i - 1] == 'e' || line[i - 1] == 'E'))))
        ++i;
    } else if (word(c)) {
      const std::size_t start = i;
      while (i < line.size() && word(line[i])) ++i;
      if (start == 0 || line[start - 1] != '.') out.insert(line.substr(start, i - start));
    } else {
      ++i;
    }
  }
  return out;
}

// The parts' parameter list: the function's own parameters that its body
// names (an unused one left out), types of the model's struct qualified
// (the parts live outside it), and the live values.
std::vector<std::string> part_params(const std::vector<std::string>& used, const std::string& scope) {
  std::vector<std::string> out;
  for (std::string p : used) {
    if (p.find("/*") != std::string::npos) continue;
    for (const std::string type : {"Trig&", "Constants&"})
      if (const auto at = p.find("const " + type); at != std::string::npos) p.insert(at + 6, scope);
    out.push_back(p);
  }
  out.push_back("double* live");
  return out;
}

struct Parts {
  std::vector<std::vector<const std::string*>> lines;  // each part's statements (and comments), in order
  std::map<std::string, int> slot;                     // a value a later part reads -> its entry of live
  std::vector<std::vector<std::string>> loads;         // per part: the values it reads from live
  int slots = 0;
};

// Statements in parts of `per_part`; a value one part declares and a later one reads goes through
// live[slot], a slot freed once its last reader has loaded it (the register schedule keeps few values
// alive, so few cross). A scalar result is read after the last part.
Parts plan_parts(const std::vector<std::string>& lines, int per_part, bool returns_scalar) {
  Parts p;
  int in_part = per_part;
  for (const auto& line : lines) {
    if (in_part >= per_part) {
      p.lines.emplace_back();
      in_part = 0;
    }
    p.lines.back().push_back(&line);
    in_part += is_comment(line) ? 0 : 1;
  }
  const int n = static_cast<int>(p.lines.size());
  std::map<std::string, int> declared_in, last_reader;
  p.loads.resize(p.lines.size());
  for (int k = 0; k < n; ++k)
    for (const std::string* line : p.lines[static_cast<std::size_t>(k)]) {
      for (const auto& w : identifiers_read(*line))
        if (const auto d = declared_in.find(w); d != declared_in.end() && d->second < k && last_reader[w] < k) {
          p.loads[static_cast<std::size_t>(k)].push_back(w);  // once per part, at its start
          last_reader[w] = k;
        }
      if (const std::string name = declared_name(*line); !name.empty()) {
        declared_in[name] = k;
        last_reader[name] = k;
      }
    }
  if (returns_scalar) last_reader["result"] = n;
  std::set<int> free_slots;
  for (int k = 0; k < n; ++k) {
    for (const auto& w : p.loads[static_cast<std::size_t>(k)])
      if (last_reader[w] == k) free_slots.insert(p.slot.at(w));  // loaded at the part's start: reusable below
    for (const std::string* line : p.lines[static_cast<std::size_t>(k)])
      if (const std::string name = declared_name(*line); !name.empty() && last_reader[name] > k) {
        if (free_slots.empty()) free_slots.insert(p.slots++);
        p.slot[name] = *free_slots.begin();
        free_slots.erase(free_slots.begin());
      }
  }
  return p;
}

void write_part(std::ostringstream& out, const std::string& name, int k, int n, const Parts& p, const std::vector<std::string>& params) {
  std::vector<std::string> body;
  for (const auto& w : p.loads[static_cast<std::size_t>(k)]) body.push_back(fmt::format("const double {} = live[{}];", w, p.slot.at(w)));
  for (const std::string* line : p.lines[static_cast<std::size_t>(k)]) {
    body.push_back(*line);
    const std::string declared = declared_name(*line);
    if (const auto s = p.slot.find(declared); !declared.empty() && s != p.slot.end())
      body.push_back(fmt::format("live[{}] = {};", s->second, declared));
  }
  out << "\n// " << name << ": part " << k + 1 << " of " << n << "\n[[gnu::noinline]] TRIPODYN_EMITTED void " << name << "_part"
      << k << "(" << joined(parameters_used_by(params, body), ", ") << ") {\n";
  for (const auto& line : body) out << "  " << line << "\n";
  out << "}\n";
}

}  // namespace

bool write_split_function(std::ostringstream& out, const std::string& scope, const FunctionSpec& f,
                          const std::vector<std::string>& params, const ExpressionGraph::Emitted& code, const SplitLimits& limits) {
  const auto statements = std::count_if(code.lines.begin(), code.lines.end(), [](const auto& l) { return !is_comment(l); });
  if (statements <= limits.split_above || code.vector_statements > 0 || limits.split_above < 1) return false;
  const Parts p = plan_parts(code.lines, limits.per_part(), f.returns_scalar);
  const int n = static_cast<int>(p.lines.size());
  const std::string part_name = scope.substr(0, scope.size() - 2) + "_" + f.name;  // "romeo::" -> romeo_inverse_dynamics
  const std::vector<std::string> own = part_params(params, scope);
  out << "\nnamespace {\n// " << f.name << " has " << statements << " statements, more than " << limits.split_above
      << ": it is written as " << n << " parts of at most " << limits.per_part()
      << ",\n// which g++ compiles in much less time and memory than one function; the values a\n// part reads from an "
         "earlier one are passed in `live`.\n";
  for (int k = 0; k < n; ++k) write_part(out, part_name, k, n, p, own);
  std::vector<std::string> args;
  for (std::size_t i = 0; i + 1 < own.size(); ++i) args.push_back(own[i].substr(own[i].find_last_of(" *&") + 1));
  args.push_back("live");
  out << "\n}  // namespace\n\n// " << f.doc << "\n// " << code.count.summary() << "\n"
      << (f.returns_scalar ? "double " : "void ") << scope << f.name << "(" << joined(params, ", ") << ") {\n"
      << "  double live[" << std::max(p.slots, 1) << "];  // the values a part passes to later ones\n";
  for (int k = 0; k < n; ++k) out << "  " << part_name << "_part" << k << "(" << joined(args, ", ") << ");\n";
  if (f.returns_scalar) out << "  return live[" << p.slot.at("result") << "];\n";
  out << "}\n";
  return true;
}

}  // namespace tripodyn::gen::detail
