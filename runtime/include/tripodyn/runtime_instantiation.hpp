#pragma once
/// @file runtime_instantiation.hpp
/// Explicit instantiation of the runtime for one model, as the gait's
/// (gait/gait_instantiation.hpp). The runtime's algorithms are templates on
/// the model; instantiated implicitly, every file that calls them compiles
/// them again (the hybrid simulator alone 20–30 s of compiler CPU a file).
/// Instead one library compiles them once per model:
///
///   // tripod15_runtime.hpp, included by every user
///   #include "tripod15.hpp"
///   #include "tripodyn/runtime_instantiation.hpp"
///   TRIPODYN_RUNTIME_EXTERN(tripodyn::models::tripod15)
///
///   // tripod15_runtime.cpp, the library's one source
///   #include "tripod15_runtime.hpp"
///   TRIPODYN_RUNTIME_INSTANTIATE(tripodyn::models::tripod15)
///
/// tripodyn_add_model(<target> MODEL <file> RUNTIME) writes both files and
/// the library <target>_runtime (cmake/TripodynModel.cmake). Only functions
/// that are not inline are listed (an extern template declaration does not
/// stop a compiler from instantiating an inline one for inlining), and each
/// takes no callable of the caller's type: those that do are thin templates
/// over one of these (simulate_hybrid over simulate_hybrid_core). A file that
/// includes the runtime's headers without the declaration still works: it
/// instantiates what it calls itself.

#include "tripodyn/hybrid/simulate_hybrid.hpp"

/// The runtime's entry points for model M; `prefix` is `extern` (a declaration) or nothing (the definition).
#define TRIPODYN_RUNTIME_INSTANTIATIONS(prefix, M)                                                             \
  namespace tripodyn {                                                                                        \
  prefix template HybridResult<M> simulate_hybrid_core<M>(Data<M>&, const Vector<M>&, const Vector<M>&, Mode<M>, \
                                                          HybridControllerRef<M>, double, double,               \
                                                          HybridObserverRef<M>, const HybridOptions<M>&);       \
  }

/// In the header a model's users include: they call the library's instances.
#define TRIPODYN_RUNTIME_EXTERN(M) TRIPODYN_RUNTIME_INSTANTIATIONS(extern, M)
/// In the library's one source file.
#define TRIPODYN_RUNTIME_INSTANTIATE(M) TRIPODYN_RUNTIME_INSTANTIATIONS(, M)
