// URDF -> model file (see urdf_import.hpp). urdfdom reads the robot; TinyXML
// (which urdfdom reads it with) gives the lines of the elements for errors and
// the order of the joints in the file, which becomes the order of q.

#include "tripodyn/gen/urdf_import.hpp"

#include "model_reader.hpp"  // the format's name rules

#include <fmt/format.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace tripodyn::gen {
namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

/// Shortest text that reads back as the same double (decimal literals are exact in the model format).
std::string num(double v) {
  if (v == 0) return "0";
  return fmt::format("{}", v);
}

/// A URDF name as a model-file name (docs/model-format.md, "Names"): other
/// characters than letters, digits and _ become _, runs of _ one _, no _ in
/// front, "n" before a digit, at most the longest name; a name the format
/// reserves (a C++ keyword, a function of expressions, ...) gets a _ after it.
std::string identifier(const std::string& name) {
  std::string id;
  for (char c : name) {
    const char d = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (d == '_' && (id.empty() || id.back() == '_')) continue;
    id += d;
  }
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "n" + id;
  if (id.size() > detail::kMaxNameLength - 1) id.resize(detail::kMaxNameLength - 1);
  while (id.size() > 1 && id.back() == '_') id.pop_back();
  const bool reserved = !detail::name_problem(id).empty() || detail::ginac_constants().count(id) ||
                        detail::expression_functions().count(id) || id == "pi";
  return reserved ? id + "_" : id;
}

Mat3 rotation(const urdf::Rotation& r) {
  const double x = r.x, y = r.y, z = r.z, w = r.w;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

/// The steps of a URDF origin: Tx Ty Tz Rz(yaw) Ry(pitch) Rx(roll), zeros left out.
void origin_steps(const urdf::Pose& pose, std::vector<std::string>& steps) {
  double roll = 0, pitch = 0, yaw = 0;
  pose.rotation.getRPY(roll, pitch, yaw);
  const std::array<std::pair<const char*, double>, 6> all = {{{"tx", pose.position.x},
                                                              {"ty", pose.position.y},
                                                              {"tz", pose.position.z},
                                                              {"rz", yaw},
                                                              {"ry", pitch},
                                                              {"rx", roll}}};
  for (const auto& [key, v] : all)
    if (v != 0) steps.push_back(fmt::format("{{{}: {}}}", key, num(v)));
}

/// The motion of a joint: `kind` 'r' (rotation) or 't' (translation) by q
/// about or along `axis`. An axis of the frame is one step; any other axis
/// is turned onto z first (Rz(phi) Ry(theta)) and back after.
void motion_steps(char kind, urdf::Vector3 axis, const std::string& q, std::vector<std::string>& steps) {
  const double n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  const std::array<double, 3> a = {axis.x / n, axis.y / n, axis.z / n};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (a[j] == 0 && a[k] == 0) {
      steps.push_back(fmt::format("{{{}{}: {}{}}}", kind, "xyz"[i], a[i] < 0 ? "-" : "", q));
      return;
    }
  }
  const double phi = std::atan2(a[1], a[0]), theta = std::acos(a[2]);
  steps.push_back(fmt::format("{{rz: {}}}", num(phi)));
  steps.push_back(fmt::format("{{ry: {}}}", num(theta)));
  steps.push_back(fmt::format("{{{}z: {}}}", kind, q));
  steps.push_back(fmt::format("{{ry: {}}}", num(-theta)));
  steps.push_back(fmt::format("{{rz: {}}}", num(-phi)));
}

struct XmlJoint {
  std::string name, type, parent, child;
  int line = 0, column = 0;
};

}  // namespace

UrdfImportResult import_urdf_file(const std::string& path, const UrdfImportOptions& options, const std::string& display_name) {
  const std::string shown = display_name.empty() ? path : display_name;
  UrdfImportResult result;
  auto error = [&](int line, int column, const std::string& message) {
    result.diagnostics.push_back({shown, line, column, message});
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error(0, 0, "cannot open the file");
    return result;
  }
  std::ostringstream text_stream;
  text_stream << in.rdbuf();
  const std::string text = text_stream.str();

  // 1. The file's structure, with lines: what urdfdom would accept but tripodyn cannot express.
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) {
    error(doc.ErrorRow(), doc.ErrorCol(), std::string("XML: ") + doc.ErrorDesc());
    return result;
  }
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot") {
    error(1, 1, "a URDF file has a <robot> element at its root");
    return result;
  }
  std::vector<XmlJoint> joints;  // in the order of the file
  std::map<std::string, const XmlJoint*> joint_of_child;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    XmlJoint x;
    x.name = j->Attribute("name") ? j->Attribute("name") : "";
    x.type = j->Attribute("type") ? j->Attribute("type") : "";
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    x.parent = parent && parent->Attribute("link") ? parent->Attribute("link") : "";
    x.child = child && child->Attribute("link") ? child->Attribute("link") : "";
    x.line = j->Row();
    x.column = j->Column();
    if (const TiXmlElement* mimic = j->FirstChildElement("mimic"))
      error(mimic->Row(), mimic->Column(),
            "joint '" + x.name + "': mimic joints are not supported (a model coordinate drives one joint here; "
            "write the coupled joints as steps of one frame in the model file)");
    if (x.type == "planar")
      error(x.line, x.column, "joint '" + x.name + "': planar joints are not supported (use two prismatic joints and a revolute one)");
    if (x.type == "floating")
      error(x.line, x.column,
            "joint '" + x.name + "': floating joints are not supported (for a floating root link, use --floating-base)");
    joints.push_back(x);
  }
  for (const auto& j : joints) {
    if (const auto first = joint_of_child.find(j.child); first != joint_of_child.end() && !j.child.empty())
      error(j.line, j.column,
            "joint '" + j.name + "': link '" + j.child + "' is already the child of joint '" + first->second->name +
                "' (line " + std::to_string(first->second->line) + "): kinematic loops are not supported");
    else
      joint_of_child[j.child] = &j;
  }
  if (!result.diagnostics.empty()) return result;

  // 2. urdfdom's reading of it (its own messages go to stderr through console_bridge).
  const urdf::ModelInterfaceSharedPtr robot_model = urdf::parseURDF(text);
  if (!robot_model) {
    error(1, 1, "urdfdom could not read the robot (its message is above)");
    return result;
  }
  const urdf::LinkConstSharedPtr root = robot_model->getRoot();

  // 3. The model file.
  std::map<std::string, std::string> frame_of_link;  // URDF link -> model frame name
  std::set<std::string> frame_names, coordinate_names;
  for (const auto& [name, link] : robot_model->links_) {
    const std::string id = link == root && !options.floating_base ? "world" : identifier(name);
    if (id == "world" && link != root) {
      error(1, 1, "link '" + name + "': the name 'world' is only for the root link");
      return result;
    }
    if (!frame_names.insert(id).second) {
      error(1, 1, "link '" + name + "': its name as a model name, '" + id + "', is that of another link");
      return result;
    }
    frame_of_link[name] = id;
  }

  std::vector<std::string> coordinates;  // "- name: doc"
  std::vector<std::string> frames;
  const std::string base = identifier(root->name);
  if (options.floating_base) {
    std::string list;
    for (const char* c : {"x", "y", "z", "yaw", "pitch", "roll"}) {
      const std::string q = base + "_" + c;
      coordinates.push_back(fmt::format("  - {}: floating base {}", q, c));
      coordinate_names.insert(q);
      list += (list.empty() ? "" : ", ") + q;
    }
    frames.push_back(fmt::format("  - {{name: {}, parent: world, floating: [{}]}}", base, list));
  }
  for (const auto& x : joints) {
    const urdf::JointConstSharedPtr j = robot_model->getJoint(x.name);
    if (!j) continue;  // urdfdom read it: it is there
    std::vector<std::string> steps;
    origin_steps(j->parent_to_joint_origin_transform, steps);
    const std::string q = identifier(x.name);
    std::string kind;
    switch (j->type) {
      case urdf::Joint::REVOLUTE: kind = "revolute"; motion_steps('r', j->axis, q, steps); break;
      case urdf::Joint::CONTINUOUS: kind = "continuous"; motion_steps('r', j->axis, q, steps); break;
      case urdf::Joint::PRISMATIC: kind = "prismatic"; motion_steps('t', j->axis, q, steps); break;
      case urdf::Joint::FIXED: break;
      default:
        error(x.line, x.column, "joint '" + x.name + "': type '" + x.type + "' is not supported");
        return result;
    }
    if (!kind.empty()) {
      if (!coordinate_names.insert(q).second) {
        error(x.line, x.column, "joint '" + x.name + "': its name as a coordinate name, '" + q + "', is taken");
        return result;
      }
      coordinates.push_back(fmt::format("  - {}: {} joint {} ({} -> {})", q, kind, x.name, x.parent, x.child));
    }
    if (steps.empty()) steps.push_back("{tx: 0}");  // a fixed joint at the parent's origin
    std::string list;
    for (const auto& s : steps) list += (list.empty() ? "" : ", ") + s;
    frames.push_back(fmt::format("  - {{name: {}, parent: {}, steps: [{}]}}", frame_of_link.at(j->child_link_name),
                                 frame_of_link.at(j->parent_link_name), list));
  }
  if (coordinates.empty()) {
    error(1, 1, "the robot has no revolute, continuous or prismatic joint (and no --floating-base): a model needs a coordinate");
    return result;
  }

  std::vector<std::string> bodies;
  for (const auto& [name, link] : robot_model->links_) {
    if (!link->inertial || link->inertial->mass == 0) continue;
    if (link == root && !options.floating_base) continue;  // a fixed root is the world: it does not move
    const urdf::Inertial& in = *link->inertial;
    const Mat3 R = rotation(in.origin.rotation);
    const Mat3 I = {{{in.ixx, in.ixy, in.ixz}, {in.ixy, in.iyy, in.iyz}, {in.ixz, in.iyz, in.izz}}};
    // the tensor in the link's axes: R I R^T, written symmetric (the format checks it exactly)
    Mat3 L{};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d) L[a][b] += R[a][c] * I[c][d] * R[b][d];
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) L[b][a] = L[a][b];
    const bool diagonal = L[0][1] == 0 && L[0][2] == 0 && L[1][2] == 0;
    const bool zero = diagonal && L[0][0] == 0 && L[1][1] == 0 && L[2][2] == 0;
    std::string inertia;
    if (zero)
      inertia = "";
    else if (diagonal)
      inertia = fmt::format(", inertia: {{diag: [{}, {}, {}]}}", num(L[0][0]), num(L[1][1]), num(L[2][2]));
    else
      inertia = fmt::format(", inertia: [[{}, {}, {}], [{}, {}, {}], [{}, {}, {}]]", num(L[0][0]), num(L[0][1]), num(L[0][2]),
                            num(L[1][0]), num(L[1][1]), num(L[1][2]), num(L[2][0]), num(L[2][1]), num(L[2][2]));
    const auto& p = in.origin.position;
    bodies.push_back(fmt::format("  - {{name: {}, frame: {}, mass: {}, com: [{}, {}, {}]{}}}", identifier(name),
                                 frame_of_link.at(name), num(in.mass), num(p.x), num(p.y), num(p.z), inertia));
  }
  if (bodies.empty()) {
    error(1, 1, "no link has an <inertial> with a mass: a model needs a body");
    return result;
  }

  std::ostringstream y;
  y << "# Imported from " << shown << " by tripodyn-gen --from-urdf" << (options.floating_base ? " --floating-base" : "")
    << ".\n# Each URDF link is a frame, each revolute, continuous or prismatic joint a coordinate\n"
    << "# (in the order of the file); each frame's steps are its joint's origin, then the joint's motion.\n";
  y << "model: " << identifier(robot_model->getName()) << "\n";
  std::string robot_name = robot_model->getName();
  for (auto& c : robot_name)
    if (c == '"' || c == '\\' || c == '\n' || c == '\r') c = '_';
  y << "description: \"" << robot_name << ", imported from URDF\"\n";
  y << "parameters:\n  g: {value: " << num(options.gravity) << ", doc: gravity (URDF does not give it)}\n";
  y << "coordinates:\n";
  for (const auto& c : coordinates) y << c << "\n";
  y << "gravity: [0, 0, -g]\nframes:\n";
  for (const auto& f : frames) y << f << "\n";
  y << "bodies:\n";
  for (const auto& b : bodies) y << b << "\n";
  result.yaml = y.str();
  return result;
}

}  // namespace tripodyn::gen
