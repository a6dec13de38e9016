#pragma once
// tripodyn-gen --from-urdf / --to-urdf: the URDF conversions of the command line.
#include <string>
#include <vector>

#include "tripodyn/gen/model_spec.hpp"
#include "tripodyn/gen/urdf_import.hpp"

namespace tripodyn::gen {

/// --from-urdf robot.urdf -o model.yaml [--floating-base] [--strict]. Returns the exit status.
int from_urdf_command(const std::string& urdf, const std::string& out_file, const UrdfImportOptions& options);

/// --to-urdf model.yaml -o robot.urdf [--set ...]. Returns the exit status.
int to_urdf_command(const std::string& model, const std::vector<ParameterOverride>& overrides, const std::string& out_file);

}  // namespace tripodyn::gen
