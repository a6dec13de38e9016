// Model -> URDF (see urdf_export.hpp): every step evaluated at the default
// parameters, constant steps gathered into joint origins.

#include "tripodyn/gen/urdf_export.hpp"

#include "urdf_numbers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace tripodyn::gen {
namespace {

using urdf_detail::number_text;
using urdf_detail::numbers_text;

/// A rigid transform: rotation R (row-major) and translation p.
struct Transform {
  std::array<std::array<double, 3>, 3> R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> p{0, 0, 0};

  /// this * (elementary step about or along `axis` by `amount`)
  void apply(Step::Kind kind, int axis, double amount) {
    if (kind == Step::Kind::Translation) {
      for (int i = 0; i < 3; ++i) p[i] += R[i][axis] * amount;
      return;
    }
    const int j = (axis + 1) % 3, k = (axis + 2) % 3;
    const double c = std::cos(amount), s = std::sin(amount);
    for (int i = 0; i < 3; ++i) {
      const double rj = R[i][j], rk = R[i][k];
      R[i][j] = c * rj + s * rk;
      R[i][k] = -s * rj + c * rk;
    }
  }
  bool identity() const {
    return p == std::array<double, 3>{0, 0, 0} &&
           R == std::array<std::array<double, 3>, 3>{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  }
};

/// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
std::string origin(const Transform& T) {
  const auto& R = T.R;
  double roll, pitch, yaw;
  if (std::abs(R[2][0]) < 1 - 1e-12) {
    pitch = std::asin(-R[2][0]);
    roll = std::atan2(R[2][1], R[2][2]);
    yaw = std::atan2(R[1][0], R[0][0]);
  } else {  // pitch +-pi/2: only roll - yaw (or roll + yaw) is defined; take yaw = 0
    pitch = R[2][0] < 0 ? M_PI / 2 : -M_PI / 2;
    yaw = 0;
    roll = R[2][0] < 0 ? std::atan2(R[0][1], R[1][1]) : std::atan2(-R[0][1], R[1][1]);
  }
  return fmt::format("<origin xyz=\"{}\" rpy=\"{}\"/>", numbers_text({T.p[0], T.p[1], T.p[2]}, " "),
                     numbers_text({roll, pitch, yaw}, " "));
}

double value(const GiNaC::ex& e, const GiNaC::exmap& defaults) {
  const GiNaC::ex v = GiNaC::evalf(e.subs(defaults));
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::runtime_error("an expression of the model is not a number at the default parameters");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

/// Text inside <!-- -->: no "--", printable ASCII only (a file name in
/// another encoding than UTF-8 would make the document invalid XML).
std::string xml_comment_safe(std::string text) {
  for (auto& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  for (std::size_t at; (at = text.find("--")) != std::string::npos;) text[at + 1] = '_';  // "--" -> "-_"
  return text;
}

struct Joint {
  int coordinate = -1;  ///< -1: fixed
  std::string text;
};

/// The links and joints of one model's URDF, built frame by frame.
class UrdfWriter {
 public:
  explicit UrdfWriter(const ModelSpec& spec) : spec_(spec), defaults_(spec.default_values()), uses_(spec.q.size(), 0) {
    // Links and joints this file adds get names of their own: "<frame>_<what>",
    // with _2, _3, ... after it if the model uses that name already (a double
    // _ would not read back: the format reserves it).
    for (const auto& f : spec.frames) taken_.insert(f.name);
    for (const auto& c : spec.coordinates) taken_.insert(c.name);
  }

  UrdfExportResult run() {
    for (const auto& f : spec_.frames) add_frame(f);
    if (!result_.diagnostics.empty()) return std::move(result_);
    add_bodies();
    add_contacts();
    result_.urdf = document();
    return std::move(result_);
  }

 private:
  const ModelSpec& spec_;
  const GiNaC::exmap defaults_;
  std::vector<std::string> links_ = {"world"};
  std::vector<Joint> joints_;
  std::vector<int> uses_;  // steps driven by each coordinate
  std::set<std::string> taken_ = {"world"};
  std::map<std::string, std::string> inertial_of_;  // link -> its <inertial> element
  UrdfExportResult result_;

  std::string fresh(const std::string& base) {
    std::string name = base;
    for (int k = 2; !taken_.insert(name).second; ++k) name = base + "_" + std::to_string(k);
    return name;
  }
  void fixed_joint(const std::string& name, const std::string& parent, const std::string& child, const Transform& T) {
    joints_.push_back({-1, fmt::format("  <joint name=\"{}\" type=\"fixed\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n    {}\n  </joint>\n",
                                       name, parent, child, origin(T))});
  }
  /// The coordinate a step moves, or -1 for a constant step.
  int coordinate_of(const Step& step) const {
    int k = -1;
    for (std::size_t i = 0; i < spec_.q.size(); ++i)
      if (step.amount.has(spec_.q[i])) k = static_cast<int>(i);
    return k;
  }

  // A frame: one joint per coordinate step (the constant steps before it in
  // its origin), a fixed joint for the constant steps after the last.
  void add_frame(const Frame& f) {
    std::string parent = f.parent;
    Transform T;
    for (std::size_t s = 0; s < f.steps.size(); ++s) {
      const Step& step = f.steps[s];
      const int k = coordinate_of(step);
      if (k < 0) {
        T.apply(step.kind, step.axis, value(step.amount, defaults_));
        continue;
      }
      const auto& q = spec_.q[static_cast<std::size_t>(k)];
      const double sign = value(step.amount.coeff(q, 1), defaults_);
      T.apply(step.kind, step.axis, value(step.amount.coeff(q, 0), defaults_));  // the offset: R(c + s q) = R(c) R(s q)
      const std::string& name = spec_.coordinates[static_cast<std::size_t>(k)].name;
      if (++uses_[static_cast<std::size_t>(k)] > 1) {
        result_.diagnostics.push_back({spec_.file, step.where.line, step.where.column,
                                       "coordinate '" + name + "' drives more than one step; URDF has one joint per coordinate "
                                       "(a mimic joint), which --to-urdf does not write"});
        continue;
      }
      const std::string child = s + 1 == f.steps.size() ? f.name : fresh(f.name + "_" + name);
      if (child != f.name) links_.push_back(child);
      moving_joint(step, k, sign, parent, child, T);
      parent = child;
      T = Transform{};
    }
    if (parent != f.name) fixed_joint(fresh(f.name + "_fixed"), parent, f.name, T);
    links_.push_back(f.name);
  }

  // The joint of coordinate k (sign: the step's amount per unit of q_k), parent -> child.
  void moving_joint(const Step& step, int k, double sign, const std::string& parent, const std::string& child,
                    const Transform& T) {
    const std::string& name = spec_.coordinates[static_cast<std::size_t>(k)].name;
    std::array<double, 3> axis{0, 0, 0};
    axis[static_cast<std::size_t>(step.axis)] = sign;
    const bool prismatic = step.kind == Step::Kind::Translation;
    joints_.push_back({k, fmt::format("  <joint name=\"{}\" type=\"{}\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n    {}\n"
                                      "    <axis xyz=\"{}\"/>{}\n  </joint>\n",
                                      name, prismatic ? "prismatic" : "continuous", parent, child, origin(T),
                                      numbers_text({axis[0], axis[1], axis[2]}, " "),
                                      // URDF requires limits on a prismatic joint; the model has none
                                      prismatic ? "\n    <limit lower=\"-1e9\" upper=\"1e9\" effort=\"1e9\" velocity=\"1e9\"/>" : "")});
  }

  std::string inertial(const Body& b) const {
    std::array<double, 9> I{};
    for (std::size_t i = 0; i < 9; ++i) I[i] = value(b.inertia[i], defaults_);
    return fmt::format("\n    <inertial>\n      <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n      <mass value=\"{}\"/>\n"
                       "      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n    </inertial>\n  ",
                       numbers_text({value(b.com[0], defaults_), value(b.com[1], defaults_), value(b.com[2], defaults_)}, " "),
                       number_text(value(b.mass, defaults_)), number_text(I[0]), number_text(I[1]), number_text(I[2]),
                       number_text(I[4]), number_text(I[5]), number_text(I[8]));
  }

  // A frame's one body is its link's inertial; several bodies each a link fixed to it.
  void add_bodies() {
    std::map<std::string, std::vector<const Body*>> bodies_of;
    for (const auto& b : spec_.bodies) bodies_of[b.frame].push_back(&b);
    for (const auto& [frame, list] : bodies_of) {
      if (frame == "world") continue;  // a body fixed to the world does not move: no dynamics
      if (list.size() == 1) {
        inertial_of_[frame] = inertial(*list.front());
        continue;
      }
      for (const Body* b : list) {
        const std::string link = fresh(frame + "_" + b->name);
        links_.push_back(link);
        inertial_of_[link] = inertial(*b);
        fixed_joint(fresh(link + "_fixed"), frame, link, Transform{});
      }
    }
  }

  // A contact: a massless link fixed at its point.
  void add_contacts() {
    for (const auto& c : spec_.contacts) {
      const std::string link = fresh(c.frame + "_contact_" + c.name);
      links_.push_back(link);
      Transform T;
      for (int i = 0; i < 3; ++i) T.p[static_cast<std::size_t>(i)] = value(c.point[static_cast<std::size_t>(i)], defaults_);
      fixed_joint(fresh(link + "_fixed"), c.frame, link, T);
    }
  }

  std::string document() {
    // movable joints in the order of q (an import gives the same coordinates back), then the fixed ones
    std::stable_sort(joints_.begin(), joints_.end(), [](const Joint& a, const Joint& b) {
      return (a.coordinate < 0 ? 1 << 30 : a.coordinate) < (b.coordinate < 0 ? 1 << 30 : b.coordinate);
    });
    std::ostringstream out;
    std::array<double, 3> g{};
    for (int i = 0; i < 3; ++i) g[static_cast<std::size_t>(i)] = value(spec_.gravity[static_cast<std::size_t>(i)], defaults_);
    out << "<?xml version=\"1.0\"?>\n"
        << fmt::format("<!-- Written by tripodyn-gen (to URDF) from {} (model {}): every parameter at its default value.\n"
                       "     URDF has no gravity: the <tripodyn gravity> element holds the model's, which\n"
                       "     tripodyn-gen reads back when it imports the file (other URDF readers ignore it). -->\n",
                       xml_comment_safe(spec_.file), spec_.name)
        << "<robot name=\"" << spec_.name << "\">\n"
        << fmt::format("  <tripodyn gravity=\"{}\"/>\n", numbers_text({g[0], g[1], g[2]}, " "));
    for (const auto& l : links_) {
      const auto in = inertial_of_.find(l);
      out << "  <link name=\"" << l << "\"" << (in == inertial_of_.end() ? "/>\n" : ">" + in->second + "</link>\n");
    }
    for (const auto& j : joints_) out << j.text;
    out << "</robot>\n";
    return out.str();
  }
};

}  // namespace

UrdfExportResult export_urdf(const ModelSpec& spec) { return UrdfWriter(spec).run(); }

}  // namespace tripodyn::gen
