// tripodyn-gen's URDF modes: convert, check the result, write it atomically.
// Exit status 0 ok, 2 bad input, 3 internal error (as the rest of tripodyn-gen).

#include "urdf_commands.hpp"

#include <iostream>

#include "tripodyn/gen/model_parser.hpp"
#include "tripodyn/gen/text_files.hpp"
#include "tripodyn/gen/urdf_export.hpp"
#include "tripodyn/gen/urdf_import.hpp"

namespace tripodyn::gen {

namespace {
/// False (with the reason on stderr) if `path` cannot be written as the output file.
bool writable(const std::string& path) {
  const std::string why = output_file_problem(path);
  if (why.empty()) return true;
  std::cerr << "tripodyn-gen: cannot write " << comment_safe(path) << ": " << why << "\n";
  return false;
}
}  // namespace

int from_urdf_command(const std::string& urdf, const std::string& out_file, const UrdfImportOptions& options) {
  if (!writable(out_file)) return 2;
  // The importer reads the model file it writes back with the model reader
  // and gives that reader's messages at their places in the URDF.
  const UrdfImportResult imported = import_urdf_file(urdf, options);
  for (const auto& d : imported.warnings) std::cerr << d.format() << "\n";
  for (const auto& d : imported.diagnostics) std::cerr << d.format() << "\n";
  if (!imported.yaml) return 2;
  try {
    write_file_atomically(out_file, *imported.yaml);
  } catch (const std::exception& e) {
    std::cerr << "tripodyn-gen: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

int to_urdf_command(const std::string& model, const std::vector<ParameterOverride>& overrides, const std::string& out_file) {
  if (!writable(out_file)) return 2;
  const ParseResult parsed = parse_model_file(model, "", overrides);
  for (const auto& d : parsed.diagnostics) std::cerr << d.format() << "\n";
  if (!parsed.model) return 2;
  try {
    const UrdfExportResult exported = export_urdf(*parsed.model);
    for (const auto& d : exported.diagnostics) std::cerr << d.format() << "\n";
    if (!exported.urdf) return 2;
    write_file_atomically(out_file, *exported.urdf);
  } catch (const std::exception& e) {
    std::cerr << "tripodyn-gen: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

}  // namespace tripodyn::gen
