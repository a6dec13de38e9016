#pragma once
/// @file hybrid/event.hpp
/// The hybrid simulator's modes and events, and the fixed-capacity log the
/// events are written to (hybrid/simulate_hybrid.hpp).
///
/// A mode is the set of feet on the ground, a ContactSet<M> (contacts.hpp).
/// An event is a guard crossing and what was done about it: its time and
/// kind, the foot (or coordinate) it concerns, the mode before and after,
/// the kinetic energy before and after, and for a touchdown the impact's
/// state, velocities and impulses, so that a caller can check the reset
/// (momentum balance, restitution) without running it again.

#include <array>
#include <cstddef>

#include "tripodyn/contacts.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// The mode of the hybrid system: the feet on the ground.
template <GeneratedModel M>
using Mode = ContactSet<M>;

/// What happened at an event.
enum class EventKind : int {
  touchdown,     ///< a free foot's height crossed 0 moving down: impact, new mode
  lift_off,      ///< a stance foot's normal force crossed 0 (or was negative at a mode change): foot leaves
  slip,          ///< a stance foot's |λ_t| crossed μ λ_n: the run stops
  joint_limit,   ///< a coordinate reached a limit: the run stops
  torque_limit,  ///< a torque reached its limit: the run stops
  fall,          ///< too long without a foot on the ground, or the platform below its height: the run stops
  singular,      ///< D or J D^-1 Jᵀ reached its pivot tolerance: the run stops
};

constexpr const char* to_string(EventKind k) noexcept {
  switch (k) {
    case EventKind::touchdown: return "touchdown";
    case EventKind::lift_off: return "lift-off";
    case EventKind::slip: return "slip";
    case EventKind::joint_limit: return "joint limit";
    case EventKind::torque_limit: return "torque limit";
    case EventKind::fall: return "fall";
    case EventKind::singular: return "singular state";
  }
  return "unknown event";
}

/// One logged event.
template <GeneratedModel M>
struct HybridEvent {
  double t = 0.0;                          ///< event time, s
  EventKind kind = EventKind::touchdown;
  int foot = -1;  ///< contact index (touchdown, lift-off, slip), coordinate (joint, torque limit), -1 (fall, singular)
  Mode<M> before{};                        ///< mode before the event
  Mode<M> after{};                         ///< mode after it (== before for the stopping kinds)
  double kinetic_energy_before = 0.0;      ///< ½ q̇ᵀ D q̇ just before, J
  double kinetic_energy_after = 0.0;       ///< just after (equal but at an impact)
  // touchdown only (else: q, q̇⁻ = q̇⁺ at the event, no impulse)
  Mode<M> impulse_set{};                   ///< the feet that took an impulse (resolve_impact's S)
  int table_3_8_row = 0;                   ///< the impact's row of thesis Table 3.8, 0 if not listed
  Vector<M> q = Vector<M>::Zero();         ///< configuration at the event
  Vector<M> qd_before = Vector<M>::Zero();  ///< q̇⁻
  Vector<M> qd_after = Vector<M>::Zero();   ///< q̇⁺
  std::array<Vector3, M::n_contacts> impulse{};  ///< Λ per contact (zero outside impulse_set), world axes, N s
};

/// The events of one run, in time order, in fixed storage: nothing is
/// allocated, and a run that would log more than its capacity (or than
/// HybridOptions::max_events) stops with Status::event_budget_exhausted.
template <GeneratedModel M>
class EventLog {
 public:
  static constexpr std::size_t capacity = 128;

  /// false (nothing written) when full.
  bool push(const HybridEvent<M>& e) noexcept {
    if (size_ >= capacity) return false;
    events_[size_++] = e;
    return true;
  }
  void clear() noexcept { size_ = 0; }
  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }
  const HybridEvent<M>& operator[](std::size_t i) const noexcept { return events_[i]; }
  const HybridEvent<M>& back() const noexcept { return events_[size_ - 1]; }
  const HybridEvent<M>* begin() const noexcept { return events_.data(); }
  const HybridEvent<M>* end() const noexcept { return events_.data() + size_; }
  /// How many events of kind k were logged.
  std::size_t count(EventKind k) const noexcept {
    std::size_t n = 0;
    for (const auto& e : *this) n += e.kind == k;
    return n;
  }

 private:
  std::array<HybridEvent<M>, capacity> events_{};
  std::size_t size_ = 0;
};

}  // namespace tripodyn
