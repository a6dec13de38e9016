// One reader per top-level key of a model file (parameters, derived,
// coordinates, gravity, frames, bodies, contacts, pinned_contacts), and the
// field readers they share. Each reports its mistakes and keeps going.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "model_reader.hpp"

namespace tripodyn::gen::detail {

using GiNaC::ex;

bool ModelReader::expect_map(const YAML::Node& n, const std::string& what) {
  if (n.IsMap()) return true;
  error(n, what + " must be a mapping");
  return false;
}
// The limits keep the generator's time and memory bounded (docs/model-format.md, "Limits").
bool ModelReader::within_limit(const YAML::Node& n, const std::string& what, std::size_t limit) {
  if (n.size() <= limit) return true;
  error(n, what + ": " + std::to_string(n.size()) + " entries, more than the limit of " + std::to_string(limit));
  return false;
}
bool ModelReader::expect_seq(const YAML::Node& n, const std::string& what) {
  if (n.IsSequence()) return true;
  error(n, what + " must be a list");
  return false;
}
// Reports keys of `n` not in `allowed`, and keys given twice (yaml-cpp
// keeps both, and a lookup would silently see only the first).
void ModelReader::check_keys(const YAML::Node& n, const std::vector<std::string>& allowed, const std::string& what) {
  std::map<std::string, SourceLocation> seen;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      error(kv.first, "unknown key '" + clip(key) + "' in " + what + " (expected one of: " + list + ")");
    } else if (const auto first = seen.find(key); first != seen.end()) {
      error(kv.first, "key '" + key + "' is given twice in " + what + " (first at line " +
                          std::to_string(first->second.line) + ")");
    } else {
      seen[key] = at(kv.first);
    }
  }
}
std::optional<std::string> ModelReader::scalar(const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) {
    error(n, what + (n.IsNull() ? " has no value" : " must be a single value"));
    return std::nullopt;
  }
  return n.Scalar();
}
std::optional<std::string> ModelReader::name_field(const YAML::Node& parent, const std::string& key, const std::string& what) {
  const YAML::Node n = parent[key];
  if (!n) {
    error(parent, what + ": missing '" + key + "'");
    return std::nullopt;
  }
  const std::string label = key == "model" ? "model name" : what + " " + key;
  auto s = scalar(n, label);
  if (!s) return std::nullopt;
  if (const std::string why = name_problem(*s); !why.empty()) {
    error(n, label + " '" + clip(*s) + "' " + why);
    return std::nullopt;
  }
  return s;
}
// Free text (doc, description) goes into comments and string literals of
// the generated code: one line, no control character (a tab or NUL would
// be written as it is), and no backslash at its end (that would continue a
// comment onto the next line). Blanks at the end are dropped.
std::string ModelReader::text_field(const YAML::Node& n, const std::string& what) {
  if (!n || n.IsNull()) return "";
  if (!n.IsScalar()) {
    error(n, what + " must be a single line of text");
    return "";
  }
  std::string t = n.Scalar();
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r' || t.back() == ' ' || t.back() == '\t')) t.pop_back();
  if (t.find_first_of("\n\r") != std::string::npos) {
    error(n, what + " must be a single line of text");
    return "";
  }
  const auto control = std::find_if(t.begin(), t.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
  if (control != t.end()) {
    const unsigned code = static_cast<unsigned char>(*control);
    error(n, what + " holds a control character (" + (code == '\t' ? std::string("a tab") : "code " + std::to_string(code)) +
                 "); write plain text");
    return "";
  }
  if (t.size() > kMaxExpressionLength) {
    error(n, what + " is too long (" + std::to_string(t.size()) + " characters; at most " + std::to_string(kMaxExpressionLength) + ")");
    return "";
  }
  if (!t.empty() && t.back() == '\\') {
    error(n, what + " may not end with a backslash");
    return "";
  }
  return t;
}

bool ModelReader::declare(const YAML::Node& where, const std::string& name, const std::string& kind) {
  if (!is_identifier(name) || name.size() > kMaxNameLength) {
    error(where, kind + " name '" + clip(name) + "' " + name_problem(name));
    if (is_identifier(name)) {  // too long: its uses are not reported again
      kind_[name] = kind;
      broken_.insert(name);
    }
    return false;
  }
  std::string why = name_problem(name);
  if (name == "pi") why = "is reserved (the constant pi)";
  if (expression_functions().count(name)) why = "is reserved (a function)";
  if (ginac_constants().count(name)) why = "is reserved (a constant of GiNaC's expression reader)";
  if (!why.empty()) {
    error(where, kind + " name '" + name + "' " + why);
    if (name != "pi" && !expression_functions().count(name)) {
      kind_[name] = kind;  // later uses are not reported again
      broken_.insert(name);
    }
    return false;
  }
  if (kind_.count(name)) {
    const std::string first = std::to_string(declared_at_[name].line);
    if (kind_[name] == kind)
      error(where, kind + " '" + name + "' is defined twice (first at line " + first + ")");
    else
      error(where, kind + " '" + name + "' is already defined as a " + kind_[name] + " (line " + first + ")");
    return false;
  }
  kind_[name] = kind;
  declared_at_[name] = at(where);
  return true;
}

void ModelReader::read_parameters(const YAML::Node& n) {
  if (!n) return;
  if (!expect_map(n, "parameters")) return;
  if (!within_limit(n, "parameters", kMaxParameters)) return;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    if (!declare(kv.first, name, "parameter")) continue;
    Parameter p;
    p.name = name;
    p.where = at(kv.first);
    broken_.insert(name);  // until its value is read
    // yaml-cpp nodes are references: assigning one would overwrite the file's node, so reset()
    YAML::Node value;
    value.reset(kv.second);
    if (kv.second.IsMap()) {
      check_keys(kv.second, {"value", "baked", "doc"}, "parameter '" + name + "'");
      const YAML::Node given = kv.second["value"];  // reset() would throw on a missing node
      if (!given) {
        error(kv.second, "parameter '" + name + "': missing 'value'");
        continue;
      }
      value.reset(given);
      if (kv.second["baked"]) {
        const std::string b = kv.second["baked"].Scalar();
        if (b != "true" && b != "false") {
          error(kv.second["baked"], "parameter '" + name + "': baked must be true or false");
          continue;
        }
        p.runtime = b != "true";
      }
      p.doc = text_field(kv.second["doc"], "parameter '" + name + "' doc");
    }
    // --set name=value: its text is read in place of the file's, through the
    // same checks; its mistakes are reported at the parameter, saying so
    const auto over = std::find_if(overrides_.begin(), overrides_.end(), [&](const auto& o) { return o.name == name; });
    const std::size_t diags_before = diags_.size();
    if (over != overrides_.end()) value.reset(YAML::Node(over->value));
    defining_ = name;
    substitute_baked_ = true;
    auto v = constant_value(value, "parameter '" + name + "'");
    substitute_baked_ = false;
    defining_.clear();
    if (over != overrides_.end()) {
      for (std::size_t k = diags_before; k < diags_.size(); ++k) {
        diags_[k].line = p.where.line;
        diags_[k].column = p.where.column;
        diags_[k].message = "--set " + over->name + "=" + clip(over->value) + ": " + diags_[k].message;
      }
      if (v) spec_.overrides.push_back(*over);
    }
    if (!v) continue;
    p.value = *v;
    p.value_text = one_line(value.Scalar());
    p.symbol = GiNaC::symbol(name);
    table_[name] = p.symbol;
    if (!p.runtime) substitutions_[p.symbol] = *v;
    broken_.erase(name);
    spec_.parameters.push_back(p);
  }
}

// The overrides themselves, before the file's parameters are read: each
// names a parameter of the file (a typo would silently sweep nothing), once,
// with a value on one line. False if any is wrong (then nothing is read).
bool ModelReader::check_overrides(const YAML::Node& parameters) {
  std::vector<std::string> names;  // the file's parameters, in its order
  if (parameters && parameters.IsMap())
    for (const auto& kv : parameters)
      if (kv.first.IsScalar()) names.push_back(kv.first.Scalar());
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  const SourceLocation where = parameters ? at(parameters) : SourceLocation{1, 1};
  const std::size_t before = diags_.size();
  std::set<std::string> given;
  for (const auto& o : overrides_) {
    const std::string shown = "--set " + clip(o.name) + "=" + clip(o.value);
    if (!given.insert(o.name).second)
      error(where, shown + ": the parameter '" + clip(o.name) + "' is given twice");
    else if (std::find(names.begin(), names.end(), o.name) == names.end())
      error(where, shown + ": the model has no parameter '" + clip(o.name) + "' (its parameters: " +
                       (list.empty() ? std::string("none") : clip(list)) + ")");
    else if (std::any_of(o.value.begin(), o.value.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
      error(where, shown + ": the value holds a control character");
  }
  return diags_.size() == before;
}

void ModelReader::read_derived(const YAML::Node& n) {
  if (!n) return;
  if (!expect_map(n, "derived")) return;
  if (!within_limit(n, "derived", kMaxParameters)) return;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    if (!declare(kv.first, name, "derived parameter")) continue;
    defining_ = name;
    auto e = expression(kv.second, "derived '" + name + "'", false);
    defining_.clear();
    if (!e || !real_at_defaults(kv.second, *e, "derived '" + name + "'")) {
      broken_.insert(name);
      continue;
    }
    const GiNaC::symbol placeholder(name);
    table_[name] = placeholder;
    substitutions_[placeholder] = last_full_;
    named_substitutions_[placeholder] = *e;
    spec_.derived.push_back({name, one_line(kv.second.Scalar()), *e, at(kv.first)});
  }
}

void ModelReader::read_coordinates(const YAML::Node& n) {
  if (!n) {
    error(SourceLocation{1, 1}, "missing 'coordinates'");
    return;
  }
  if (!expect_seq(n, "coordinates")) return;
  if (!within_limit(n, "coordinates", kMaxCoordinates)) return;
  for (const auto& item : n) {
    Coordinate c;
    YAML::Node name_node;
    name_node.reset(item);
    if (item.IsMap()) {
      if (item.size() != 1) {
        error(item, "a coordinate is written as 'name' or 'name: description'");
        continue;
      }
      name_node.reset(item.begin()->first);
      c.doc = text_field(item.begin()->second, "coordinate '" + item.begin()->first.Scalar() + "' description");
    } else if (!item.IsScalar()) {
      error(item, "a coordinate is written as 'name' or 'name: description'");
      continue;
    }
    c.name = name_node.Scalar();
    c.where = at(name_node);
    if (!declare(name_node, c.name, "coordinate")) continue;
    GiNaC::symbol q(c.name);
    table_[c.name] = q;
    coordinate_names_.insert(c.name);
    spec_.coordinates.push_back(c);
    spec_.q.push_back(q);
  }
  if (spec_.coordinates.empty() && n.size() == 0) error(n, "coordinates: the list is empty");
}

std::optional<std::array<ex, 3>> ModelReader::vector3(const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || n.size() != 3) {
    error(n, what + " must be a list of three expressions");
    return std::nullopt;
  }
  std::array<ex, 3> v;
  for (int i = 0; i < 3; ++i) {
    auto e = expression(n[i], what, false);
    if (!e || !real_at_defaults(n[i], *e, what)) return std::nullopt;
    v[static_cast<std::size_t>(i)] = *e;
  }
  return v;
}

void ModelReader::read_gravity(const YAML::Node& root) {
  const YAML::Node n = root["gravity"];
  if (!n) {
    if (!kind_.count("g") || kind_["g"] == "coordinate") {
      error(SourceLocation{1, 1}, "missing 'gravity' (and no parameter 'g' for the default [0, 0, -g])");
      return;
    }
    if (broken_.count("g")) return;  // its definition was reported already
    spec_.gravity = {0, 0, -value_of("g")};
    return;
  }
  if (auto v = vector3(n, "gravity")) spec_.gravity = *v;
}

// The three forms, told apart by their keys; the first key of a second
// form is the mistake. Nullopt after the error.
std::optional<std::string> ModelReader::frame_form(const YAML::Node& n, const std::string& frame) {
  std::string form;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    const std::string this_form = key == "theta" || key == "d" || key == "a" || key == "alpha" ? "D-H entries (theta, d, a, alpha)"
                                  : key == "floating" || key == "steps"                      ? key
                                                                                             : "";
    if (this_form.empty() || this_form == form) continue;
    if (!form.empty()) {
      error(kv.first, "frame '" + frame + "' has both " + form + " and " + this_form +
                          "; a frame is placed by exactly one of: D-H entries, floating, steps");
      return std::nullopt;
    }
    form = this_form;
  }
  if (form.empty()) {
    error(n, "frame '" + frame + "' needs one of: D-H entries (theta, d, a, alpha), floating, steps");
    return std::nullopt;
  }
  return form;
}

void ModelReader::add_frame_step(Frame& f, Step::Kind kind, int axis, const YAML::Node& node, const std::string& what) {
  auto e = expression(node, "frame '" + f.name + "' " + what, true);
  if (!e || !real_at_defaults(node, *e, "frame '" + f.name + "' " + what)) return;
  Step s{kind, axis, *e, one_line(node.Scalar()), at(node)};
  if (s.amount.is_zero()) return;  // an identity step changes nothing
  const std::size_t before = diags_.size();
  check_step(s, node, "frame '" + f.name + "' " + what);
  if (diags_.size() == before) f.steps.push_back(s);
}

// A 6-DOF base: position (x, y, z) then Z-Y-X Euler angles, R = Rz Ry Rx.
bool ModelReader::read_floating(Frame& f, const YAML::Node& fl) {
  if (!fl.IsSequence() || fl.size() != 6) {
    error(fl, "frame '" + f.name + "': floating takes six expressions: x, y, z, yaw (z), pitch (y), roll (x)");
    return false;
  }
  const std::array<std::pair<Step::Kind, int>, 6> order{{{Step::Kind::Translation, 0},
                                                         {Step::Kind::Translation, 1},
                                                         {Step::Kind::Translation, 2},
                                                         {Step::Kind::Rotation, 2},
                                                         {Step::Kind::Rotation, 1},
                                                         {Step::Kind::Rotation, 0}}};
  const std::array<const char*, 6> names{"x", "y", "z", "yaw", "pitch", "roll"};
  for (std::size_t i = 0; i < 6; ++i) add_frame_step(f, order[i].first, order[i].second, fl[i], std::string("floating ") + names[i]);
  return true;
}

// steps: a list of {rx|ry|rz|tx|ty|tz: expression}.
bool ModelReader::read_steps(Frame& f, const YAML::Node& st) {
  if (!expect_seq(st, "frame '" + f.name + "' steps")) return false;
  static const std::map<std::string, std::pair<Step::Kind, int>> kinds = {
      {"rx", {Step::Kind::Rotation, 0}},    {"ry", {Step::Kind::Rotation, 1}},
      {"rz", {Step::Kind::Rotation, 2}},    {"tx", {Step::Kind::Translation, 0}},
      {"ty", {Step::Kind::Translation, 1}}, {"tz", {Step::Kind::Translation, 2}}};
  for (const auto& item : st) {
    if (!item.IsMap() || item.size() != 1 || !kinds.count(item.begin()->first.Scalar())) {
      const bool named = item.IsMap() && item.size() == 1;
      error(named ? item.begin()->first : item,
            "frame '" + f.name + "': " + (named ? "unknown step '" + clip(item.begin()->first.Scalar()) + "'; " : "") +
                "a step is one of {rx|ry|rz|tx|ty|tz: expression}");
      continue;
    }
    const auto& [kind, axis] = kinds.at(item.begin()->first.Scalar());
    add_frame_step(f, kind, axis, item.begin()->second, item.begin()->first.Scalar());
  }
  return true;
}

void ModelReader::read_frame(const YAML::Node& n) {
  if (!expect_map(n, "a frame")) return;
  check_keys(n, {"name", "parent", "theta", "d", "a", "alpha", "floating", "steps", "doc"}, "frame");
  auto name = name_field(n, "name", "frame");
  if (!name) return;
  Frame f;
  f.name = *name;
  f.where = at(n["name"]);
  if (f.name == "world") {
    error(n["name"], "frame name 'world' is reserved for the fixed root frame");
    return;
  }
  if (const auto first = std::find_if(spec_.frames.begin(), spec_.frames.end(), [&](const Frame& o) { return o.name == f.name; });
      first != spec_.frames.end()) {
    error(n["name"], "frame '" + f.name + "' is defined twice (first at line " + std::to_string(first->where.line) + ")");
    return;
  }
  text_field(n["doc"], "frame '" + f.name + "' doc");
  auto parent = name_field(n, "parent", "frame '" + f.name + "'");
  if (!parent) return;
  f.parent = *parent;
  f.parent_where = at(n["parent"]);
  const auto form = frame_form(n, f.name);
  if (!form) return;
  if (*form != "floating" && *form != "steps") {
    // Standard D-H (thesis eq. 2.1): A = Rz(theta) Tz(d) Tx(a) Rx(alpha)
    if (n["theta"]) add_frame_step(f, Step::Kind::Rotation, 2, n["theta"], "theta");
    if (n["d"]) add_frame_step(f, Step::Kind::Translation, 2, n["d"], "d");
    if (n["a"]) add_frame_step(f, Step::Kind::Translation, 0, n["a"], "a");
    if (n["alpha"]) add_frame_step(f, Step::Kind::Rotation, 0, n["alpha"], "alpha");
  } else if (n["floating"]) {
    if (!read_floating(f, n["floating"])) return;
  } else if (!read_steps(f, n["steps"])) {
    return;
  }
  spec_.frames.push_back(f);
}

void ModelReader::read_frames(const YAML::Node& n) {
  if (!n) {
    error(SourceLocation{1, 1}, "missing 'frames'");
    return;
  }
  if (!expect_seq(n, "frames")) return;
  if (!within_limit(n, "frames", kMaxFrames)) return;
  for (const auto& item : n) read_frame(item);
}

void ModelReader::read_bodies(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "bodies")) return;
  if (!within_limit(n, "bodies", kMaxBodies)) return;
  std::map<std::string, SourceLocation> names;  // name -> where it was first given
  for (const auto& item : n) {
    if (!expect_map(item, "a body")) continue;
    check_keys(item, {"name", "frame", "mass", "com", "inertia", "unchecked", "doc"}, "body");
    auto name = name_field(item, "name", "body");
    if (!name) continue;
    if (const auto first = names.find(*name); first != names.end()) {
      error(item["name"], "body '" + *name + "' is defined twice (first at line " + std::to_string(first->second.line) + ")");
      continue;
    }
    names[*name] = at(item["name"]);
    text_field(item["doc"], "body '" + *name + "' doc");
    Body b;
    b.name = *name;
    b.where = at(item["name"]);
    auto frame = name_field(item, "frame", "body '" + b.name + "'");
    if (!frame) continue;
    b.frame = *frame;
    b.frame_where = at(item["frame"]);
    if (!item["mass"]) {
      error(item, "body '" + b.name + "': missing 'mass'");
      continue;
    }
    auto mass = expression(item["mass"], "body '" + b.name + "' mass", false);
    if (!mass) continue;
    b.mass = *mass;
    bool unchecked = false;  // a mass of 0 and any finite symmetric tensor allowed
    if (const YAML::Node u = item["unchecked"]) {
      if (!u.IsScalar() || (u.Scalar() != "true" && u.Scalar() != "false")) {
        error(u, "body '" + b.name + "': unchecked must be true or false");
        continue;
      }
      unchecked = u.Scalar() == "true";
    }
    const double mass_value = at_defaults(b.mass);
    if (!(mass_value > 0 || (unchecked && mass_value == 0)) || !std::isfinite(mass_value)) {
      error(item["mass"], "body '" + b.name + (!std::isfinite(mass_value) ? "': mass is not a real number at the default parameters"
                                               : unchecked                 ? "': mass may not be negative"
                                                                           : "': mass must be positive at the default parameters"));
      continue;
    }
    b.com = {0, 0, 0};
    if (item["com"]) {
      auto c = vector3(item["com"], "body '" + b.name + "' com");
      if (!c) continue;
      b.com = *c;
    }
    b.inertia = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    if (const YAML::Node in = item["inertia"]) {
      bool ok = true;
      if (in.IsMap() && in["diag"] && in.size() == 1) {
        auto d = vector3(in["diag"], "body '" + b.name + "' inertia diag");
        if (!d) continue;
        b.inertia = {(*d)[0], 0, 0, 0, (*d)[1], 0, 0, 0, (*d)[2]};
      } else if (in.IsSequence() && in.size() == 3) {
        for (int i = 0; i < 3 && ok; ++i) {
          auto row = vector3(in[i], "body '" + b.name + "' inertia row");
          if (!row) {
            ok = false;
            break;
          }
          for (int j = 0; j < 3; ++j) b.inertia[static_cast<std::size_t>(3 * i + j)] = (*row)[static_cast<std::size_t>(j)];
        }
      } else {
        error(in, "body '" + b.name + "': inertia is {diag: [Ixx, Iyy, Izz]} or three rows [[..], [..], [..]]");
        ok = false;
      }
      if (!ok) continue;
      const std::size_t before = diags_.size();
      check_inertia(b, in, unchecked);
      if (diags_.size() != before) continue;
    }
    spec_.bodies.push_back(b);
  }
}

void ModelReader::read_contacts(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "contacts")) return;
  if (!within_limit(n, "contacts", kMaxContacts)) return;
  std::map<std::string, SourceLocation> names;  // name -> where it was first given
  for (const auto& item : n) {
    if (!expect_map(item, "a contact")) continue;
    check_keys(item, {"name", "frame", "point", "doc"}, "contact");
    auto name = name_field(item, "name", "contact");
    if (!name) continue;
    if (const auto first = names.find(*name); first != names.end()) {
      error(item["name"], "contact '" + *name + "' is defined twice (first at line " + std::to_string(first->second.line) + ")");
      continue;
    }
    names[*name] = at(item["name"]);
    text_field(item["doc"], "contact '" + *name + "' doc");
    Contact c;
    c.name = *name;
    c.where = at(item["name"]);
    auto frame = name_field(item, "frame", "contact '" + c.name + "'");
    if (!frame) continue;
    c.frame = *frame;
    c.frame_where = at(item["frame"]);
    c.point = {0, 0, 0};
    if (item["point"]) {
      auto p = vector3(item["point"], "contact '" + c.name + "' point");
      if (!p) continue;
      c.point = *p;
    }
    spec_.contacts.push_back(c);
  }
}

// Feet that are always on the ground but are not contacts of the model
// (tripod12's root foot A): names only, for impact classification.
void ModelReader::read_pinned_contacts(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "pinned_contacts")) return;
  if (!within_limit(n, "pinned_contacts", kMaxContacts)) return;
  for (const auto& item : n) {
    if (!item.IsScalar() || !is_identifier(item.Scalar())) {
      error(item, "pinned_contacts: each entry is a contact name (letters, digits, _)");
      continue;
    }
    if (const std::string why = name_problem(item.Scalar()); !why.empty()) {
      error(item, "pinned_contacts: '" + clip(item.Scalar()) + "' " + why);
      continue;
    }
    const std::string name = item.Scalar();
    const bool clash = std::any_of(spec_.contacts.begin(), spec_.contacts.end(), [&](const Contact& c) { return c.name == name; });
    if (clash) {
      error(item, "pinned_contacts: '" + name + "' is a contact of the model; a pinned contact is one the model has no coordinates for");
      continue;
    }
    if (std::find(spec_.pinned_contacts.begin(), spec_.pinned_contacts.end(), name) != spec_.pinned_contacts.end()) {
      error(item, "pinned_contacts: '" + name + "' is listed twice");
      continue;
    }
    spec_.pinned_contacts.push_back(name);
  }
}
// Coordinates no actuator drives (a tilt about a stance foot line): names of
// coordinates, for the analyses of underactuated motion (phase portraits).
void ModelReader::read_passive(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "passive")) return;
  for (const auto& item : n) {
    if (!item.IsScalar() || !is_identifier(item.Scalar())) {
      error(item, "passive: each entry is a coordinate name (letters, digits, _)");
      continue;
    }
    const std::string name = item.Scalar();
    const auto it = std::find_if(spec_.coordinates.begin(), spec_.coordinates.end(),
                                 [&](const Coordinate& c) { return c.name == name; });
    if (it == spec_.coordinates.end()) {
      error(item, "passive: '" + clip(name) + "' is not a coordinate of the model");
      continue;
    }
    const int index = static_cast<int>(it - spec_.coordinates.begin());
    if (std::find(spec_.passive.begin(), spec_.passive.end(), index) != spec_.passive.end()) {
      error(item, "passive: '" + name + "' is listed twice");
      continue;
    }
    spec_.passive.push_back(index);
  }
  std::sort(spec_.passive.begin(), spec_.passive.end());
}

// A reference posture: coordinate values (expressions of the parameters, at
// their defaults) that analyses start from, e.g. semisimple's leg C in the
// stance legs' posture. Coordinates not listed are 0.
void ModelReader::read_posture(const YAML::Node& n) {
  spec_.posture.assign(spec_.coordinates.size(), 0.0);
  if (!n) return;
  if (!expect_map(n, "posture")) return;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    const auto it = std::find_if(spec_.coordinates.begin(), spec_.coordinates.end(),
                                 [&](const Coordinate& c) { return c.name == name; });
    if (it == spec_.coordinates.end()) {
      error(kv.first, "posture: '" + clip(name) + "' is not a coordinate of the model");
      continue;
    }
    auto e = expression(kv.second, "posture '" + name + "'", false);
    if (!e || !real_at_defaults(kv.second, *e, "posture '" + name + "'")) continue;
    // finite in double is checked above
    spec_.posture[static_cast<std::size_t>(it - spec_.coordinates.begin())] = rounded_at_defaults(*e);
  }
}

// The functions to emit (default all): a controller that needs only tau and g
// carries only those. Names of kGeneratedFunctions, each once.
void ModelReader::read_functions(const YAML::Node& n) {
  if (!n) return;
  if (!expect_seq(n, "functions")) return;
  const std::string known = fmt::format("{}", fmt::join(kGeneratedFunctions, " "));
  if (n.size() == 0) {
    error(n, "functions: the list is empty; leave the key out to emit every function");
    return;
  }
  for (const auto& item : n) {
    if (!item.IsScalar() || !is_identifier(item.Scalar())) {
      error(item, "functions: each entry is a function name (" + known + ")");
      continue;
    }
    const std::string name = item.Scalar();
    if (std::find(kGeneratedFunctions.begin(), kGeneratedFunctions.end(), name) == kGeneratedFunctions.end()) {
      error(item, "functions: '" + clip(name) + "' is not a generated function (they are: " + known + ")");
      continue;
    }
    if (std::find(spec_.functions.begin(), spec_.functions.end(), name) != spec_.functions.end()) {
      error(item, "functions: '" + name + "' is listed twice");
      continue;
    }
    spec_.functions.push_back(name);
  }
}

}  // namespace tripodyn::gen::detail
