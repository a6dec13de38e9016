// tripodyn-gen: model files -> generated C++ dynamics.
//
//   tripodyn-gen models/leg3.yaml -o generated/      derive and write leg3.hpp, leg3.cpp (and the folder's
//                                                    headers tripodyn_sincos.hpp, tripodyn_factorization_support.hpp)
//   tripodyn-gen --check generated/ models/*.yaml   exit 1 with a unified diff if stale
//   tripodyn-gen --set d2=0.45 models/leg3.yaml -o out/   override a parameter's value (repeatable)
//   tripodyn-gen --print-name models/leg3.yaml       print the model name (the generated files' stem)
//   tripodyn-gen --split-above 2000 robot.yaml -o out/   functions over 2000 statements in parts (default 5000)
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
#include <optional>

#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/emit_cpp.hpp"
#include "tripodyn/gen/model_parser.hpp"
#include "tripodyn/gen/output_checks.hpp"
#include "tripodyn/gen/support_headers.hpp"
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

/// --check of the folder's headers: whether `dir` holds them (else their diffs).
bool support_headers_match(const std::string& dir) {
  bool all = true;
  for (const auto& header : support_headers())
    if (!matches_committed(dir, header.name, header.text, "the generator")) all = false;
  return all;
}

/// --kernel-only: the folder's headers (support_headers.hpp) written into (or compared with) a folder, from no model.
int kernel_only_command(const std::string& out_dir, const std::string& check_dir) {
  if (!check_dir.empty()) return support_headers_match(check_dir) ? 0 : 1;
  if (const std::string why = output_folder_problem(out_dir); !why.empty()) {
    std::cerr << "tripodyn-gen: -o " << comment_safe(out_dir) << ": " << why << "\n";
    return 2;
  }
  std::vector<std::pair<std::string, std::string>> files;
  try {
    for (const auto& header : support_headers()) {
      const std::string path = (fs::path(out_dir) / header.name).string();
      if (const std::string why = output_file_problem(path); !why.empty()) {
        std::cerr << "tripodyn-gen: cannot write " << comment_safe(path) << ": " << why << "\n";
        return 2;
      }
      files.emplace_back(path, header.text);
    }
    fs::create_directories(out_dir);
    write_files_atomically(files);
  } catch (const std::exception& e) {
    std::cerr << "tripodyn-gen: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

/// The command line, as parsed.
struct Options {
  std::vector<std::string> models;
  std::string out_dir, check_dir, templated_dir;
  bool quiet = false, print_name = false;
  std::vector<std::string> sets;
  std::string expect_name, from_urdf;
  bool to_urdf = false, floating_base = false, strict = false;
  bool no_lanes = false, no_kernel = false, kernel_only = false;
  std::vector<std::string> functions;
  SplitLimits split;
};

void declare_options(CLI::App& app, Options& o) {
  app.add_option("models", o.models, "model files (YAML, docs/model-format.md)")->check(CLI::ExistingFile);
  auto* out_opt = app.add_option("-o,--output", o.out_dir, "folder to write <model>.hpp and <model>.cpp into");
  auto* check_opt = app.add_option("--check", o.check_dir, "compare with the files in this folder instead of writing; "
                                                           "exit 1 with a unified diff when they differ");
  out_opt->excludes(check_opt);
  app.add_flag("-q,--quiet", o.quiet, "no progress output");
  app.add_flag("--no-kernel", o.no_kernel,
               "leave out the folder's headers that its models include, tripodyn_sincos.hpp and "
               "tripodyn_factorization_support.hpp (for a build that writes them by a rule of its own, with --kernel-only)");
  app.add_flag("--kernel-only", o.kernel_only,
               "write (or --check) the folder's headers tripodyn_sincos.hpp and tripodyn_factorization_support.hpp "
               "alone, from no model file");
  app.add_option("--templated", o.templated_dir,
                 "also write <model>_templated.hpp into this folder: every function as a template over its number type "
                 "(complex-step derivatives, several states a call; for tests and benchmarks)")
      ->excludes(check_opt);
  app.add_flag("--no-lanes", o.no_lanes,
               "emit repeated legs leg by leg in plain double, not in the lanes of one vector (docs/legs-as-lanes.md)");
  app.add_option("--split-above", o.split.split_above,
                 "write a function of more than this many statements as a chain of parts of a tenth of it, "
                 "which g++ compiles in much less time and memory (docs/build-time.md)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  app.add_option("--set", o.sets, "NAME=VALUE: use VALUE (an expression) for the parameter NAME instead of the file's value; "
                                  "repeatable; recorded in the generated header")
      ->allow_extra_args(false);
  auto* print_opt = app.add_flag("--print-name", o.print_name, "print each model's name, one a line, and write nothing");
  print_opt->excludes(out_opt)->excludes(check_opt);
  app.add_option("--expect-name", o.expect_name,
                 "fail unless every model is called this (a build that names the files before generating them)");
  app.add_option("--from-urdf", o.from_urdf, "convert this URDF file into a model file (-o FILE)")->check(CLI::ExistingFile);
  app.add_flag("--to-urdf", o.to_urdf, "convert the model file into URDF (-o FILE), parameters at their defaults");
  app.add_flag("--floating-base", o.floating_base, "--from-urdf: give the root link a 6-DOF floating placement");
  app.add_option("--functions", o.functions, "--from-urdf: the functions: list of the model file (comma-separated; default: all)")
      ->delimiter(',');
  app.add_flag("--strict", o.strict, "--from-urdf: refuse a link whose inertia no rigid body has (default: one warning per link)");
}

/// --set NAME=VALUE; the parser checks the name and the value
/// (docs/model-format.md). Nullopt, after a message, for one not of that form.
std::optional<std::vector<ParameterOverride>> parameter_overrides(const std::vector<std::string>& sets) {
  std::vector<ParameterOverride> overrides;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) {
      std::cerr << "tripodyn-gen: --set '" << comment_safe(s) << "': expected NAME=VALUE\n";
      return std::nullopt;
    }
    overrides.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  return overrides;
}

bool is_urdf_mode(const Options& o) {
  return !o.from_urdf.empty() || o.to_urdf || o.floating_base || o.strict || !o.functions.empty();
}

/// --from-urdf and --to-urdf: their usage checked, then the conversion.
int urdf_command(const Options& o, const std::vector<ParameterOverride>& overrides) {
  const bool from = !o.from_urdf.empty();
  const bool usage = from ? o.to_urdf || !o.models.empty() || !overrides.empty()
                          : !o.to_urdf || o.floating_base || o.strict || !o.functions.empty() || o.models.size() != 1;
  if (usage || o.out_dir.empty() || !o.check_dir.empty() || o.print_name || !o.expect_name.empty()) {
    std::cerr << "tripodyn-gen: give --from-urdf ROBOT.urdf [--floating-base] [--strict] [--functions F,G] -o MODEL.yaml, "
                 "or --to-urdf MODEL.yaml [--set NAME=VALUE...] -o ROBOT.urdf\n";
    return 2;
  }
  UrdfImportOptions options;
  options.floating_base = o.floating_base;
  options.strict = o.strict;
  options.functions = o.functions;
  return o.to_urdf ? to_urdf_command(o.models.front(), overrides, o.out_dir) : from_urdf_command(o.from_urdf, o.out_dir, options);
}

/// The model modes' usage, the output folder and the model files' names,
/// checked before anything is read: whether all is fine (else a message).
bool model_mode_usable(const Options& o) {
  if (o.models.empty()) {
    std::cerr << "tripodyn-gen: give one or more model files (--help)\n";
    return false;
  }
  if (o.out_dir.empty() && o.check_dir.empty() && !o.print_name) {
    std::cerr << "tripodyn-gen: give -o DIR (write) or --check DIR (compare)\n";
    return false;
  }
  // All or nothing: every output path is checked before anything is derived,
  // every file is generated into memory, and the files are renamed into
  // place only when all of them have been written.
  if (!o.out_dir.empty()) {
    if (const std::string why = output_folder_problem(o.out_dir); !why.empty()) {
      std::cerr << "tripodyn-gen: -o " << comment_safe(o.out_dir) << ": " << why << "\n";
      return false;
    }
  }
  for (const auto& path : o.models) {
    // the file name goes into a comment of the generated code
    const std::string shown = fs::path(path).filename().string();
    if (comment_safe(shown) != shown) {
      std::cerr << comment_safe(path) << ": error: the file name holds a control character or ends in a backslash\n";
      return false;
    }
  }
  return true;
}

/// Whether models[i]'s model, which parsed, may be written: its name is no
/// earlier file's and is the one expected (else a diagnostic).
bool model_name_usable(const Options& o, std::size_t i, const ModelSpec& model,
                       std::map<std::string, std::size_t>& first_with_name) {
  bool usable = true;
  const auto [first, inserted] = first_with_name.emplace(model.name, i);
  if (!inserted) {
    std::cerr << Diagnostic{o.models[i], model.name_where.line, model.name_where.column,
                            "model '" + model.name + "' is also the model of " + o.models[first->second] +
                                " (both would write " + model.name + ".hpp and " + model.name + ".cpp)"}
                     .format()
              << "\n";
    usable = false;
  }
  if (!o.expect_name.empty() && model.name != o.expect_name) {
    std::cerr << Diagnostic{o.models[i], model.name_where.line, model.name_where.column,
                            "the model is called '" + model.name + "', not '" + comment_safe(o.expect_name) +
                                "' (the name the build expects; give tripodyn_add_model() NAME " + model.name + ")"}
                     .format()
              << "\n";
    usable = false;
  }
  return usable;
}

/// Every model parsed first: a mistake in any file means nothing is
/// written. Whether all parsed and may be written (their specs in `specs`).
bool parse_models(const Options& o, const std::vector<ParameterOverride>& overrides, std::vector<ModelSpec>& specs) {
  bool bad = false;
  std::map<std::string, std::size_t> first_with_name;  // model name -> index in models
  for (std::size_t i = 0; i < o.models.size(); ++i) {
    ParseResult r = parse_model_file(o.models[i], "", overrides);
    for (const auto& d : r.diagnostics) std::cerr << d.format() << "\n";
    if (!r.model) {
      bad = true;
      continue;
    }
    if (!model_name_usable(o, i, *r.model, first_with_name)) bad = true;
    specs.push_back(std::move(*r.model));
  }
  for (std::size_t i = 0; !bad && i < specs.size(); ++i)  // specs[i] is models[i] when nothing failed
    if (!o.expect_name.empty() && specs[i].name != o.expect_name) {
      std::cerr << o.models[i] << ": error: the model is called '" << specs[i].name << "', not '" << o.expect_name
                << "' (give tripodyn_add_model() NAME " << specs[i].name << ")\n";
      bad = true;
    }
  return !bad;
}

/// -o: every file that will be written, checked before anything is derived.
bool output_paths_usable(const Options& o, const std::vector<ModelSpec>& specs) {
  if (o.out_dir.empty()) return true;
  std::vector<std::string> names;
  for (const auto& spec : specs)
    for (const std::string ext : {".hpp", ".cpp"}) names.push_back(spec.name + ext);
  if (!o.no_kernel)
    for (const auto& header : support_headers()) names.push_back(header.name);
  std::vector<std::string> paths;
  for (const auto& name : names) paths.push_back((fs::path(o.out_dir) / name).string());
  if (!o.templated_dir.empty()) {
    if (const std::string why = output_folder_problem(o.templated_dir); !why.empty()) {
      std::cerr << "tripodyn-gen: --templated " << comment_safe(o.templated_dir) << ": " << why << "\n";
      return false;
    }
    for (const auto& spec : specs) paths.push_back((fs::path(o.templated_dir) / (spec.name + "_templated.hpp")).string());
  }
  for (const auto& path : paths) {
    if (const std::string why = output_file_problem(path); !why.empty()) {
      std::cerr << "tripodyn-gen: cannot write " << comment_safe(path) << ": " << why << "\n";
      return false;
    }
  }
  return true;
}

using Outputs = std::vector<std::pair<std::string, std::string>>;  // path -> text, in the order written

/// Whether an emitted file holds only finite numbers (else a message naming the line).
bool numbers_finite(const std::string& model_file, const std::string& model, const std::string& name, const std::string& text) {
  const auto at = non_finite_number(text);
  if (!at) return true;
  const std::size_t line_start = text.rfind('\n', *at) + 1;  // npos + 1 == 0
  const std::size_t line_end = text.find('\n', *at);
  std::cerr << model_file << ": error: the dynamics of model '" << model
            << "' hold a number that is not finite in double precision (the values are too large or too small), in " << name
            << ": " << text.substr(line_start, std::min<std::size_t>(line_end - line_start, 160)) << "\n";
  return false;
}

/// Derives and emits models[i]: its files compared (--check) or added to
/// `outputs`. 0 done, 1 stale, 2 a model whose numbers are not finite.
int generate_model(const Options& o, std::size_t i, const ModelSpec& spec, Outputs& outputs) {
  const auto t0 = std::chrono::steady_clock::now();
  auto progress = [&](const std::string& stage, double s) {
    if (!o.quiet) std::cerr << fmt::format("tripodyn-gen: {}: {:<48} {:7.3f} s\n", spec.name, stage, s);
  };
  const DerivedModel model = derive(spec, progress, DeriveOptions{.legs_in_lanes = !o.no_lanes});
  if (const std::string why = non_finite_output(model); !why.empty()) {
    std::cerr << o.models[i] << ": error: the dynamics of model '" << spec.name
              << "' are not finite in double precision at the default parameters (the values are too large or too small): "
              << why << "\n";
    return 2;
  }
  const EmittedModel emitted = emit_cpp(model, fs::path(o.models[i]).filename().string(), progress, !o.templated_dir.empty(), o.split);
  const auto t2 = std::chrono::steady_clock::now();
  if (!o.quiet) {
    std::string flops;  // of the two functions a user looks at first, if the model has them
    for (const char* f : {"inverse_dynamics", "mass_matrix"})
      if (const auto c = emitted.counts.find(f); c != emitted.counts.end()) flops += fmt::format("; {} {} flops", f, c->second.flops());
    std::cerr << fmt::format("tripodyn-gen: {}: total {:.3f} s{}\n", spec.name, std::chrono::duration<double>(t2 - t0).count(), flops);
  }
  const std::vector<std::pair<std::string, const std::string*>> files = {{emitted.header_name, &emitted.header},
                                                                          {emitted.source_name, &emitted.source}};
  if (!o.templated_dir.empty()) outputs.emplace_back((fs::path(o.templated_dir) / emitted.templated_name).string(), emitted.templated);
  int status = 0;
  for (const auto& [name, text] : files) {
    if (!numbers_finite(o.models[i], spec.name, name, *text)) return 2;
    if (!o.check_dir.empty()) {
      if (!matches_committed(o.check_dir, name, *text, o.models[i])) status = 1;
    } else {
      outputs.emplace_back((fs::path(o.out_dir) / name).string(), *text);
    }
  }
  return status;
}

/// Every model derived and emitted, then all files written at once (-o) or
/// compared (--check). The exit code.
int generate_all(const Options& o, const std::vector<ModelSpec>& specs) {
  Outputs outputs;
  int status = 0;
  try {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const int model_status = generate_model(o, i, specs[i], outputs);
      if (model_status == 2) return 2;
      if (model_status != 0) status = model_status;
    }
    // the headers that the folder's models include, once
    if (!o.no_kernel && !o.check_dir.empty() && !support_headers_match(o.check_dir)) status = 1;
    if (!o.no_kernel && !o.out_dir.empty())
      for (const auto& header : support_headers()) outputs.emplace_back((fs::path(o.out_dir) / header.name).string(), header.text);
    if (!o.out_dir.empty()) {
      try {
        fs::create_directories(o.out_dir);
        if (!o.templated_dir.empty()) fs::create_directories(o.templated_dir);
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
  if (status != 0) std::cerr << "tripodyn-gen: generated code is stale; regenerate with -o " << o.check_dir << "\n";
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tripodyn-gen: derive the Euler-Lagrange dynamics of a model file with GiNaC and emit flat C++"};
  Options o;
  declare_options(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  const auto overrides = parameter_overrides(o.sets);
  if (!overrides) return 2;
  if (is_urdf_mode(o)) return urdf_command(o, *overrides);
  if (o.kernel_only) {  // the folder's headers, from no model
    if (!o.models.empty() || o.no_kernel || o.print_name || !overrides->empty() || (o.out_dir.empty() == o.check_dir.empty())) {
      std::cerr << "tripodyn-gen: give --kernel-only -o DIR or --kernel-only --check DIR, without model files\n";
      return 2;
    }
    return kernel_only_command(o.out_dir, o.check_dir);
  }
  if (!model_mode_usable(o)) return 2;
  std::vector<ModelSpec> specs;
  if (!parse_models(o, *overrides, specs)) return 2;
  if (o.print_name) {
    for (const auto& spec : specs) std::cout << spec.name << "\n";
    return 0;
  }
  if (!output_paths_usable(o, specs)) return 2;
  return generate_all(o, specs);
}
