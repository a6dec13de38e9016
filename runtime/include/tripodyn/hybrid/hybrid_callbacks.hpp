#pragma once
/// @file hybrid/hybrid_callbacks.hpp
/// The caller's controller and observer behind one indirect call each, so
/// that the hybrid simulator is one function per model (simulate_hybrid_core,
/// hybrid/simulate_hybrid.hpp), compiled once in the model's runtime library
/// (tripodyn/runtime_instantiation.hpp), whatever lambdas its callers pass.
/// One call through a function pointer per right-hand side costs nothing
/// next to the constrained-dynamics solve it precedes. Neither owns what it
/// refers to: both live only for the call of simulate_hybrid_core.

#include <memory>
#include <type_traits>

#include "tripodyn/hybrid/event.hpp"
#include "tripodyn/hybrid/flow.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// A reference to a controller u(t, q, q̇, mode) -> τ (HybridController).
template <GeneratedModel M>
class HybridControllerRef {
 public:
  template <class C>
    requires(HybridController<C, M> && !std::is_same_v<std::remove_cv_t<C>, HybridControllerRef>)
  explicit HybridControllerRef(C& control) noexcept
      : object_(const_cast<void*>(static_cast<const void*>(std::addressof(control)))), call_(&call<C>) {}

  Vector<M> operator()(double t, const Vector<M>& q, const Vector<M>& qd, Mode<M> mode) const {
    return call_(object_, t, q, qd, mode);
  }

 private:
  template <class C>
  static Vector<M> call(void* object, double t, const Vector<M>& q, const Vector<M>& qd, Mode<M> mode) {
    return (*static_cast<C*>(object))(t, q, qd, mode);
  }

  void* object_;
  Vector<M> (*call_)(void*, double, const Vector<M>&, const Vector<M>&, Mode<M>);
};

/// A reference to an observer observe(t, q, q̇, mode); one that returns
/// void is seen as returning true (the run goes on).
template <GeneratedModel M>
class HybridObserverRef {
 public:
  template <class O>
    requires(std::is_invocable_v<O&, double, const Vector<M>&, const Vector<M>&, Mode<M>> &&
             !std::is_same_v<std::remove_cv_t<O>, HybridObserverRef>)
  explicit HybridObserverRef(O& observe) noexcept
      : object_(const_cast<void*>(static_cast<const void*>(std::addressof(observe)))), call_(&call<O>) {}

  bool operator()(double t, const Vector<M>& q, const Vector<M>& qd, Mode<M> mode) const {
    return call_(object_, t, q, qd, mode);
  }

 private:
  template <class O>
  static bool call(void* object, double t, const Vector<M>& q, const Vector<M>& qd, Mode<M> mode) {
    O& observe = *static_cast<O*>(object);
    using R = std::invoke_result_t<O&, double, const Vector<M>&, const Vector<M>&, Mode<M>>;
    if constexpr (std::is_convertible_v<R, bool>) {
      return static_cast<bool>(observe(t, q, qd, mode));
    } else {
      observe(t, q, qd, mode);
      return true;
    }
  }

  void* object_;
  bool (*call_)(void*, double, const Vector<M>&, const Vector<M>&, Mode<M>);
};

}  // namespace tripodyn
