#pragma once
/// @file analysis/virtual_constraint.hpp
/// A virtual holonomic constraint q = Φ(s) (thesis §2.7–2.8, eq. 2.26–2.27):
/// one passive coordinate s = q[passive] and every actuated coordinate a
/// function of it. Kinds:
///   * frozen: every actuated coordinate constant (Φ′ = e_s, Φ″ = 0);
///   * polynomial: one actuated coordinate q_c = Σ_k c_k (s − s_ref)^k, the
///     others frozen; the linear gain q_c = q_c0 + k1 (s − s*) of §3.2.5 is
///     the degree-1 case;
///   * Lagrange (the motion generator of eq. 3.112, corrected): q_c(s_a) = q_a,
///     q_c(s_b) = q_b, and a free curvature k3:
///         q_c(s) = q_a (s − s_b)/(s_a − s_b) + q_b (s − s_a)/(s_b − s_a) + k3 (s − s_a)(s − s_b).
///     (The thesis prints k1(φ − φτ2) + k1(φ − φτ1) + k3(…): it does not
///     meet its own end conditions; the divided Lagrange basis above does.)
///     It is a quadratic polynomial, defined on [min(s_a, s_b), max(s_a, s_b)];
///   * user code: a function filling Φ(s), Φ′(s), Φ″(s);
///   * user code in another chart: s is an actuated coordinate q[parameter]
///     and the function fills the passive coordinate (and the others) as
///     functions of it, for a curve that is not a graph over the passive
///     coordinate (the static-balance curve through its folds).
/// evaluate() returns the full coordinate vectors: Φ(s) with Φ(s)[parameter] = s,
/// Φ′ with 1 there, Φ″ with 0 there (parameter = passive except in the chart form).
/// The reduced dynamics always takes the passive coordinate's row. Every constraint has a domain [lower, upper];
/// callers check contains(s) (outside it the constraint is not defined).
/// Polynomial evaluation is allocation-free (fixed coefficient arrays).

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::analysis {

template <GeneratedModel M>
class VirtualConstraint {
 public:
  using Vec = Vector<M>;
  /// User code: fills Φ(s), Φ′(s), Φ″(s) (full nq vectors; the passive entries are overwritten with s, 1, 0).
  using Function = std::function<void(double s, Vec& q, Vec& dq, Vec& ddq)>;
  static constexpr int max_degree = 8;

  /// Every actuated coordinate at q_frozen (q_frozen[passive] is ignored).
  static VirtualConstraint frozen(int passive, const Vec& q_frozen) {
    check_index(passive, "passive coordinate");
    VirtualConstraint c;
    c.passive_ = passive;
    c.base_ = q_frozen;
    return c;
  }

  /// q[coordinate] = Σ_k coefficients[k] (s − s_ref)^k; the others frozen at q_frozen.
  static VirtualConstraint polynomial(int passive, const Vec& q_frozen, int coordinate,
                                      const std::vector<double>& coefficients, double s_ref = 0.0) {
    VirtualConstraint c = frozen(passive, q_frozen);
    c.add_polynomial(coordinate, coefficients, s_ref);
    return c;
  }

  /// The linear gain through a point: q[coordinate] = q_frozen[coordinate] + gain (s − s_star).
  static VirtualConstraint linear(int passive, const Vec& q_frozen, int coordinate, double gain, double s_star) {
    return polynomial(passive, q_frozen, coordinate, {q_frozen[coordinate], gain}, s_star);
  }

  /// Corrected eq. 3.112: q[coordinate] goes from q_a at s_a to q_b at s_b, curvature k3; domain between s_a and s_b.
  static VirtualConstraint lagrange(int passive, const Vec& q_frozen, int coordinate, double s_a, double q_a,
                                    double s_b, double q_b, double k3) {
    if (!(s_a != s_b)) throw std::invalid_argument("Lagrange constraint: the two end values of s must differ");
    // expand in powers of (s - s_a): q_a + (q_b - q_a)/(s_b - s_a) x + k3 x (x - (s_b - s_a))
    const double L = s_b - s_a;
    VirtualConstraint c = polynomial(passive, q_frozen, coordinate, {q_a, (q_b - q_a) / L - k3 * L, k3}, s_a);
    c.set_domain(std::min(s_a, s_b), std::max(s_a, s_b));
    return c;
  }

  static VirtualConstraint user(int passive, Function f, double lower, double upper) {
    check_index(passive, "passive coordinate");
    if (!f) throw std::invalid_argument("user constraint: empty function");
    VirtualConstraint c;
    c.passive_ = passive;
    c.base_.setZero();
    c.user_ = std::move(f);
    c.set_domain(lower, upper);
    return c;
  }

  /// User code parametrised by the actuated coordinate q[parameter]: f fills every other entry, the passive one too.
  static VirtualConstraint user_chart(int passive, int parameter, Function f, double lower, double upper) {
    check_index(parameter, "parameter coordinate");
    VirtualConstraint c = user(passive, std::move(f), lower, upper);
    c.parameter_ = parameter;
    return c;
  }

  /// Restricts the constraint to [lower, upper].
  void set_domain(double lower, double upper) {
    if (!(lower < upper)) throw std::invalid_argument("constraint domain: lower must be < upper");
    lower_ = lower;
    upper_ = upper;
  }
  int passive() const noexcept { return passive_; }
  /// The coordinate s is: the passive one, or an actuated one for a user_chart constraint.
  int parameter() const noexcept { return parameter_ < 0 ? passive_ : parameter_; }
  double lower() const noexcept { return lower_; }
  double upper() const noexcept { return upper_; }
  bool contains(double s) const noexcept { return s >= lower_ && s <= upper_; }
  /// The frozen values (and the constant terms of the polynomials' coordinates replaced by their value at s = s_ref).
  const Vec& base() const noexcept { return base_; }

  /// Φ(s), Φ′(s), Φ″(s).
  void evaluate(double s, Vec& q, Vec& dq, Vec& ddq) const {
    if (user_) {
      q = base_;
      dq.setZero();
      ddq.setZero();
      user_(s, q, dq, ddq);
    } else {
      q = base_;
      dq.setZero();
      ddq.setZero();
      for (int i = 0; i < n_poly_; ++i) {
        const Poly& p = poly_[static_cast<std::size_t>(i)];
        const double x = s - p.s_ref;
        double v = 0, d1 = 0, d2 = 0;  // Horner for the value and both derivatives
        for (int k = p.degree; k >= 0; --k) {
          d2 = d2 * x + 2 * d1;
          d1 = d1 * x + v;
          v = v * x + p.c[static_cast<std::size_t>(k)];
        }
        q[p.coordinate] = v;
        dq[p.coordinate] = d1;
        ddq[p.coordinate] = d2;
      }
    }
    const int k = parameter();
    q[k] = s;
    dq[k] = 1.0;
    ddq[k] = 0.0;
  }

  /// Adds (or replaces) the polynomial of one actuated coordinate.
  void add_polynomial(int coordinate, const std::vector<double>& coefficients, double s_ref = 0.0) {
    check_index(coordinate, "constrained coordinate");
    if (coordinate == passive_) throw std::invalid_argument("the constrained coordinate is the passive one");
    if (coefficients.empty() || static_cast<int>(coefficients.size()) > max_degree + 1)
      throw std::invalid_argument("polynomial constraint: 1 to " + std::to_string(max_degree + 1) + " coefficients");
    Poly p;
    p.coordinate = coordinate;
    p.degree = static_cast<int>(coefficients.size()) - 1;
    p.s_ref = s_ref;
    for (std::size_t k = 0; k < coefficients.size(); ++k) p.c[k] = coefficients[k];
    for (int i = 0; i < n_poly_; ++i)
      if (poly_[static_cast<std::size_t>(i)].coordinate == coordinate) {
        poly_[static_cast<std::size_t>(i)] = p;
        return;
      }
    poly_[static_cast<std::size_t>(n_poly_++)] = p;
  }

 private:
  struct Poly {
    int coordinate = 0, degree = 0;
    double s_ref = 0.0;
    std::array<double, max_degree + 1> c{};
  };
  static void check_index(int i, const char* what) {
    if (i < 0 || i >= M::nq) throw std::invalid_argument(std::string(what) + " index out of range");
  }

  int passive_ = 0;
  int parameter_ = -1;  ///< -1: s is the passive coordinate
  Vec base_ = Vec::Zero();
  std::array<Poly, M::nq> poly_{};
  int n_poly_ = 0;
  Function user_;
  double lower_ = -std::numeric_limits<double>::infinity();
  double upper_ = std::numeric_limits<double>::infinity();
};

}  // namespace tripodyn::analysis
