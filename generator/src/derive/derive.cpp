// Runs the symbolic algorithms and lays out the emitted functions' outputs.

#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/frame_poses.hpp"

#include <chrono>
#include <functional>
#include <set>
#include <stdexcept>

namespace tripodyn::gen {

using GiNaC::ex;

std::map<ex, double, GiNaC::ex_is_less> DerivedModel::mount_values() const {
  std::map<ex, double, GiNaC::ex_is_less> v;
  for (std::size_t l = 0; l < legs.mount_sin.size(); ++l) {
    v[legs.mount_sin[l]] = legs.mount_sin_value[l];
    v[legs.mount_cos[l]] = legs.mount_cos_value[l];
  }
  return v;
}

const FunctionSpec& DerivedModel::function(const std::string& name) const {
  for (const auto& f : functions)
    if (f.name == name) return f;
  throw std::out_of_range("no generated function '" + name + "'");
}

namespace {
const std::string kTrig = "const Trig& t", kQ = "const double* q", kQd = "const double* qd", kQdd = "const double* qdd",
                  kP = "const Constants& k";

/// The functions emitted with the legs in lanes, when the model has repeated legs.
const std::set<std::string> kLaneFunctions = {"mass_matrix",        "mass_matrix_lower", "mass_matrix_lanes",
                                              "coriolis_matrix",    "coriolis_vector",   "gravity",
                                              "nonlinear_effects",  "inverse_dynamics",  "inverse_dynamics_derivatives",
                                              "gravity_derivative", "kinetic_energy",    "potential_energy"};

std::vector<std::pair<std::string, ex>> vector_outputs(const std::string& name, const std::vector<ex>& v) {
  std::vector<std::pair<std::string, ex>> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back({name + "[" + std::to_string(i) + "]", v[i]});
  return out;
}
// row-major n x m -> column-major targets (none for a matrix not derived);
// lower_triangle: only those with row >= column
std::vector<std::pair<std::string, ex>> matrix_outputs(const std::string& name, const std::vector<ex>& rowmajor,
                                                       std::size_t rows, std::size_t cols, bool lower_triangle = false) {
  std::vector<std::pair<std::string, ex>> out;
  if (rowmajor.empty()) return out;
  for (std::size_t j = 0; j < cols; ++j)
    for (std::size_t i = lower_triangle ? j : 0; i < rows; ++i)
      out.push_back({name + "[" + std::to_string(i + rows * j) + "]", rowmajor[i * cols + j]});
  return out;
}
/// The legs' lanes as the runtime's repeated branches, if they are numbered
/// as those: the trunk first, then each leg's coordinates in turn.
BranchLaneLayout branch_lane_layout(const LegLanes& legs, int nq) {
  if (legs.empty() || legs.coordinates.empty() || legs.coordinates[0].empty()) return {};
  const int count = legs.lanes(), length = static_cast<int>(legs.coordinates[0].size());
  const int trunk = legs.coordinates[0][0];
  if (trunk + count * length != nq) return {};
  for (int l = 0; l < count; ++l) {
    const auto& leg = legs.coordinates[static_cast<std::size_t>(l)];
    if (static_cast<int>(leg.size()) != length) return {};
    for (int x = 0; x < length; ++x)
      if (leg[static_cast<std::size_t>(x)] != trunk + l * length + x) return {};
  }
  return {trunk, length, count, count == 2 ? 2 : 4};
}

/// mass_matrix_lanes' outputs: the trunk's rows of D's lower triangle into
/// D, column-major, then the legs' rows, slot by slot, lane by lane (layout).
FunctionSpec lane_mass_matrix(const std::vector<ex>& D, std::size_t nq, const BranchLaneLayout& layout) {
  FunctionSpec f{"mass_matrix_lanes",
                 "D(q)'s lower triangle for mass_matrix_factorize: the trunk's rows into D (column-major), the "
                 "legs' rows into `lanes`, one vector of the legs per entry",
                 false,
                 {kTrig, kQ, kP, "double* D", "double* lanes"},
                 {}};
  const auto n = static_cast<int>(nq);
  const auto entry = [&](int i, int j) { return D[static_cast<std::size_t>(i * n + j)]; };
  const auto comment = [](int i, int j) { return "D(" + std::to_string(i) + "," + std::to_string(j) + ")"; };
  for (int j = 0; j < layout.trunk; ++j)
    for (int i = j; i < layout.trunk; ++i) {
      f.outputs.push_back({"D[" + std::to_string(i + n * j) + "]", entry(i, j)});
      f.output_comments.push_back(comment(i, j));
    }
  f.lane_groups_from = static_cast<int>(f.outputs.size());
  for (int x = 0; x < layout.length; ++x)
    for (int j = 0; j <= layout.trunk + x; ++j)
      for (int r = 0; r < layout.width; ++r) {
        const int leg = r < layout.branches ? r : 0, shift = leg * layout.length;
        const int i = layout.trunk + shift + x, col = j < layout.trunk ? j : j + shift;
        f.outputs.push_back({"lanes[" + std::to_string(layout.width * layout.slot(x, j) + r) + "]", entry(i, col)});
        f.output_comments.push_back(comment(i, col));
      }
  return f;
}
/// The symbolic results the emitted functions are made of; empty where the
/// model file does not ask for them.
struct Dynamics {
  std::vector<ex> D, tau, cqd, h, g, C, dg;
  InverseDynamicsDerivatives dtau;
  ex K = 0, P = 0;
};
using Stage = std::function<void(const std::string&)>;

// Derive only what the model file's `functions` asks for (and what that needs:
// C comes from D, the derivatives from tau and g).
Dynamics derive_dynamics(const ModelSpec& spec, const SymbolicTree& tree, Program& prog, const Stage& stage) {
  Dynamics d;
  const bool want_D = spec.wants("mass_matrix") || spec.wants("coriolis_matrix");
  const bool want_tau = spec.wants("inverse_dynamics") || spec.wants("inverse_dynamics_derivatives");
  const bool want_g = spec.wants("gravity") || spec.wants("gravity_derivative");
  if (want_D) {
    d.D = mass_matrix(tree, prog);
    stage("mass matrix (composite rigid body)");
  }
  if (want_tau) d.tau = inverse_dynamics(tree, prog, Terms{true, true, true});
  if (spec.wants("coriolis_vector")) d.cqd = inverse_dynamics(tree, prog, Terms{true, false, false});
  if (spec.wants("nonlinear_effects")) d.h = inverse_dynamics(tree, prog, Terms{true, false, true});
  if (want_tau || !d.cqd.empty() || !d.h.empty()) stage("inverse dynamics, C qd (recursive Newton-Euler)");
  if (want_g) {
    d.g = inverse_dynamics(tree, prog, Terms{false, false, true});
    stage("gravity");
  }
  if (spec.wants("coriolis_matrix")) {
    d.C = coriolis_matrix(tree, prog, d.D);
    stage("Coriolis matrix (Christoffel symbols)");
  }
  if (spec.wants("inverse_dynamics_derivatives")) d.dtau = inverse_dynamics_derivatives(tree, prog, d.tau);
  if (spec.wants("gravity_derivative")) d.dg = gravity_derivative(tree, prog, d.g);
  if (!d.dtau.dtau_dq.empty() || !d.dg.empty()) stage("derivatives of the dynamics (forward differentiation)");
  if (spec.wants("kinetic_energy")) d.K = kinetic_energy(tree, prog);
  if (spec.wants("potential_energy")) d.P = potential_energy(tree, prog);
  if (spec.wants("kinetic_energy") || spec.wants("potential_energy")) stage("energies");
  return d;
}

// mass_matrix and the variants of it the model's factorisation reads.
void add_mass_matrix_functions(DerivedModel& m, const std::vector<ex>& D, std::size_t nq) {
  auto& f = m.functions;
  if (!m.spec.wants("mass_matrix")) return;
  f.push_back({"mass_matrix", "D(q), nq x nq, column-major (composite-rigid-body algorithm)", false,
               {kTrig, kQ, kP, "double* D"}, matrix_outputs("D", D, nq, nq)});
  // What a factorisation reads (forward dynamics): D's lower triangle only,
  // about half the stores of the full matrix (Pinocchio's CRBA likewise
  // fills one triangle). Emitted with mass_matrix, not asked for by name;
  // mass_matrix is then that call and a copy above the diagonal.
  f.back().mirrors = "mass_matrix_lower";
  f.push_back({"mass_matrix_lower",
               "D(q)'s lower triangle (row >= column) into an nq x nq column-major D; the entries above the "
               "diagonal are not written",
               false, {kTrig, kQ, kP, "double* D"}, matrix_outputs("D", D, nq, nq, true)});
  // The same entries for the model's factorisation in lanes, where the
  // legs are its repeated branches: read as vectors, not gathered entry
  // by entry, and written so, one store a vector (docs/legs-as-lanes.md). mass_matrix_lower is then a call of it and copies out of
  // the lanes, so that the expressions are emitted once.
  m.branch_lanes = branch_lane_layout(m.legs, static_cast<int>(nq));
  if (!m.branch_lanes.empty()) {
    f.back().mirrors = "mass_matrix_lanes";
    f.push_back(lane_mass_matrix(D, nq, m.branch_lanes));
    f.back().internal = true;
  }
}

// The functions of the whole model that the model file asks for, in the order emitted.
void add_dynamics_functions(DerivedModel& m, const Dynamics& d, std::size_t nq) {
  auto add = [&](FunctionSpec fs) {
    if (m.spec.wants(fs.name)) m.functions.push_back(std::move(fs));
  };
  add_mass_matrix_functions(m, d.D, nq);
  add({"coriolis_matrix", "C(q, qd) from the Christoffel symbols of D, column-major; Ddot - 2C is skew", false,
       {kTrig, kQ, kQd, kP, "double* C"}, matrix_outputs("C", d.C, nq, nq)});
  add({"coriolis_vector", "C(q, qd) qd (recursive Newton-Euler with qdd = 0, no gravity)", false,
       {kTrig, kQ, kQd, kP, "double* Cqd"}, vector_outputs("Cqd", d.cqd)});
  add({"gravity", "g(q) = dP/dq", false, {kTrig, kQ, kP, "double* g"}, vector_outputs("g", d.g)});
  add({"nonlinear_effects", "h = C(q, qd) qd + g(q)", false, {kTrig, kQ, kQd, kP, "double* h"}, vector_outputs("h", d.h)});
  add({"inverse_dynamics", "tau = D(q) qdd + C(q, qd) qd + g(q) (recursive Newton-Euler)", false,
       {kTrig, kQ, kQd, kQdd, kP, "double* tau"}, vector_outputs("tau", d.tau)});
  {
    auto outs = matrix_outputs("dtau_dq", d.dtau.dtau_dq, nq, nq);
    for (auto& o : matrix_outputs("dtau_dqd", d.dtau.dtau_dqd, nq, nq)) outs.push_back(o);
    add({"inverse_dynamics_derivatives",
         "d tau/dq and d tau/dqd at (q, qd, qdd), nq x nq each, column-major (forward differentiation of the "
         "recursive Newton-Euler)",
         false, {kTrig, kQ, kQd, kQdd, kP, "double* dtau_dq", "double* dtau_dqd"}, outs});
  }
  add({"gravity_derivative", "dg/dq, nq x nq, column-major (symmetric)", false,
       {kTrig, kQ, kP, "double* dg_dq"}, matrix_outputs("dg_dq", d.dg, nq, nq)});
  add({"kinetic_energy", "K = 1/2 qd^T D(q) qd", true, {kTrig, kQ, kQd, kP}, {{"return", d.K}}});
  add({"potential_energy", "P = sum of m g z over the bodies", true, {kTrig, kQ, kP}, {{"return", d.P}}});
}

// Each contact's position, Jacobian and Jdot qd, as the model file asks.
void add_contact_functions(DerivedModel& m, const Stage& stage) {
  const ModelSpec& spec = m.spec;
  const bool want_contacts =
      spec.wants("contact_position") || spec.wants("contact_jacobian") || spec.wants("contact_jdot_qd");
  const auto nq = static_cast<std::size_t>(m.tree.nq());
  auto& f = m.functions;
  for (std::size_t k = 0; want_contacts && k < m.tree.contacts.size(); ++k) {
    const auto ct = contact_terms(m.tree, m.program, static_cast<int>(k));
    const std::string base = "contact_" + m.tree.contacts[k].name;
    if (spec.wants("contact_position"))
      f.push_back({base + "_position", "world position of contact " + m.tree.contacts[k].name, false,
                   {kTrig, kQ, kP, "double* pos"}, vector_outputs("pos", {ct.position[0], ct.position[1], ct.position[2]})});
    if (spec.wants("contact_jacobian"))
      f.push_back({base + "_jacobian", "dp/dq of contact " + m.tree.contacts[k].name + ", 3 x nq, column-major", false,
                   {kTrig, kQ, kP, "double* J"}, matrix_outputs("J", ct.jacobian, 3, nq)});
    if (spec.wants("contact_jdot_qd"))
      f.push_back({base + "_jdot_qd", "Jdot qd of contact " + m.tree.contacts[k].name, false,
                   {kTrig, kQ, kQd, kP, "double* out"},
                   vector_outputs("out", {ct.jdot_qd[0], ct.jdot_qd[1], ct.jdot_qd[2]})});
  }
  if (want_contacts) stage("contacts");
  if (spec.wants("frame_transforms"))
    f.push_back({"frame_transforms", "world pose of every frame (frame_names), 3 x 4 column-major at T[12 f]", false,
                 {kTrig, kQ, kP, "double* poses"}, vector_outputs("poses", frame_transform_outputs(spec, m.tree, m.program))});
}
}  // namespace

DerivedModel derive(const ModelSpec& spec, const Progress& progress, const DeriveOptions& options) {
  DerivedModel m;
  m.spec = spec;
  auto clock = std::chrono::steady_clock::now();
  const Stage stage = [&](const std::string& name) {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - clock).count();
    clock = now;
    m.stage_seconds.push_back({name, s});
    if (progress) progress(name, s);
  };
  m.tree = build_tree(spec);
  // Repeated legs: the dynamics are derived with their mounts turned by
  // symbols, so that the legs' expressions are the same up to the names of
  // their inputs and the emitter can compute them once, in the lanes of one
  // vector (leg_lanes.hpp). A contact's terms concern one leg: plain.
  if (options.legs_in_lanes) m.legs = find_leg_lanes(m.tree);
  if (!m.legs.empty()) m.lane_tree = with_symbolic_mounts(m.tree, m.legs);
  const SymbolicTree& dynamics_tree = m.legs.empty() ? m.tree : m.lane_tree;
  stage("kinematic tree");
  const Dynamics dynamics = derive_dynamics(spec, dynamics_tree, m.program, stage);
  add_dynamics_functions(m, dynamics, static_cast<std::size_t>(m.tree.nq()));
  add_contact_functions(m, stage);
  // Lanes pay where the legs are most of the work: the dynamics, not a contact's terms (one leg)
  for (auto& fn : m.functions) fn.legs_in_lanes = !m.legs.empty() && kLaneFunctions.count(fn.name) > 0;
  return m;
}

}  // namespace tripodyn::gen
