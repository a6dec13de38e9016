// tripodyn-gen: model files -> generated C++ dynamics.
//
//   tripodyn-gen models/leg3.yaml -o generated/      derive and write leg3.hpp, leg3.cpp (and
//                                                    tripodyn_sincos.hpp, the folder's sincos kernel)
//   tripodyn-gen --check generated/ models/*.yaml   exit 1 with a unified diff if stale
//   tripodyn-gen --set d2=0.45 models/leg3.yaml -o out/   override a parameter's value (repeatable)
//   tripodyn-gen --print-name models/leg3.yaml       print the model name (the generated files' stem)
//   tripodyn-gen --from-urdf robot.urdf -o robot.yaml [--floating-base] [--strict] [--functions f,g]   URDF -> model file
//   tripodyn-gen --to-urdf models/leg3.yaml -o leg3.urdf                  model file -> URDF
//
// Exit codes, in every mode: 0 ok, 1 stale (--check), 2 bad input or usage
// (an output path refused before anything is done too), 3 an output that
// could not be written (I/O) or an internal error.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>

#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/emit_cpp.hpp"
#include "tripodyn/gen/model_parser.hpp"
#include "tripodyn/gen/output_checks.hpp"
#include "tripodyn/gen/sincos_kernel.hpp"
#include "tripodyn/gen/text_files.hpp"
#include "urdf_commands.hpp"

namespace fs = std::filesystem;
using namespace tripodyn::gen;

namespace {

/// --check: whether `dir`/`name` holds `text`; prints the unified diff (or
/// that it is missing) when not.
bool matches_committed(const std::string& dir, const std::string& name, const std::string& text, const std::string& from) {
  const fs::path committed = fs::path(dir) / name;
  const auto current = read_file(committed.string());
  if (!current) {
    std::cout << "tripodyn-gen: " << committed.string() << " is missing (regenerate with -o " << dir << ")\n";
    return false;
  }
  if (*current == text) return true;
  std::cout << unified_diff(*current, text, committed.string() + " (committed)",
                            committed.string() + " (regenerated from " + from + ")");
  return false;
}

/// --kernel-only: tripodyn_sincos.hpp written into (or compared with) a folder, from no model.
int kernel_only_command(const std::string& out_dir, const std::string& check_dir) {
  if (!check_dir.empty()) return matches_committed(check_dir, kSincosKernelHeader, sincos_kernel_header(), "the generator") ? 0 : 1;
  if (const std::string why = output_folder_problem(out_dir); !why.empty()) {
    std::cerr << "tripodyn-gen: -o " << comment_safe(out_dir) << ": " << why << "\n";
    return 2;
  }
  const std::string path = (fs::path(out_dir) / kSincosKernelHeader).string();
  try {
    if (const std::string why = output_file_problem(path); !why.empty()) {
      std::cerr << "tripodyn-gen: cannot write " << comment_safe(path) << ": " << why << "\n";
      return 2;
    }
    fs::create_directories(out_dir);
    write_files_atomically({{path, sincos_kernel_header()}});
  } catch (const std::exception& e) {
    std::cerr << "tripodyn-gen: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tripodyn-gen: derive the Euler-Lagrange dynamics of a model file with GiNaC and emit flat C++"};
  std::vector<std::string> models;
  std::string out_dir, check_dir;
  bool quiet = false, print_name = false;
  std::vector<std::string> sets;
  std::string expect_name, from_urdf;
  bool to_urdf = false, floating_base = false;
  app.add_option("models", models, "model files (YAML, docs/model-format.md)")->check(CLI::ExistingFile);
  auto* out_opt = app.add_option("-o,--output", out_dir, "folder to write <model>.hpp and <model>.cpp into");
  auto* check_opt = app.add_option("--check", check_dir, "compare with the files in this folder instead of writing; "
                                                         "exit 1 with a unified diff when they differ");
  out_opt->excludes(check_opt);
  app.add_flag("-q,--quiet", quiet, "no progress output");
  bool no_lanes = false, no_kernel = false, kernel_only = false;
  app.add_flag("--no-kernel", no_kernel,
               "leave out tripodyn_sincos.hpp, the sincos kernel that the models of a folder include "
               "(for a build that writes it by a rule of its own, with --kernel-only)");
  app.add_flag("--kernel-only", kernel_only, "write (or --check) tripodyn_sincos.hpp alone, from no model file");
  std::string templated_dir;
  app.add_option("--templated", templated_dir,
                 "also write <model>_templated.hpp into this folder: every function as a template over its number type "
                 "(complex-step derivatives, several states a call; for tests and benchmarks)")
      ->excludes(check_opt);
  app.add_flag("--no-lanes", no_lanes,
               "emit repeated legs leg by leg in plain double, not in the lanes of one vector (docs/legs-as-lanes.md)");
  app.add_option("--set", sets, "NAME=VALUE: use VALUE (an expression) for the parameter NAME instead of the file's value; "
                                "repeatable; recorded in the generated header")
      ->allow_extra_args(false);
  auto* print_opt = app.add_flag("--print-name", print_name, "print each model's name, one a line, and write nothing");
  print_opt->excludes(out_opt)->excludes(check_opt);
  app.add_option("--expect-name", expect_name,
                 "fail unless every model is called this (a build that names the files before generating them)");
  app.add_option("--from-urdf", from_urdf, "convert this URDF file into a model file (-o FILE)")->check(CLI::ExistingFile);
  app.add_flag("--to-urdf", to_urdf, "convert the model file into URDF (-o FILE), parameters at their defaults");
  app.add_flag("--floating-base", floating_base, "--from-urdf: give the root link a 6-DOF floating placement");
  bool strict = false;
  std::vector<std::string> functions;
  app.add_option("--functions", functions, "--from-urdf: the functions: list of the model file (comma-separated; default: all)")
      ->delimiter(',');
  app.add_flag("--strict", strict, "--from-urdf: refuse a link whose inertia no rigid body has (default: one warning per link)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // --set NAME=VALUE; the parser checks the name and the value (docs/model-format.md)
  std::vector<ParameterOverride> overrides;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) {
      std::cerr << "tripodyn-gen: --set '" << comment_safe(s) << "': expected NAME=VALUE\n";
      return 2;
    }
    overrides.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  if (!from_urdf.empty() || to_urdf || floating_base || strict || !functions.empty()) {
    const bool from = !from_urdf.empty();
    const bool usage =
        from ? to_urdf || !models.empty() || !overrides.empty() : !to_urdf || floating_base || strict || !functions.empty() || models.size() != 1;
    if (usage || out_dir.empty() || !check_dir.empty() || print_name || !expect_name.empty()) {
      std::cerr << "tripodyn-gen: give --from-urdf ROBOT.urdf [--floating-base] [--strict] [--functions F,G] -o MODEL.yaml, "
                   "or --to-urdf MODEL.yaml [--set NAME=VALUE...] -o ROBOT.urdf\n";
      return 2;
    }
    UrdfImportOptions options;
    options.floating_base = floating_base;
    options.strict = strict;
    options.functions = functions;
    return to_urdf ? to_urdf_command(models.front(), overrides, out_dir) : from_urdf_command(from_urdf, out_dir, options);
  }
  if (kernel_only) {  // the folder's sincos kernel, from no model
    if (!models.empty() || no_kernel || print_name || !overrides.empty() || (out_dir.empty() == check_dir.empty())) {
      std::cerr << "tripodyn-gen: give --kernel-only -o DIR or --kernel-only --check DIR, without model files\n";
      return 2;
    }
    return kernel_only_command(out_dir, check_dir);
  }
  if (models.empty()) {
    std::cerr << "tripodyn-gen: give one or more model files (--help)\n";
    return 2;
  }
  if (out_dir.empty() && check_dir.empty() && !print_name) {
    std::cerr << "tripodyn-gen: give -o DIR (write) or --check DIR (compare)\n";
    return 2;
  }
  // All or nothing: every output path is checked before anything is derived,
  // every file is generated into memory, and the files are renamed into
  // place only when all of them have been written.
  if (!out_dir.empty()) {
    if (const std::string why = output_folder_problem(out_dir); !why.empty()) {
      std::cerr << "tripodyn-gen: -o " << comment_safe(out_dir) << ": " << why << "\n";
      return 2;
    }
  }
  for (const auto& path : models) {
    // the file name goes into a comment of the generated code
    const std::string shown = fs::path(path).filename().string();
    if (comment_safe(shown) != shown) {
      std::cerr << comment_safe(path) << ": error: the file name holds a control character or ends in a backslash\n";
      return 2;
    }
  }

  // Parse every model first: a mistake in any file means nothing is written.
  std::vector<ModelSpec> specs;
  bool bad = false;
  std::map<std::string, std::size_t> first_with_name;  // model name -> index in models
  for (std::size_t i = 0; i < models.size(); ++i) {
    ParseResult r = parse_model_file(models[i], "", overrides);
    for (const auto& d : r.diagnostics) std::cerr << d.format() << "\n";
    if (!r.model) {
      bad = true;
      continue;
    }
    const auto [first, inserted] = first_with_name.emplace(r.model->name, i);
    if (!inserted) {
      std::cerr << Diagnostic{models[i], r.model->name_where.line, r.model->name_where.column,
                              "model '" + r.model->name + "' is also the model of " + models[first->second] +
                                  " (both would write " + r.model->name + ".hpp and " + r.model->name + ".cpp)"}
                       .format()
                << "\n";
      bad = true;
    }
    if (!expect_name.empty() && r.model->name != expect_name) {
      std::cerr << Diagnostic{models[i], r.model->name_where.line, r.model->name_where.column,
                              "the model is called '" + r.model->name + "', not '" + comment_safe(expect_name) +
                                  "' (the name the build expects; give tripodyn_add_model() NAME " + r.model->name + ")"}
                       .format()
                << "\n";
      bad = true;
    }
    specs.push_back(std::move(*r.model));
  }
  for (std::size_t i = 0; !bad && i < specs.size(); ++i)  // specs[i] is models[i] when nothing failed
    if (!expect_name.empty() && specs[i].name != expect_name) {
      std::cerr << models[i] << ": error: the model is called '" << specs[i].name << "', not '" << expect_name
                << "' (give tripodyn_add_model() NAME " << specs[i].name << ")\n";
      bad = true;
    }
  if (bad) return 2;
  if (print_name) {
    for (const auto& spec : specs) std::cout << spec.name << "\n";
    return 0;
  }
  std::vector<std::pair<std::string, std::string>> outputs;  // path -> text, in the order written
  if (!out_dir.empty()) {
    std::vector<std::string> names;
    for (const auto& spec : specs)
      for (const std::string ext : {".hpp", ".cpp"}) names.push_back(spec.name + ext);
    if (!no_kernel) names.push_back(kSincosKernelHeader);
    std::vector<std::string> paths;
    for (const auto& name : names) paths.push_back((fs::path(out_dir) / name).string());
    if (!templated_dir.empty()) {
      if (const std::string why = output_folder_problem(templated_dir); !why.empty()) {
        std::cerr << "tripodyn-gen: --templated " << comment_safe(templated_dir) << ": " << why << "\n";
        return 2;
      }
      for (const auto& spec : specs) paths.push_back((fs::path(templated_dir) / (spec.name + "_templated.hpp")).string());
    }
    for (const auto& path : paths) {
      if (const std::string why = output_file_problem(path); !why.empty()) {
        std::cerr << "tripodyn-gen: cannot write " << comment_safe(path) << ": " << why << "\n";
        return 2;
      }
    }
  }

  int status = 0;
  try {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const auto& spec = specs[i];
      const auto t0 = std::chrono::steady_clock::now();
      auto progress = [&](const std::string& stage, double s) {
        if (!quiet) std::cerr << fmt::format("tripodyn-gen: {}: {:<48} {:7.3f} s\n", spec.name, stage, s);
      };
      const DerivedModel model = derive(spec, progress, DeriveOptions{.legs_in_lanes = !no_lanes});
      if (const std::string why = non_finite_output(model); !why.empty()) {
        std::cerr << models[i] << ": error: the dynamics of model '" << spec.name
                  << "' are not finite in double precision at the default parameters (the values are too large or too small): "
                  << why << "\n";
        return 2;
      }
      const EmittedModel emitted = emit_cpp(model, fs::path(models[i]).filename().string(), progress, !templated_dir.empty());
      const auto t2 = std::chrono::steady_clock::now();
      if (!quiet) {
        std::string flops;  // of the two functions a user looks at first, if the model has them
        for (const char* f : {"inverse_dynamics", "mass_matrix"})
          if (const auto c = emitted.counts.find(f); c != emitted.counts.end()) flops += fmt::format("; {} {} flops", f, c->second.flops());
        std::cerr << fmt::format("tripodyn-gen: {}: total {:.3f} s{}\n", spec.name,
                                 std::chrono::duration<double>(t2 - t0).count(), flops);
      }
      const std::vector<std::pair<std::string, const std::string*>> files = {{emitted.header_name, &emitted.header},
                                                                              {emitted.source_name, &emitted.source}};
      if (!templated_dir.empty()) outputs.emplace_back((fs::path(templated_dir) / emitted.templated_name).string(), emitted.templated);
      for (const auto& [name, text] : files) {
        if (const auto at = non_finite_number(*text)) {
          const std::size_t line_start = text->rfind('\n', *at) + 1;  // npos + 1 == 0
          const std::size_t line_end = text->find('\n', *at);
          std::cerr << models[i] << ": error: the dynamics of model '" << spec.name
                    << "' hold a number that is not finite in double precision (the values are too large or too small), in "
                    << name << ": " << text->substr(line_start, std::min<std::size_t>(line_end - line_start, 160)) << "\n";
          return 2;
        }
        if (!check_dir.empty()) {
          if (!matches_committed(check_dir, name, *text, models[i])) status = 1;
        } else {
          outputs.emplace_back((fs::path(out_dir) / name).string(), *text);
        }
      }
    }
    // the sincos kernel that the folder's models include, once
    if (!no_kernel && !check_dir.empty() && !matches_committed(check_dir, kSincosKernelHeader, sincos_kernel_header(), "the generator"))
      status = 1;
    if (!no_kernel && !out_dir.empty()) outputs.emplace_back((fs::path(out_dir) / kSincosKernelHeader).string(), sincos_kernel_header());
    if (!out_dir.empty()) {
      try {
        fs::create_directories(out_dir);
        if (!templated_dir.empty()) fs::create_directories(templated_dir);
        write_files_atomically(outputs);
      } catch (const std::exception& e) {  // an I/O failure (a full disk), as in the URDF modes
        std::cerr << "tripodyn-gen: " << e.what() << "\n";
        return 3;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "tripodyn-gen: internal error: " << e.what() << "\n";
    return 3;
  }
  if (status != 0) std::cerr << "tripodyn-gen: generated code is stale; regenerate with -o " << check_dir << "\n";
  return status;
}
