// Symbolic composite-rigid-body algorithm (RBDA table 6.2, 3-vector form):
// composite inertias (m, h = m c, I about the origin) accumulated from the
// leaves in local frames; for each joint, the momentum of its unit motion
// walked to the root gives one column of D, exploiting D's symmetry and
// the tree's sparsity (no entry between unrelated branches is formed).

#include "tripodyn/gen/algorithms.hpp"
#include "tripodyn/gen/symbolic_vectors.hpp"

namespace tripodyn::gen {

using GiNaC::ex;

namespace {
struct Composite {
  ex m = 0;
  V3 h{0, 0, 0};
  M3 I{0, 0, 0, 0, 0, 0, 0, 0, 0};
};

M3 named_symmetric(Program& p, const M3& a) {
  M3 r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i; j < 3; ++j) r[3 * i + j] = r[3 * j + i] = p.define(a[3 * i + j]);
  return r;
}

// R I R^T for the node's rotation: rotate the columns, then the rows.
M3 rotate_inertia(const TreeNode& n, const M3& I) {
  M3 cols;
  for (std::size_t j = 0; j < 3; ++j) {
    const V3 c = rotate(n, V3{I[j], I[3 + j], I[6 + j]});
    for (std::size_t i = 0; i < 3; ++i) cols[3 * i + j] = c[i];
  }
  M3 out;
  for (std::size_t i = 0; i < 3; ++i) {
    const V3 r = rotate(n, V3{cols[3 * i], cols[3 * i + 1], cols[3 * i + 2]});  // row i of (R I) -> column of (R I)^T
    for (std::size_t j = 0; j < 3; ++j) out[3 * j + i] = r[j];
  }
  return out;
}

// Moves a composite from a node to its parent through the node's step.
Composite to_parent(const TreeNode& n, const Composite& c, Program& p) {
  Composite r;
  r.m = c.m;
  if (n.kind == Step::Kind::Rotation) {
    r.h = named(p, rotate(n, c.h));
    r.I = named_symmetric(p, rotate_inertia(n, c.I));
  } else {
    // parallel axis for a first moment h about the old origin, shifted by r:
    // I' = I + (2 h.r + m r.r) 1 - (h r^T + r h^T + m r r^T)
    const V3 rv = scale(n.distance, unit(n.axis));
    r.h = named(p, add(c.h, scale(c.m, rv)));
    const ex diag = 2 * dot(c.h, rv) + c.m * dot(rv, rv);
    M3 I;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        I[3 * i + j] = c.I[3 * i + j] + (i == j ? diag : ex(0)) - (c.h[i] * rv[j] + rv[i] * c.h[j] + c.m * rv[i] * rv[j]);
    r.I = named_symmetric(p, I);
  }
  return r;
}
}  // namespace

std::vector<ex> mass_matrix(const SymbolicTree& tree, Program& prog) {
  const std::size_t n = tree.nodes.size();
  const auto nq = static_cast<std::size_t>(tree.nq());
  std::vector<Composite> comp(n);
  for (const auto& b : tree.bodies) {
    if (b.node < 0) continue;
    auto& c = comp[static_cast<std::size_t>(b.node)];
    c.m = c.m + b.mass;
    c.h = add(c.h, b.first_moment);
    for (std::size_t k = 0; k < 9; ++k) c.I[k] = c.I[k] + b.inertia_origin[k];
  }
  for (std::size_t i = n; i-- > 0;) {
    const TreeNode& node = tree.nodes[i];
    if (node.parent < 0) continue;
    const Composite up = to_parent(node, comp[i], prog);
    auto& c = comp[static_cast<std::size_t>(node.parent)];
    const std::string& g = tree.nodes[static_cast<std::size_t>(node.parent)].code_name;
    c.m = prog.define(c.m + up.m, {g, g + "_Cm"});
    c.h = named(prog, add(c.h, up.h), g, "Ch");
    M3 I;
    for (std::size_t k = 0; k < 9; ++k) I[k] = c.I[k] + up.I[k];
    c.I = named_symmetric(prog, I);
  }

  std::vector<ex> D(nq * nq, 0);
  for (std::size_t j = 0; j < n; ++j) {
    const TreeNode& nj = tree.nodes[j];
    if (!nj.joint) continue;
    const Composite& c = comp[j];
    const V3 u = unit(nj.axis);
    // momentum (linear p, angular L about the origin) of the unit joint motion
    V3 p, L;
    if (nj.kind == Step::Kind::Rotation) {
      p = named(prog, cross(u, c.h));
      L = named(prog, mat_vec(c.I, u));
    } else {
      p = scale(c.m, u);
      L = named(prog, cross(c.h, u));
    }
    const auto cj = static_cast<std::size_t>(nj.joint->coordinate);
    for (std::size_t i = j;;) {
      const TreeNode& ni = tree.nodes[i];
      if (ni.joint) {
        const auto ci = static_cast<std::size_t>(ni.joint->coordinate);
        const ex term = nj.joint->sign * ni.joint->sign *
                        (ni.kind == Step::Kind::Rotation ? L : p)[static_cast<std::size_t>(ni.axis)];
        D[ci * nq + cj] += term;
        if (ci != cj) D[cj * nq + ci] += term;
      }
      if (ni.parent < 0) break;
      if (ni.kind == Step::Kind::Rotation) {
        p = named(prog, rotate(ni, p));
        L = named(prog, rotate(ni, L));
      } else {
        L = named(prog, add(L, cross(scale(ni.distance, unit(ni.axis)), p)));
      }
      i = static_cast<std::size_t>(ni.parent);
    }
  }
  for (std::size_t i = 0; i < nq; ++i)
    for (std::size_t j = i; j < nq; ++j) D[i * nq + j] = D[j * nq + i] = prog.define(D[i * nq + j]);
  return D;
}

}  // namespace tripodyn::gen
