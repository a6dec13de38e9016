#pragma once
/// @file contacts.hpp
/// Contact sets (which feet are on the ground) and their stacked kinematics.
///
/// Maths. For a set S = {k_1 < k_2 < ... < k_s} of contact indices of a
/// model, with p_k(q) the world position of contact k (3) and
/// J_k = ∂p_k/∂q (3 x nq):
///
///     J_S = [J_k1; J_k2; ...; J_ks]                    (3s x nq)
///     J̇_S q̇ = [J̇_k1 q̇; ...; J̇_ks q̇]                  (3s)
///
/// so that the stacked foot velocities are J_S q̇ and their accelerations
/// J_S q̈ + J̇_S q̇. Rows 3i..3i+2 belong to the i-th contact of S in
/// increasing index order, world axes (x, y, z), z the ground normal. These
/// are the constraint Jacobians ∂φ/∂q of the holonomic foot constraints
/// φ_k(q) = p_k(q) − p_k(q0) = 0 of the thesis' eq. 2.5.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// Index of the contact named `name` in M::contact_names, or nullopt.
template <GeneratedModel M>
constexpr std::optional<int> find_contact(std::string_view name) noexcept {
  for (int k = 0; k < M::n_contacts; ++k)
    if (name == std::string_view(M::contact_names[static_cast<std::size_t>(k)])) return k;
  return std::nullopt;
}

/// "foot_A, foot_B, foot_C": the contact names of M, for messages.
template <GeneratedModel M>
std::string contact_name_list() {
  std::string s;
  for (int k = 0; k < M::n_contacts; ++k) {
    if (k) s += ", ";
    s += M::contact_names[static_cast<std::size_t>(k)];
  }
  return M::n_contacts ? s : std::string("none");
}

/// Thrown by ContactSet::from_names for a name the model does not have.
class UnknownContact : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A set of contact indices of M, as a bitmask (bit k = contact k).
/// Trivially copyable, constexpr, no allocation.
template <GeneratedModel M>
class ContactSet {
  static_assert(M::n_contacts <= 32, "ContactSet holds at most 32 contacts");

 public:
  constexpr ContactSet() noexcept = default;

  /// All contacts of M.
  static constexpr ContactSet all() noexcept { return from_mask(full_mask()); }
  /// From a bitmask; bits >= n_contacts are dropped.
  static constexpr ContactSet from_mask(std::uint32_t mask) noexcept {
    ContactSet s;
    s.bits_ = mask & full_mask();
    return s;
  }
  /// From indices; throws std::out_of_range for an index outside [0, n_contacts).
  static constexpr ContactSet of(std::initializer_list<int> indices) {
    ContactSet s;
    for (int k : indices) s.insert(k);
    return s;
  }
  /// From names in M::contact_names; throws UnknownContact naming the model
  /// and its contacts for a name it does not have.
  static ContactSet from_names(std::initializer_list<std::string_view> names) {
    ContactSet s;
    for (std::string_view n : names) {
      const auto k = find_contact<M>(n);
      if (!k)
        throw UnknownContact("unknown contact '" + std::string(n) + "' for model " + M::name +
                             " (its contacts: " + contact_name_list<M>() + ")");
      s.bits_ |= 1u << *k;
    }
    return s;
  }
  /// Non-throwing variant: nullopt and `error` set for an unknown name.
  static std::optional<ContactSet> try_from_names(std::initializer_list<std::string_view> names,
                                                  std::string* error = nullptr) {
    try {
      return from_names(names);
    } catch (const UnknownContact& e) {
      if (error) *error = e.what();
      return std::nullopt;
    }
  }

  constexpr ContactSet& insert(int k) {
    check(k);
    bits_ |= 1u << k;
    return *this;
  }
  constexpr ContactSet& erase(int k) {
    check(k);
    bits_ &= ~(1u << k);
    return *this;
  }
  constexpr bool contains(int k) const noexcept {
    return k >= 0 && k < M::n_contacts && ((bits_ >> k) & 1u);
  }
  constexpr int size() const noexcept { return __builtin_popcount(bits_); }
  constexpr bool empty() const noexcept { return bits_ == 0; }
  constexpr std::uint32_t mask() const noexcept { return bits_; }
  /// Contact index of the i-th member (increasing index order), i in [0, size()).
  constexpr int index(int i) const noexcept {
    std::uint32_t b = bits_;
    for (int n = 0; n < i; ++n) b &= b - 1;
    return b ? __builtin_ctz(b) : -1;
  }
  /// Position of contact k among the members (its row block is 3*rank), or -1.
  constexpr int rank(int k) const noexcept {
    return contains(k) ? __builtin_popcount(bits_ & ((1u << k) - 1u)) : -1;
  }
  /// Name of the i-th member.
  constexpr const char* name(int i) const noexcept {
    const int k = index(i);
    return k >= 0 ? M::contact_names[static_cast<std::size_t>(k)] : "";
  }
  /// "{foot_A, foot_C}".
  std::string to_string() const {
    std::string s = "{";
    for (int i = 0; i < size(); ++i) {
      if (i) s += ", ";
      s += name(i);
    }
    return s + "}";
  }

  constexpr ContactSet operator|(ContactSet o) const noexcept { return from_mask(bits_ | o.bits_); }
  constexpr ContactSet operator&(ContactSet o) const noexcept { return from_mask(bits_ & o.bits_); }
  /// Set difference.
  constexpr ContactSet operator-(ContactSet o) const noexcept { return from_mask(bits_ & ~o.bits_); }
  constexpr bool operator==(const ContactSet&) const noexcept = default;
  constexpr bool is_subset_of(ContactSet o) const noexcept { return (bits_ & ~o.bits_) == 0; }

  /// Iterates over the member contact indices in increasing order.
  class iterator {
   public:
    constexpr explicit iterator(std::uint32_t b) noexcept : b_(b) {}
    constexpr int operator*() const noexcept { return __builtin_ctz(b_); }
    constexpr iterator& operator++() noexcept {
      b_ &= b_ - 1;
      return *this;
    }
    constexpr bool operator==(const iterator&) const noexcept = default;

   private:
    std::uint32_t b_;
  };
  constexpr iterator begin() const noexcept { return iterator(bits_); }
  constexpr iterator end() const noexcept { return iterator(0); }

 private:
  static constexpr std::uint32_t full_mask() noexcept {
    return M::n_contacts >= 32 ? 0xffffffffu : ((1u << M::n_contacts) - 1u);
  }
  static constexpr void check(int k) {
    if (k < 0 || k >= M::n_contacts)
      throw std::out_of_range("contact index out of range for model " + std::string(M::name));
  }
  std::uint32_t bits_ = 0;
};

/// J_S: the Jacobians of the contacts in S stacked (3|S| x nq), resized to
/// 3|S| rows (no allocation: fixed maximum size).
template <GeneratedModel M>
void stacked_jacobian(const typename M::Trig& t, const Vector<M>& q, const typename M::Constants& k, ContactSet<M> S,
                      StackedJacobian<M>& J) {
  J.resize(3 * S.size(), M::nq);
  ContactJacobian<M> Jk;
  int i = 0;
  for (int c : S) {
    M::contact_jacobian(c, t, q.data(), k, Jk.data());
    J.template middleRows<3>(3 * i++) = Jk;
  }
}

/// J̇_S q̇: the contact terms J̇_k q̇ of the contacts in S stacked (3|S|).
template <GeneratedModel M>
void stacked_jdot_qd(const typename M::Trig& t, const Vector<M>& q, const Vector<M>& qd,
                     const typename M::Constants& k, ContactSet<M> S, StackedVector<M>& out) {
  out.resize(3 * S.size());
  Vector3 a;
  int i = 0;
  for (int c : S) {
    M::contact_jdot_qd(c, t, q.data(), qd.data(), k, a.data());
    out.template segment<3>(3 * i++) = a;
  }
}

/// The stacked contact positions of S (3|S|), world axes.
template <GeneratedModel M>
void stacked_positions(const typename M::Trig& t, const Vector<M>& q, const typename M::Constants& k, ContactSet<M> S,
                       StackedVector<M>& out) {
  out.resize(3 * S.size());
  Vector3 x;
  int i = 0;
  for (int c : S) {
    M::contact_position(c, t, q.data(), k, x.data());
    out.template segment<3>(3 * i++) = x;
  }
}

}  // namespace tripodyn
