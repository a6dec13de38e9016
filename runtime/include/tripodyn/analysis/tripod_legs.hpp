#pragma once
/// @file tripod_legs.hpp
/// A model's insect legs as the analyses use them, read off its generated
/// header: the legs (the model file's `legs`: foot, coordinates, mount
/// angle) and the typed parameters r, d1, d2, d3 (M::param). Nothing is
/// looked up by name or copied from the model file by hand; a model without
/// them does not satisfy the concepts below and does not compile here.

#include <cstddef>

#include "tripodyn/analysis/leg_ik.hpp"
#include "tripodyn/model_concept.hpp"

namespace tripodyn::analysis {

namespace detail {
/// Every leg of M moves its foot by three coordinates (hip yaw, hip pitch, knee).
template <class M>
constexpr bool legs_have_three_coordinates() {
  if constexpr (requires { M::legs; }) {
    for (const auto& l : M::legs)
      if (l.n_coordinates != 3) return false;
    return !M::legs.empty();
  } else {
    return false;
  }
}
/// M's legs are A, B, C, in that order.
template <class M>
constexpr bool legs_are_abc() {
  if constexpr (requires { M::legs; }) {
    if (M::legs.size() != 3) return false;
    for (std::size_t i = 0; i < 3; ++i)
      if (M::legs[i].name[0] != "ABC"[i] || M::legs[i].name[1] != '\0') return false;
    return true;
  } else {
    return false;
  }
}
}  // namespace detail

/// A model whose legs are insect legs (thesis §3.1.2): three coordinates
/// each and the lengths r, d1, d2, d3 among its parameters (leg3, tripod15).
template <class M>
concept InsectLegModel = GeneratedModel<M> && detail::legs_have_three_coordinates<M>() &&
                         requires(const typename M::Params& p) {
                           M::param::r(p);
                           M::param::d1(p);
                           M::param::d2(p);
                           M::param::d3(p);
                         };

/// A model with tripod15's coordinates and its legs A, B, C, with the
/// platform mass M and gravity g among its parameters.
template <class M>
concept TripodModel = InsectLegModel<M> && M::nq == 15 && M::n_contacts == 3 && detail::legs_are_abc<M>() &&
                      requires(const typename M::Params& p) {
                        M::param::M(p);
                        M::param::g(p);
                      };

/// Legs A, B, C of a TripodModel (indices into M::legs); leg C is the back
/// leg of the thesis' motions (§3.2).
inline constexpr int leg_A = 0, leg_B = 1, leg_C = 2;

/// Index of the hip-yaw coordinate of leg `leg` (its first).
template <InsectLegModel M>
constexpr int first_coordinate(int leg) {
  return M::legs[static_cast<std::size_t>(leg)].first_coordinate;
}
/// Index (into contact_names) of the foot of leg `leg`.
template <InsectLegModel M>
constexpr int foot_contact(int leg) {
  return M::legs[static_cast<std::size_t>(leg)].contact;
}
/// Name of the foot of leg `leg`.
template <InsectLegModel M>
constexpr const char* foot_name(int leg) {
  return M::contact_names[static_cast<std::size_t>(foot_contact<M>(leg))];
}

/// Geometry of leg `leg` of M at parameters p.
template <InsectLegModel M>
InsectLeg insect_leg(const typename M::Params& p, int leg) {
  return InsectLeg{M::param::r(p), M::legs[static_cast<std::size_t>(leg)].mount_angle, M::param::d1(p), M::param::d2(p),
                   M::param::d3(p)};
}

}  // namespace tripodyn::analysis
