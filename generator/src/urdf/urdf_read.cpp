// The links and joints of a URDF file (see urdf_reader.hpp), read with
// TinyXML after the structure scan. Numbers are read here, from the
// attribute text, not by urdfdom: every one must be a finite double, every
// list complete, every required attribute there, each mistake reported once
// at its element's line and column.

#include <tinyxml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include "urdf_reader.hpp"

namespace tripodyn::gen::urdf_detail {
namespace {

class RobotReader {
 public:
  RobotReader(const std::string& file, Diagnostics& diags) : file_(file), diags_(diags) {}

  std::optional<Robot> run(const std::string& text);

 private:
  const std::string& file_;
  Diagnostics& diags_;

  static Place place(const TiXmlBase* node) { return {node->Row(), node->Column()}; }
  void error(Place at, std::string message) { diags_.push_back({file_, at.line, at.column, std::move(message)}); }

  /// The attribute's place if TinyXML knows it, else the element's.
  static Place place_of(const TiXmlElement* e, const char* name) {
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
      if (std::string(a->Name()) == name && a->Row() > 0) return place(a);
    return place(e);
  }

  /// A required attribute's text, or an error.
  std::optional<std::string> required(const TiXmlElement* e, const char* name, const std::string& what) {
    if (const char* v = e->Attribute(name)) return std::string(v);
    error(place(e), what + ": <" + e->Value() + "> has no '" + name + "' attribute");
    return std::nullopt;
  }

  /// `n` numbers separated by white space, each a finite double.
  template <std::size_t N>
  std::optional<std::array<double, N>> numbers(const TiXmlElement* e, const char* name, const std::string& what) {
    const char* v = e->Attribute(name);
    if (!v) {
      error(place(e), what + ": <" + e->Value() + "> has no '" + name + "' attribute");
      return std::nullopt;
    }
    const Place at = place_of(e, name);
    const std::string text = v;
    const std::string shown = what + ": <" + e->Value() + " " + name + "=\"" + (text.size() > 60 ? text.substr(0, 60) + "..." : text) + "\">";
    std::array<double, N> out{};
    std::size_t count = 0, i = 0;
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (true) {
      while (i < text.size() && space(text[i])) ++i;
      if (i == text.size()) break;
      std::size_t end = i;
      while (end < text.size() && !space(text[end])) ++end;
      std::string token = text.substr(i, end - i);
      i = end;
      if (count == N) {
        error(at, shown + ": more than " + std::to_string(N) + (N == 1 ? " number" : " numbers"));
        return std::nullopt;
      }
      const std::size_t skip = token.size() > 1 && token[0] == '+' ? 1 : 0;  // from_chars takes no '+'
      double x = 0;
      const auto [ptr, ec] = std::from_chars(token.data() + skip, token.data() + token.size(), x);
      if (ec == std::errc::result_out_of_range) {
        error(at, shown + ": '" + token + "' is out of the range of a double");
        return std::nullopt;
      }
      if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(x)) {
        error(at, shown + ": '" + token + "' is not a finite number");
        return std::nullopt;
      }
      out[count++] = x;
    }
    if (count != N) {
      error(at, shown + ": expected " + std::to_string(N) + (N == 1 ? " number" : " numbers") + ", found " + std::to_string(count));
      return std::nullopt;
    }
    return out;
  }

  /// An optional <origin> child of `parent` (absent: the identity).
  std::optional<Origin> origin(const TiXmlElement* parent, const std::string& what) {
    Origin o;
    const TiXmlElement* e = parent->FirstChildElement("origin");
    if (!e) return o;
    if (e->Attribute("xyz")) {
      auto v = numbers<3>(e, "xyz", what);
      if (!v) return std::nullopt;
      o.xyz = *v;
    }
    if (e->Attribute("rpy")) {
      auto v = numbers<3>(e, "rpy", what);
      if (!v) return std::nullopt;
      o.rpy = *v;
    }
    return o;
  }

  std::optional<Link> link(const TiXmlElement* e);
  std::optional<Joint> joint(const TiXmlElement* e);
  std::optional<std::array<double, 3>> axis(const TiXmlElement* e, const std::string& what);
};

std::optional<Link> RobotReader::link(const TiXmlElement* e) {
  Link l;
  l.where = place(e);
  const auto name = required(e, "name", "link");
  if (!name) return std::nullopt;
  l.name = *name;
  const std::string what = "link '" + l.name + "'";
  const TiXmlElement* in = e->FirstChildElement("inertial");
  if (!in) return l;
  Inertial i;
  i.where = place(in);
  const auto o = origin(in, what + " inertial");
  if (!o) return std::nullopt;
  i.origin = *o;
  const TiXmlElement* mass = in->FirstChildElement("mass");
  const TiXmlElement* inertia = in->FirstChildElement("inertia");
  if (!mass || !inertia) {
    error(place(in), what + ": <inertial> needs <mass value=...> and <inertia ixx=... izz=...>");
    return std::nullopt;
  }
  const auto m = numbers<1>(mass, "value", what);
  if (!m) return std::nullopt;
  if ((*m)[0] < 0) {
    error(place_of(mass, "value"), what + ": the mass " + mass->Attribute("value") + " is negative");
    return std::nullopt;
  }
  i.mass = (*m)[0];
  std::array<double, 6> v{};
  const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  for (std::size_t k = 0; k < 6; ++k) {
    const auto x = numbers<1>(inertia, names[k], what + " inertia");
    if (!x) return std::nullopt;
    v[k] = (*x)[0];
  }
  i.inertia = {v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5]};
  l.inertial = i;
  return l;
}

std::optional<std::array<double, 3>> RobotReader::axis(const TiXmlElement* e, const std::string& what) {
  const TiXmlElement* a = e->FirstChildElement("axis");
  if (!a || !a->Attribute("xyz")) return std::array<double, 3>{1, 0, 0};  // URDF's default
  auto v = numbers<3>(a, "xyz", what + " axis");
  if (!v) return std::nullopt;
  // the norm of the axis scaled to its largest entry: no overflow for 1e308
  const double big = std::max({std::abs((*v)[0]), std::abs((*v)[1]), std::abs((*v)[2])});
  if (big == 0) {
    error(place_of(a, "xyz"), what + ": the axis is zero (a joint turns about or slides along a direction)");
    return std::nullopt;
  }
  std::array<double, 3> u{(*v)[0] / big, (*v)[1] / big, (*v)[2] / big};
  const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (auto& x : u) x /= n;
  return u;
}

std::optional<Joint> RobotReader::joint(const TiXmlElement* e) {
  Joint j;
  j.where = place(e);
  const auto name = required(e, "name", "joint");
  if (!name) return std::nullopt;
  j.name = *name;
  const std::string what = "joint '" + j.name + "'";
  const auto type = required(e, "type", what);
  if (!type) return std::nullopt;
  j.type = *type;
  if (j.type == "planar" || j.type == "floating") {
    error(j.where, what + (j.type == "planar" ? ": planar joints are not supported (use two prismatic joints and a revolute one)"
                                              : ": floating joints are not supported (for a floating root link, use --floating-base)"));
    return std::nullopt;
  }
  if (j.type != "revolute" && j.type != "continuous" && j.type != "prismatic" && j.type != "fixed") {
    error(place_of(e, "type"), what + ": unknown joint type '" + j.type + "' (revolute, continuous, prismatic or fixed)");
    return std::nullopt;
  }
  for (const char* end : {"parent", "child"}) {
    const TiXmlElement* x = e->FirstChildElement(end);
    const char* l = x ? x->Attribute("link") : nullptr;
    if (!l) {
      error(x ? place(x) : j.where, what + ": missing <" + end + " link=\"...\"/>");
      return std::nullopt;
    }
    (std::string(end) == "parent" ? j.parent : j.child) = l;
  }
  const auto o = origin(e, what);
  if (!o) return std::nullopt;
  j.origin = *o;
  if (j.type == "fixed") return j;  // a fixed joint has no axis to read, and a <mimic> in it couples nothing
  const auto a = axis(e, what);
  if (!a) return std::nullopt;
  j.axis = *a;
  if (const TiXmlElement* m = e->FirstChildElement("mimic")) {
    Mimic mimic;
    mimic.where = place(m);
    const auto of = required(m, "joint", what + " mimic");
    if (!of) return std::nullopt;
    mimic.joint = *of;
    for (const char* key : {"multiplier", "offset"})
      if (m->Attribute(key)) {
        const auto v = numbers<1>(m, key, what + " mimic");
        if (!v) return std::nullopt;
        (std::string(key) == "offset" ? mimic.offset : mimic.multiplier) = (*v)[0];
      }
    j.mimic = mimic;
  }
  return j;
}

std::optional<Robot> RobotReader::run(const std::string& text) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) {
    // TinyXML gives no place (0:0) for an error of the whole document, such as an empty one: 1:1 then.
    const Place at{std::max(doc.ErrorRow(), 1), std::max(doc.ErrorCol(), 1)};
    error(at, doc.ErrorId() == TiXmlBase::TIXML_ERROR_DOCUMENT_EMPTY ? std::string("XML: the file holds no element")
                                                                     : std::string("XML: ") + doc.ErrorDesc());
    return std::nullopt;
  }
  const TiXmlElement* root = doc.RootElement();
  if (!root || std::string(root->Value()) != "robot") {
    error(root ? place(root) : Place{1, 1}, "a URDF file has a <robot> element at its root");
    return std::nullopt;
  }
  Robot robot;
  robot.root_where = place(root);
  robot.name = root->Attribute("name") ? root->Attribute("name") : "";
  std::map<std::string, Place> links, joints;
  const std::size_t before = diags_.size();
  for (const TiXmlElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Value();
    if (tag == "link") {
      auto l = link(e);
      if (!l) continue;
      if (const auto [first, fresh] = links.emplace(l->name, l->where); !fresh)
        error(l->where, "link '" + l->name + "' is defined twice (first at line " + std::to_string(first->second.line) + ")");
      else
        robot.links.push_back(*l);
    } else if (tag == "joint") {
      auto j = joint(e);
      if (!j) continue;
      if (const auto [first, fresh] = joints.emplace(j->name, j->where); !fresh)
        error(j->where, "joint '" + j->name + "' is defined twice (first at line " + std::to_string(first->second.line) + ")");
      else
        robot.joints.push_back(*j);
    } else if (tag == "tripodyn" && e->Attribute("gravity")) {
      auto g = numbers<3>(e, "gravity", "robot");
      if (g) robot.gravity = *g;
    }
  }
  if (diags_.size() != before) return std::nullopt;
  return robot;
}

}  // namespace

std::optional<Robot> read_urdf_robot(const std::string& text, const std::string& file, Diagnostics& diags) {
  return RobotReader(file, diags).run(text);
}

}  // namespace tripodyn::gen::urdf_detail
