#pragma once
/// @file gait/gait_instantiation.hpp
/// Explicit instantiation of the gait for one tripod model, as Pinocchio's
/// .txx files do for its algorithms. The gait's entry points are templates
/// on the model; instantiated implicitly, each file that calls them compiles
/// the hybrid simulator, the step's controller and Newton again (40–80 s of
/// compiler CPU a file). Instead one library compiles them once per model:
///
///   // tripod15_gait.hpp, included by every user
///   #include "tripod15.hpp"
///   #include "tripodyn/gait/gait_instantiation.hpp"
///   TRIPODYN_GAIT_EXTERN(tripodyn::models::tripod15)
///
///   // tripod15_gait.cpp, the library's one source
///   #include "tripod15_gait.hpp"
///   TRIPODYN_GAIT_INSTANTIATE(tripodyn::models::tripod15)
///
/// tripodyn_add_model(<target> MODEL <file> GAIT) writes both files and the
/// library <target>_gait (cmake/TripodynModel.cmake). A file that includes
/// the gait's headers without the declaration still works: it instantiates
/// what it calls itself, as before.

#include "tripodyn/gait/gait_feasibility.hpp"
#include "tripodyn/gait/gait_fixed_point.hpp"
#include "tripodyn/gait/gait_orbit.hpp"
#include "tripodyn/gait/gait_return_map.hpp"
#include "tripodyn/gait/gait_section.hpp"
#include "tripodyn/gait/gait_step_jacobian.hpp"
#include "tripodyn/gait/kick_and_swing_step.hpp"
#include "tripodyn/gait/step_feedback.hpp"
#include "tripodyn/gait/travelling_gait.hpp"
#include "tripodyn/gait/travelling_gait_jacobian.hpp"
#include "tripodyn/gait/walk.hpp"

/// The gait's entry points for model M; `prefix` is `extern` (a declaration) or nothing (the definition).
#define TRIPODYN_GAIT_INSTANTIATIONS(prefix, M)                                                                     \
  namespace tripodyn::gait {                                                                                       \
  prefix template class StepController<M>;                                                                         \
  prefix template bool section_lift<M>(const SectionCoordinates&, Vector<M>&, Vector<M>&, Data<M>&);               \
  prefix template GaitStep gait_step<M>(const SectionCoordinates&, const StepParameters&, const M::Params&, bool,  \
                                        double);                                                                   \
  prefix template GaitOrbit<M> gait_orbit<M>(const SectionCoordinates&, const StepParameters&, const M::Params&,   \
                                             double);                                                              \
  prefix template GaitFeasibility<M> gait_feasibility<M>(const GaitOrbit<M>&, const M::Params&);                   \
  prefix template GaitStepJacobian gait_step_jacobian<M>(const SectionCoordinates&, const StepParameters&,         \
                                                        const M::Params&, const VariationalOptions&);              \
  prefix template SectionCoordinates rest_section<M>(const M::Params&);                                            \
  prefix template GaitFixedPoint find_gait_fixed_point<M>(const StepParameters&, const M::Params&, int,            \
                                                          const FixedPointOptions&, GaitJacobian);                 \
  prefix template GaitCycle gait_cycle<M>(const SectionCoordinates&, const CycleParameters&, const M::Params&,     \
                                          bool, double);                                                           \
  prefix template TravellingGait find_travelling_gait<M>(const TravelOptions&, const M::Params&);                  \
  prefix template std::optional<Eigen::MatrixXd> cycle_jacobian<M>(const SectionCoordinates&, const CycleParameters&, \
                                                                  const M::Params&, const VariationalOptions&);   \
  prefix template std::optional<Eigen::MatrixXd> travel_jacobian<M>(const Eigen::VectorXd&, const StepParameters&,   \
                                                                   const M::Params&, const VariationalOptions&);  \
  prefix template StepLinearisation linearise_step<M>(const SectionCoordinates&, const StepParameters&,            \
                                                      const M::Params&, GaitJacobian);                             \
  prefix template StepFeedbackDesign design_step_feedback<M>(const SectionCoordinates&, const StepParameters&,     \
                                                             double, const M::Params&);                            \
  prefix template Vector<M> perturbed_velocity<M>(Data<M>&, const Vector<M>&, const Vector<M>&,                    \
                                                  const Eigen::Matrix<double, 6, 1>&);                             \
  prefix template WalkResult<M> walk<M>(const Vector<M>&, const Vector<M>&, int, const WalkOptions<M>&,            \
                                        WalkObserver<M>&);                                                         \
  }

/// In the header a model's gait users include: they call the library's instances.
#define TRIPODYN_GAIT_EXTERN(M) TRIPODYN_GAIT_INSTANTIATIONS(extern, M)
/// In the library's one source file.
#define TRIPODYN_GAIT_INSTANTIATE(M) TRIPODYN_GAIT_INSTANTIATIONS(, M)
