#pragma once
/// @file model_spec.hpp
/// A model file after parsing: every expression already a GiNaC expression,
/// every item with the place in the file it came from. Produced by
/// parse_model_file() (model_parser.hpp), consumed by build_tree().

#include <ginac/ginac.h>

#include <array>
#include <string_view>
#include <map>
#include <string>
#include <vector>

namespace tripodyn::gen {

/// A place in a model file (1-based line and column).
struct SourceLocation {
  int line = 0;
  int column = 0;
};

struct Parameter {
  std::string name;
  GiNaC::ex value;  ///< exact constant (decimal literals become rationals; may hold pi)
  std::string value_text;
  bool runtime = true;   ///< field of the generated Params struct; else baked in
  std::string doc;
  GiNaC::symbol symbol;  ///< stands for the parameter in runtime expressions
  SourceLocation where;
};

struct DerivedParameter {
  std::string name;
  std::string text;
  GiNaC::ex value;  ///< in terms of parameter symbols (baked ones already substituted)
  SourceLocation where;
};

struct Coordinate {
  std::string name;
  std::string doc;
  SourceLocation where;
};

/// One elementary transform of a frame's placement: a rotation about, or a
/// translation along, one axis of the current frame. A D-H row
/// (Rz θ, Tz d, Tx a, Rx α) is four of them.
struct Step {
  enum class Kind { Rotation, Translation };
  Kind kind = Kind::Rotation;
  int axis = 2;  ///< 0 = x, 1 = y, 2 = z
  GiNaC::ex amount;  ///< angle or distance; may hold at most one coordinate, as ±q + offset
  std::string text;
  SourceLocation where;
};

struct Frame {
  std::string name;
  std::string parent;  ///< "world" for the root
  std::vector<Step> steps;
  SourceLocation where;
  SourceLocation parent_where;
};

struct Body {
  std::string name;
  std::string frame;
  GiNaC::ex mass;
  std::array<GiNaC::ex, 3> com;       ///< centre of mass in the frame
  std::array<GiNaC::ex, 9> inertia;   ///< about the centre of mass, frame axes, row-major
  SourceLocation where;
  SourceLocation frame_where;
};

struct Contact {
  std::string name;
  std::string frame;
  std::array<GiNaC::ex, 3> point;
  SourceLocation where;
  SourceLocation frame_where;
};

/// A leg as the analyses see it (the model file's `legs`): the contact at
/// its foot, the frame it is mounted on, and what follows from them.
struct Leg {
  std::string name;
  std::string contact;
  std::string mount;  ///< frame whose placement in its parent is the leg's mount, turned about z only
  SourceLocation where, contact_where, mount_where;
  // filled by the checks of the whole file
  int contact_index = -1;
  int first_coordinate = 0;  ///< the coordinates moving the frames from the mount to the foot are
  int n_coordinates = 0;     ///< first_coordinate .. first_coordinate + n_coordinates - 1
  double mount_angle = 0.0;  ///< the mount's turn about z, rad, at the default parameters
};

/// A parameter's value replaced at generation time, without editing the
/// model file (tripodyn-gen --set name=value, tripodyn_add_model(... SET)).
struct ParameterOverride {
  std::string name;
  std::string value;  ///< an expression, read like the file's `value:`
};
/// The functions a model file may ask for in `functions:` (default: all), in
/// the order they are emitted. The contact ones are emitted for every contact
/// (contact_<name>_jacobian, ...) with a dispatcher by index (contact_jacobian).
inline constexpr std::array<std::string_view, 14> kGeneratedFunctions{
    "mass_matrix",      "coriolis_matrix",  "coriolis_vector", "gravity",
    "nonlinear_effects", "inverse_dynamics", "inverse_dynamics_derivatives", "gravity_derivative",
    "kinetic_energy",   "potential_energy", "contact_position", "contact_jacobian", "contact_jdot_qd",
    "frame_transforms"};

struct ModelSpec {
  std::string file;  ///< as given on the command line
  std::string name;
  SourceLocation name_where;  ///< of the value of `model:`
  std::string description;
  std::vector<Parameter> parameters;
  std::vector<DerivedParameter> derived;
  std::vector<Coordinate> coordinates;
  std::vector<GiNaC::symbol> q;  ///< one symbol per coordinate, same order
  std::array<GiNaC::ex, 3> gravity;
  std::vector<Frame> frames;
  std::vector<Body> bodies;
  std::vector<Contact> contacts;
  /// Feet always on the ground that are not contacts of the model (a root
  /// foot pinned at the world origin, as tripod12's foot A).
  std::vector<std::string> pinned_contacts;
  /// The legs the analyses address by index (the model file's `legs`, in its order).
  std::vector<Leg> legs;
  /// Indices of the coordinates no actuator drives, ascending (the model file's `passive`).
  std::vector<int> passive;
  /// A reference posture (the model file's `posture`, at the default parameters; 0 where not given), one per coordinate.
  std::vector<double> posture;
  /// The overrides applied to this model, in the order of the file's
  /// parameters (the generated header records them).
  std::vector<ParameterOverride> overrides;

  /// The functions to emit (the model file's `functions`, names of
  /// kGeneratedFunctions); empty: all of them.
  std::vector<std::string> functions;

  /// True if `function` (a name of kGeneratedFunctions) is to be emitted.
  bool wants(std::string_view function) const;
  /// Values of every parameter symbol at its default (runtime ones too).
  GiNaC::exmap default_values() const;
};

}  // namespace tripodyn::gen
