// tripodyn reproduce --out DIR [--only ID,..] [--list] [--json]
//
// Regenerates the thesis figures the analysis layer reproduces (every
// entry of the figure registry, runtime/cli/figures/), each as CSV + PNG in
// DIR, and a viewer page (HTML) of each motion a figure computes (docs/viewer.md),
// with one progress line per figure and its key numbers. DIR is
// created if missing (its parent must exist). DIR/results.json collects the
// numbers of every figure; with --json it is also the last line of stdout.
// With --only, results.json keeps the entries of the other figures from an
// earlier run in DIR and replaces those of the figures made (an --only id
// given twice is made once).
// Exit codes: 0 all figures made, 2 bad input (nothing written), 3 at
// least one figure failed (the others are still written; stderr says why).

#include <fmt/format.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "figures/figure_registry.hpp"
#include "model_registry.hpp"
#include "viewer/motion_csv.hpp"
#include "viewer/viewer_page.hpp"
#include "tripodyn/viewer/page.hpp"

namespace tripodyn::cli {

namespace {

class ReproduceCommand final : public Command {
 public:
  explicit ReproduceCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("reproduce", "Regenerate every reproduced thesis figure (CSV + PNG) in one folder");
    app_->footer(
        "One progress line per figure. DIR/results.json holds every figure's numbers (docs/results.md\n"
        "shows them beside the thesis); --only updates its figures' entries and keeps the others.\n"
        "Exit 3 if a figure failed; the others are still written.");
    app_->add_option("--out", out_, "Output folder (created if missing)")->type_name("DIR");
    app_->add_option("--only", only_, "Only these figures, comma-separated thesis numbers (e.g. 4.9,3.12)")
        ->type_name("ID,..");
    app_->add_flag("--list", list_, "List the registered figures and exit");
    app_->add_flag("--json", json_, "Print the numbers of every figure as JSON (last line of stdout)");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const auto all = figures::registered_figures();
    if (list_) {
      for (const auto* f : all) std::cout << fmt::format("Fig. {:<6} {}\n", f->id, f->caption);
      return exit_ok;
    }
    if (out_.empty()) throw UsageError("--out DIR is required (or --list)");
    std::vector<const figures::Figure*> chosen;
    if (only_.empty()) {
      chosen = all;
    } else {
      for (const auto& id : parse_names(only_, "--only")) {
        const figures::Figure* found = nullptr;
        for (const auto* f : all)
          if (f->id == id) found = f;
        if (!found) {
          std::vector<std::string> ids;
          for (const auto* f : all) ids.push_back(f->id);
          throw UsageError(fmt::format("--only: no figure '{}' (registered: {})", id, join(ids)));
        }
        if (std::find(chosen.begin(), chosen.end(), found) == chosen.end()) chosen.push_back(found);  // once each
      }
    }
    while (out_.size() > 1 && out_.back() == '/') out_.pop_back();
    if (options_only()) return exit_ok;
    make_folder(out_);

    figures::FigureContext ctx{out_};
    // --only updates the entries of its figures in an existing results.json and keeps the others
    nlohmann::ordered_json results = only_.empty() ? nlohmann::ordered_json::object() : earlier_results(all);
    int failed = 0;
    const auto t_all = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      const auto* f = chosen[i];
      std::cout << fmt::format("[{}/{}] Fig. {} {} ... ", i + 1, chosen.size(), f->id, f->caption) << std::flush;
      const auto t0 = std::chrono::steady_clock::now();
      try {
        figures::FigureOutput o = f->make(ctx);
        for (const auto& [model, csv] : o.motions) {
          try {
            o.files.push_back(write_viewer_page(model, csv));
          } catch (const UsageError& e) {  // three.js not installed: the figure stands without its page
            std::cerr << fmt::format("tripodyn reproduce: no viewer page for {}: {}\n", csv, e.what());
          }
        }
        for (const auto& page : o.pages) {
          try {
            AtomicFile file(page.html);
            file.write(viewer::page_html(page.scene(), page.title));
            file.commit();
            o.files.push_back(page.html);
          } catch (const viewer::ThreeJsMissing& e) {
            std::cerr << fmt::format("tripodyn reproduce: no viewer page {}: {}\n", page.html, e.what());
          }
        }
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cout << fmt::format("done in {:.2f} s: {}\n", sec, o.summary);
        nlohmann::ordered_json j;
        j["caption"] = f->caption;
        j["files"] = o.files;
        j["summary"] = o.summary;
        j["numbers"] = o.numbers;
        results[f->id] = std::move(j);
      } catch (const std::exception& e) {
        std::cout << "FAILED\n" << std::flush;
        std::cerr << fmt::format("tripodyn reproduce: Fig. {} failed: {}\n", f->id, e.what());
        results[f->id] = {{"caption", f->caption}, {"error", e.what()}};
        ++failed;
      }
    }
    {
      nlohmann::ordered_json ordered = nlohmann::ordered_json::object();  // thesis order, whatever ran when
      for (const auto* f : all)
        if (results.contains(f->id)) ordered[f->id] = results[f->id];
      AtomicFile j(out_ + "/results.json");
      j.write(ordered.dump(2) + "\n");
      j.commit();
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
    std::cout << fmt::format("{} of {} figures in {} ({:.1f} s); numbers in {}/results.json\n",
                             chosen.size() - static_cast<std::size_t>(failed), chosen.size(), out_, total, out_);
    if (json_) std::cout << results.dump() << "\n";
    return failed ? exit_runtime : exit_ok;
  }

 private:
  /// The viewer page of a figure's motion beside its CSV (<stem>.html), as `tripodyn view --max-rows 500` writes it.
  static std::string write_viewer_page(const std::string& model_name, const std::string& csv) {
    const Model& m = find_model(model_name);
    const ParameterValues p = m.default_parameters();
    const std::string html = csv.substr(0, csv.rfind('.')) + ".html";
    Motion motion = read_motion_csv(csv, m, m.posture());
    thin_motion(motion, figures::page_rows);
    const std::string page = viewer_page(m, p, motion, csv.substr(csv.rfind('/') + 1));
    AtomicFile file(html);
    file.write(page);
    file.commit();
    return html;
  }

  /// The figures of DIR/results.json from an earlier run (none if there is no such file); a file that is not
  /// such a JSON object is bad input (it is not replaced).
  nlohmann::ordered_json earlier_results(const std::vector<const figures::Figure*>& all) const {
    const std::string path = out_ + "/results.json";
    std::ifstream in(path);
    if (!in) return nlohmann::ordered_json::object();
    std::ostringstream text;
    text << in.rdbuf();
    const auto j = nlohmann::ordered_json::parse(text.str(), nullptr, false);
    if (!j.is_object())
      throw UsageError(fmt::format("--only: {} exists and is not a results file of tripodyn reproduce (not replaced); "
                                   "remove it or give another --out",
                                   path));
    nlohmann::ordered_json kept = nlohmann::ordered_json::object();
    for (const auto* f : all)
      if (j.contains(f->id)) kept[f->id] = j[f->id];
    return kept;
  }

  static void make_folder(const std::string& dir) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) throw UsageError(fmt::format("--out: '{}' exists and is not a folder", dir));
      return;
    }
    if (::mkdir(dir.c_str(), 0777) != 0)
      throw UsageError(fmt::format("--out: cannot create folder '{}': {}", dir, std::strerror(errno)));
  }

  CLI::App* app_ = nullptr;
  std::string out_, only_;
  bool list_ = false, json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_reproduce_command(CLI::App& parent) { return std::make_unique<ReproduceCommand>(parent); }

}  // namespace tripodyn::cli
