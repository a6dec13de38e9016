#pragma once
/// @file model_registry.hpp
/// A thin type-erased registry of the compiled-in generated models for the
/// command-line program. One abstract interface, Model, implemented by a
/// template adapter over any tripodyn::GeneratedModel (model_registry.cpp);
/// one instance per bundled model. Virtual calls are fine here: the CLI is
/// not a hot path. Vectors and matrices are Eigen dynamic objects indexed
/// (row, column), so no caller sees the column-major raw arrays.

#include <Eigen/Core>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "analysis_requests.hpp"
#include "tripodyn/simulation_options.hpp"
#include "tripodyn/viewer/page.hpp"

namespace tripodyn::cli {

/// A parameter of the model file.
struct ParameterInfo {
  std::string name;
  bool baked = false;      ///< folded into the generated code (not settable)
  double value = 0.0;      ///< default (runtime) or baked value; NaN if value_text is not a number
  std::string value_text;  ///< as written in the model file, e.g. "pi/6"
  std::string doc;
};

/// A coordinate or contact with its documentation from the generated header.
struct NamedItem {
  std::string name;
  std::string doc;
};

/// Runtime parameter values of one model, in the order of M::param_names.
using ParameterValues = std::vector<double>;

struct ContactEval {
  std::string name;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::MatrixXd J;  ///< 3 x nq
  Eigen::Vector3d jdot_qd = Eigen::Vector3d::Zero();
};

/// Everything `tripodyn eval` prints.
struct EvalResult {
  Eigen::MatrixXd D, C;  ///< nq x nq
  Eigen::VectorXd Cqd, g, tau;
  double kinetic = 0.0, potential = 0.0;
  std::vector<ContactEval> contacts;  ///< in the model's contact order
};

/// A run of `tripodyn simulate`: the initial state and force, and the
/// runtime's own options (integrator, step, tolerances).
struct SimulationRequest {
  Eigen::VectorXd q0, qd0, tau;
  double t_end = 1.0;
  SimulationOptions options{};
};

struct SimulationOutcome {
  bool ok = true;
  bool invalid_argument = false;  ///< the runtime rejected the request (a usage error)
  std::string status;             ///< tripodyn::to_string(Status)
  std::string reason;
  double t_event = 0.0;      ///< where the run stopped
  double t_last_good = 0.0;  ///< time of the last good state
  int pivot_index = -1;      ///< coordinate of the failing pivot, -1 if none
  double min_pivot_ratio = 1.0;
  std::size_t steps = 0, rhs_evaluations = 0;
};

/// Called at every confirmed output time (strictly before a stop event)
/// with q and qd (nq each) and K + P.
using SimulationObserver = std::function<void(double t, const double* q, const double* qd, double energy)>;

struct ImpactRequest {
  Eigen::VectorXd q, qd;
  std::vector<int> contacts;  ///< candidate contact indices (model contacts only)
  double e = 0.0;
};

struct ImpactOutcome {
  bool ok = true;
  std::string status;
  std::string reason;
  Eigen::VectorXd qd_plus;
  /// Impulse of every candidate contact (zero for one that takes none), world axes.
  std::vector<std::pair<int, Eigen::Vector3d>> impulse;
  std::vector<int> impacting, stance_before, active, contacts_after;             ///< contact indices
  std::vector<std::pair<int, Eigen::Vector3d>> velocity_before, velocity_after;  ///< J_k qd of the candidates
  double kinetic_before = 0.0, kinetic_after = 0.0;
  int consistent_sets = 0;
  int table_row = 0;
  std::string table_description;
};

/// One compiled-in model.
class Model {
 public:
  virtual ~Model() = default;

  virtual std::string_view name() const = 0;
  /// The one-line description of the model file ("" if none).
  virtual const std::string& description() const = 0;
  /// The model file the generated code came from, e.g. "tripod12.yaml" (M::model_file).
  virtual const std::string& model_file() const = 0;
  virtual int nq() const = 0;
  virtual const std::vector<NamedItem>& coordinates() const = 0;
  virtual const std::vector<NamedItem>& contacts() const = 0;
  /// Feet always on the ground that are not contacts of the model (tripod12's root foot A).
  virtual const std::vector<std::string>& pinned_contacts() const = 0;
  /// Runtime parameters (in Params order) followed by the baked ones.
  virtual const std::vector<ParameterInfo>& parameters() const = 0;

  /// Defaults of the runtime parameters.
  virtual ParameterValues default_parameters() const = 0;

  virtual EvalResult eval(const ParameterValues& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd) const = 0;
  virtual SimulationOutcome simulate(const ParameterValues& p, const SimulationRequest& req,
                                     const SimulationObserver& observe) const = 0;
  virtual ImpactOutcome impact(const ParameterValues& p, const ImpactRequest& req) const = 0;

  /// The model file's `posture` (0 where it gives none).
  virtual Eigen::VectorXd posture() const = 0;
  /// What the viewer page draws along the rows (t[r], q[r]) kept of at most `max_rows`
  /// (tripodyn/viewer/model_page.hpp): every frame's world pose and every contact's position, computed by the
  /// generated code; `forces` (empty, or 3 a contact a row) the ground's force on each foot. UsageError for a
  /// model generated without frame_transforms.
  virtual viewer::Scene viewer_scene(const ParameterValues& p, const std::vector<double>& t,
                                     const std::vector<Eigen::VectorXd>& q,
                                     const std::vector<std::vector<double>>& forces, std::size_t max_rows) const = 0;

  /// Indices of the passive coordinates (the model file's `passive`).
  virtual const std::vector<int>& passive_coordinates() const = 0;
  /// The two-leg-stance analyses (push_report.hpp, phase_report.hpp), for a model with one passive coordinate
  /// (and a contact, for the push); the JSON the commands print. UsageError for another model or a bad request,
  /// RuntimeFailure for a search or an integration that failed.
  virtual nlohmann::ordered_json push(const ParameterValues& p, const PushRequest& req) const = 0;
  /// check_only: the request checked (as the run checks it before anything is written), nothing run.
  virtual nlohmann::ordered_json phase_portrait(const ParameterValues& p, const PhaseRequest& req,
                                                bool check_only = false) const = 0;

  // Non-virtual helpers over the above.

  std::vector<std::string> coordinate_names() const;
  std::vector<std::string> contact_names() const;
  /// Index of a contact, or -1.
  int find_contact(std::string_view name) const;
  /// Sets runtime parameter `name`; throws UsageError for an unknown or a baked one.
  void set_parameter(ParameterValues& values, std::string_view name, double value) const;
  /// A vector of nq numbers from `text`; throws UsageError with the expected
  /// length and the coordinate names otherwise.
  Eigen::VectorXd parse_coordinates(std::string_view text, std::string_view option) const;
  /// Index of a coordinate, or -1.
  int find_coordinate(std::string_view name) const;
  /// The one passive coordinate an analysis `command` needs; UsageError saying what the model has otherwise.
  int single_passive_coordinate(std::string_view command) const;
};

/// Runtime parameter values from `--param NAME=VALUE` items (each item may
/// hold several comma-separated assignments), applied in order to the defaults.
ParameterValues parse_parameters(const Model& model, const std::vector<std::string>& items);

/// All compiled-in models, in the order of generated/CMakeLists.txt.
const std::vector<const Model*>& models();
/// The model called `name`; throws UsageError listing the models otherwise.
const Model& find_model(std::string_view name);
std::vector<std::string> model_names();

}  // namespace tripodyn::cli
