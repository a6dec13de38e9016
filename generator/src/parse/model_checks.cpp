// Checks that need more than one entry of the file: a step's coordinate
// form, the frame tree (parents, cycles, coordinates on each path) and the
// inertia tensors (symmetric, positive definite, triangle inequality).

#include <algorithm>
#include <cmath>
#include <random>

#include "model_reader.hpp"

namespace tripodyn::gen::detail {

using GiNaC::ex;

void ModelReader::check_step(Step& s, const YAML::Node& where, const std::string& what) {
  std::vector<GiNaC::symbol> used;
  for (const auto& q : spec_.q)
    if (s.amount.has(q)) used.push_back(q);
  if (used.empty()) return;
  if (used.size() > 1) {
    error(where, what + ": '" + clip(s.text) + "' holds more than one coordinate (" + used[0].get_name() + ", " +
                     used[1].get_name() + "); give each its own step");
    return;
  }
  const ex e = s.amount.expand();
  const ex k = e.coeff(used[0], 1);
  const ex rest = e - k * used[0];
  if (e.degree(used[0]) != 1 || !(k == 1 || k == -1) || rest.has(used[0]) ||
      std::any_of(spec_.q.begin(), spec_.q.end(), [&](const auto& q) { return rest.has(q); })) {
    error(where, what + ": coordinate '" + used[0].get_name() + "' must enter as " + used[0].get_name() +
                     " + constant or -" + used[0].get_name() + " + constant, not '" + clip(s.text) + "'");
  }
}

std::string inertia_problem(const std::array<double, 9>& v) {
  auto det3 = [](const double* a) {
    return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
  };
  const std::string not_pd = "inertia is not positive definite at the default parameters";
  // Sylvester: a symmetric matrix is positive definite iff its leading
  // minors are positive; on the matrix scaled to a unit diagonal
  // (w_ij = I_ij / sqrt(I_ii I_jj), positive definite iff I is), so that
  // a tensor of 1e-200 does not underflow to a zero determinant.
  if (!(v[0] > 0 && v[4] > 0 && v[8] > 0)) return not_pd;
  const double root[3] = {std::sqrt(v[0]), std::sqrt(v[4]), std::sqrt(v[8])};
  double w[9];
  for (int i = 0; i < 9; ++i) w[i] = v[static_cast<std::size_t>(i)] / root[i / 3] / root[i % 3];
  if (!(w[0] * w[4] - w[1] * w[3] > 0 && det3(w) > 0)) return not_pd;
  // A rigid body's principal moments obey the triangle inequality (Ixx + Iyy
  // >= Izz and its permutations, in principal axes). In any axes that is:
  // S = tr(I)/2 * 1 - I, the body's second moment of mass, is positive
  // semidefinite, i.e. all its principal minors are >= 0. For a diagonal
  // tensor that is exactly Ixx + Iyy >= Izz and its permutations. Tested on
  // I / tr(I), of size 1 whatever the units.
  const double tr = v[0] + v[4] + v[8];
  double s[9];
  for (int i = 0; i < 9; ++i) s[i] = (i % 4 == 0 ? 0.5 : 0.0) - v[static_cast<std::size_t>(i)] / tr;
  const double tol = 1e-12;
  bool ok = s[0] >= -tol && s[4] >= -tol && s[8] >= -tol;
  ok = ok && s[0] * s[4] - s[1] * s[3] >= -tol && s[4] * s[8] - s[5] * s[7] >= -tol && s[0] * s[8] - s[2] * s[6] >= -tol;
  ok = ok && det3(s) >= -tol;
  if (!ok)
    return "inertia violates the triangle inequality (no principal moment may exceed the sum of the other two; no rigid body has it)";
  return "";
}

void ModelReader::check_inertia(const Body& b, const YAML::Node& where, bool unchecked) {
  const auto& I = b.inertia;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (!(I[static_cast<std::size_t>(3 * i + j)] - I[static_cast<std::size_t>(3 * j + i)]).expand().is_zero()) {
        // only the three-row form can be asymmetric: point at the entry below the diagonal
        error(where.IsSequence() ? where[j][i] : where,
              "body '" + b.name + "': inertia is not symmetric (row " + std::to_string(j + 1) + ", column " +
                  std::to_string(i + 1) + " differs from row " + std::to_string(i + 1) + ", column " +
                  std::to_string(j + 1) + ")");
        return;
      }
  std::array<double, 9> v;
  for (std::size_t i = 0; i < 9; ++i) v[i] = at_defaults(I[i]);
  if (std::any_of(v.begin(), v.end(), [](double x) { return !std::isfinite(x); })) {
    error(where, "body '" + b.name + "': inertia is not a real number at the default parameters");
    return;
  }
  if (unchecked) return;  // taken as given (placeholder values of imported robots)
  if (const std::string why = inertia_problem(v); !why.empty()) error(where, "body '" + b.name + "': " + why);
}

// Parents must exist and form a tree rooted at the world; frames are then
// put in an order where every parent comes before its children. Every
// coordinate must drive a joint, and no coordinate may appear twice on one
// path from the world (sibling branches may share one: tripod12's hip yaw).
void ModelReader::check_tree() {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < spec_.frames.size(); ++i) index[spec_.frames[i].name] = i;
  bool parents_ok = true;
  for (const auto& f : spec_.frames) {
    if (f.parent != "world" && !index.count(f.parent)) {
      error(f.parent_where, "frame '" + f.name + "': unknown parent frame '" + f.parent + "'");
      parents_ok = false;
    }
  }
  auto check_frame_ref = [&](const std::string& frame, SourceLocation w, const std::string& what) {
    if (frame != "world" && !index.count(frame)) error(w, what + ": unknown frame '" + frame + "'");
  };
  for (const auto& b : spec_.bodies) check_frame_ref(b.frame, b.frame_where, "body '" + b.name + "'");
  for (const auto& c : spec_.contacts) check_frame_ref(c.frame, c.frame_where, "contact '" + c.name + "'");
  if (!parents_ok) return;

  // Cycle detection, then a parents-first order (stable: file order where possible).
  std::vector<int> state(spec_.frames.size(), 0);  // 0 new, 1 on stack, 2 done
  std::vector<Frame> ordered;
  // Each frame's chain of parents is walked with a loop (a chain of
  // thousands of frames listed child first needs no deep recursion).
  for (std::size_t i = 0; i < spec_.frames.size(); ++i) {
    std::vector<std::size_t> chain;  // i, its parent, ... up to a frame already placed or the world
    for (std::size_t j = i;;) {
      if (state[j] == 2) break;
      if (state[j] == 1) {
        std::string cycle = spec_.frames[j].name;  // child -> parent -> ... back to the start
        for (std::size_t k = index[spec_.frames[j].parent];; k = index[spec_.frames[k].parent]) {
          cycle += " -> " + spec_.frames[k].name;
          if (k == j) break;
        }
        error(spec_.frames[j].parent_where, "frame '" + spec_.frames[j].name + "': the parents form a cycle (" + cycle + ")");
        return;
      }
      state[j] = 1;
      chain.push_back(j);
      if (spec_.frames[j].parent == "world") break;
      j = index[spec_.frames[j].parent];
    }
    for (auto k = chain.rbegin(); k != chain.rend(); ++k) {
      state[*k] = 2;
      ordered.push_back(spec_.frames[*k]);
    }
  }
  spec_.frames = ordered;

  // Coordinates along each path.
  struct Use {
    std::string frame;
    SourceLocation where;
  };
  std::map<std::string, std::map<std::string, Use>> on_path;  // frame -> coordinate -> its use on the path
  std::set<std::string> used;
  for (const auto& f : spec_.frames) {
    auto seen = f.parent == "world" ? std::map<std::string, Use>{} : on_path[f.parent];
    for (const auto& s : f.steps) {
      for (std::size_t k = 0; k < spec_.q.size(); ++k) {
        if (!s.amount.has(spec_.q[k])) continue;
        const std::string& name = spec_.coordinates[k].name;
        if (const auto first = seen.find(name); first != seen.end()) {
          error(s.where, "frame '" + f.name + "': coordinate '" + name +
                             "' is used twice on one path from the world (first at line " +
                             std::to_string(first->second.where.line) + ", frame '" + first->second.frame + "')");
        }
        seen[name] = {f.name, s.where};
        used.insert(name);
      }
    }
    on_path[f.name] = seen;
  }
  for (const auto& c : spec_.coordinates)
    if (!used.count(c.name)) error(c.where, "coordinate '" + c.name + "' is never used by a frame");
}
}  // namespace tripodyn::gen::detail

namespace tripodyn::gen::detail {

namespace {
using Vec = std::array<double, 3>;
using Mat = std::array<double, 9>;  // row-major
Vec times(const Mat& R, const Vec& v) {
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2], R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}
Vec cross(const Vec& a, const Vec& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
struct Joint {
  std::size_t k;
  bool rotation;
  Vec axis, origin;  // world axis, and a point on it
};
/// A frame's place in the world at one q, and the joints above it.
struct Placement {
  Mat R;
  Vec o;
  std::vector<Joint> joints;
};
using Values = std::map<GiNaC::ex, double, GiNaC::ex_is_less>;

// p moved by step s (its symbols at `values`), and the joint s is recorded among p's joints.
void apply_step(const ModelSpec& spec, const Step& s, const Values& values, Placement& p) {
  const Vec axis = {p.R[static_cast<std::size_t>(s.axis)], p.R[static_cast<std::size_t>(3 + s.axis)],
                    p.R[static_cast<std::size_t>(6 + s.axis)]};  // column `axis` of R
  for (std::size_t k = 0; k < spec.q.size(); ++k)
    if (s.amount.has(spec.q[k])) p.joints.push_back({k, s.kind == Step::Kind::Rotation, axis, p.o});
  const double a = numeric_value(s.amount, values);
  if (s.kind == Step::Kind::Translation) {
    for (int i = 0; i < 3; ++i) p.o[static_cast<std::size_t>(i)] += a * axis[static_cast<std::size_t>(i)];
    return;
  }
  // R <- R * rotation about the local axis
  const double c = std::cos(a), sn = std::sin(a);
  const int u = (s.axis + 1) % 3, w = (s.axis + 2) % 3;
  Mat R = p.R;
  for (int r = 0; r < 3; ++r) {
    const double ru = p.R[static_cast<std::size_t>(3 * r + u)], rw = p.R[static_cast<std::size_t>(3 * r + w)];
    R[static_cast<std::size_t>(3 * r + u)] = c * ru + sn * rw;
    R[static_cast<std::size_t>(3 * r + w)] = -sn * ru + c * rw;
  }
  p.R = R;
}

// Every frame placed at `values`, parents first (check_tree).
std::map<std::string, Placement> placements(const ModelSpec& spec, const Values& values) {
  std::map<std::string, Placement> placed;
  placed["world"] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}, {}};
  for (const auto& f : spec.frames) {
    Placement p = placed.at(f.parent);
    for (const auto& s : f.steps) apply_step(spec, s, values, p);
    placed[f.name] = p;
  }
  return placed;
}

// Body b's share of D_kk (moved) and of its scale, for each joint k above it.
void add_body_motion(const Body& b, const Placement& p, const Values& values, std::vector<double>& moved,
                     std::vector<double>& scale) {
  const double m = numeric_value(b.mass, values);
  Vec com;
  for (std::size_t i = 0; i < 3; ++i) com[i] = numeric_value(b.com[i], values);
  Vec c = times(p.R, com);
  for (std::size_t i = 0; i < 3; ++i) c[i] += p.o[i];
  Mat I;
  for (std::size_t i = 0; i < 9; ++i) I[i] = numeric_value(b.inertia[i], values);
  for (const auto& j : p.joints) {
    if (!j.rotation) {
      moved[j.k] += m;
      scale[j.k] += m;
      continue;
    }
    Vec r;
    for (std::size_t i = 0; i < 3; ++i) r[i] = c[i] - j.origin[i];
    const Vec v = cross(j.axis, r);
    const Vec local = {dot({p.R[0], p.R[3], p.R[6]}, j.axis), dot({p.R[1], p.R[4], p.R[7]}, j.axis),
                       dot({p.R[2], p.R[5], p.R[8]}, j.axis)};  // the axis in the body's frame
    moved[j.k] += m * dot(v, v) + dot(local, times(I, local));
    scale[j.k] += m * dot(r, r) + I[0] + I[4] + I[8];
  }
}
}  // namespace

// Checks that need the model's motion, computed numerically at the default
// parameters and a few fixed random q (no symbolic derivation needed):
// - every coordinate moves some mass: D_kk = sum over the bodies it moves of
//   m |dp/dq_k|^2 + w_k^T I w_k must not vanish at every q tried, else row
//   k of the mass matrix is zero and forward dynamics is impossible (all
//   bodies on the world, a point mass on its own joint axis);
// - every contact is on a frame that some coordinate moves (else its
//   Jacobian is zero and a constraint on it is singular).
void ModelReader::check_motion() {
  const std::size_t nq = spec_.q.size();
  std::vector<double> moved(nq, 0), scale(nq, 0);
  std::vector<bool> ever_moved(nq, false);
  std::mt19937 random(20240601);  // fixed: the same model gets the same verdict
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::map<std::string, std::vector<Joint>> joints_of;
  for (int sample = 0; sample < 3; ++sample) {
    Values values;
    for (const auto& p : spec_.parameters) values[p.symbol] = numeric_value(p.value, {});
    for (const auto& q : spec_.q) values[q] = angle(random);
    const std::map<std::string, Placement> placed = placements(spec_, values);
    for (const auto& [name, p] : placed) joints_of[name] = p.joints;
    std::fill(moved.begin(), moved.end(), 0.0);
    std::fill(scale.begin(), scale.end(), 0.0);
    for (const auto& b : spec_.bodies) add_body_motion(b, placed.at(b.frame), values, moved, scale);
    for (std::size_t k = 0; k < nq; ++k)
      if (moved[k] > 1e-20 * scale[k] || !std::isfinite(moved[k])) ever_moved[k] = true;  // inf, NaN: reported where they come from
  }
  for (std::size_t k = 0; k < nq; ++k)
    if (!ever_moved[k])
      error(spec_.coordinates[k].where, "coordinate '" + spec_.coordinates[k].name +
                                            "' moves no mass (no body with mass or inertia moves with it, so its row of "
                                            "the mass matrix is zero and forward dynamics is impossible)");
  for (const auto& c : spec_.contacts)
    if (joints_of[c.frame].empty())
      error(c.frame_where, "contact '" + c.name + "' is on frame '" + c.frame +
                               "', which no coordinate moves (its Jacobian would be zero)");
}

}  // namespace tripodyn::gen::detail
