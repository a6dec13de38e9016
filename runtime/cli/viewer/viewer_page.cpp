// The viewer page: poses computed here, in C++, per CSV row; the player is viewer_page.js.

#include "viewer/viewer_page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_common.hpp"

namespace tripodyn::cli {

namespace {

const char* const player_js =
#include "viewer_page_js.inc"
    ;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw UsageError(fmt::format("cannot read {} (three.js: install Debian's libjs-three, or set TRIPODYN_THREE_JS_DIR "
                                 "to a folder with three.min.js and examples/js/controls/OrbitControls.js)",
                                 path));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "</script" inside inlined text would end the script element early.
std::string script_safe(std::string s) {
  for (std::size_t i = 0; (i = s.find("</script", i)) != std::string::npos; i += 2) s.replace(i, 2, "<\\/");
  return s;
}

// A link's thickness: the model's parameter `t` (link thickness in the bundled models), else 0 (the page picks one).
double link_thickness(const Model& model, const ParameterValues& params) {
  const auto& ps = model.parameters();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps[i].name == "t") return !ps[i].baked && i < params.size() ? params[i] : ps[i].value;
  return 0.0;
}

nlohmann::ordered_json motion_json(const Model& model, const ParameterValues& params, const Motion& motion) {
  nlohmann::ordered_json j;
  j["model"] = std::string(model.name());
  j["frames"] = model.frame_names();
  j["parents"] = model.frame_parents();
  j["contacts"] = model.contact_names();
  j["contact_frames"] = model.contact_frames();
  j["pinned"] = model.pinned_contacts();
  j["thickness"] = link_thickness(model, params);
  j["held_at_posture"] = motion.missing;
  j["t"] = motion.t;
  auto T = nlohmann::ordered_json::array(), P = nlohmann::ordered_json::array();
  std::vector<double> frames, contacts;
  for (std::size_t r = 0; r < motion.t.size(); ++r) {
    model.poses(params, motion.q[r], frames, contacts);
    for (double v : frames)
      if (!std::isfinite(v)) throw RuntimeFailure(fmt::format("a frame pose at row {} (t = {}) is not finite", r + 1, motion.t[r]));
    for (double v : contacts)
      if (!std::isfinite(v)) throw RuntimeFailure(fmt::format("a foot position at row {} (t = {}) is not finite", r + 1, motion.t[r]));
    T.push_back(frames);
    P.push_back(contacts);
  }
  if (!motion.forces.empty()) {
    double largest = 0.0;
    for (const auto& row : motion.forces)
      for (std::size_t k = 0; k + 2 < row.size(); k += 3) largest = std::max(largest, std::hypot(row[k], row[k + 1], row[k + 2]));
    if (largest > 0) {
      j["F"] = motion.forces;
      j["F_max"] = largest;
    }
  }
  j["T"] = std::move(T);
  j["P"] = std::move(P);
  return j;
}

}  // namespace

std::string three_js_dir() {
  if (const char* env = std::getenv("TRIPODYN_THREE_JS_DIR"); env && *env) return env;
  return TRIPODYN_THREE_JS_DIR;
}

std::string viewer_page(const Model& model, const ParameterValues& params, const Motion& motion,
                        const std::string& source_name) {
  const std::string dir = three_js_dir();
  const std::string three = read_text(dir + "/three.min.js");
  const std::string orbit = read_text(dir + "/examples/js/controls/OrbitControls.js");
  const std::string data = motion_json(model, params, motion).dump();
  std::string title = fmt::format("tripodyn view: {} along {}", model.name(), source_name);
  std::string escaped;
  for (char c : title) escaped += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  std::string page;
  page.reserve(three.size() + orbit.size() + data.size() + 16384);
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escaped + "</title>\n";
  page +=
      "<style>html,body{margin:0;height:100%;font:14px sans-serif}#view{position:absolute;top:0;bottom:48px;left:0;"
      "right:0}#bar{position:absolute;bottom:0;left:0;right:0;height:48px;display:flex;gap:12px;align-items:center;"
      "padding:0 12px;background:#e6e6e0}#time{flex:1}#selftest{display:none}</style>\n</head>\n<body>\n";
  page += "<div id=\"view\"></div>\n<div id=\"bar\"><button id=\"play\">Play</button><input id=\"time\" type=\"range\">"
          "<span id=\"clock\"></span><label>speed <select id=\"speed\"><option>0.1</option><option>0.25</option>"
          "<option>0.5</option><option selected>1</option><option>2</option><option>4</option></select></label>"
          "<span>" + escaped + "</span></div>\n<pre id=\"selftest\"></pre>\n";
  page += "<!-- three.js r111 and its OrbitControls (examples/js), MIT licence, Copyright 2010-2019 three.js authors;\n"
          "     inlined from " + dir + " so that the page needs nothing from the network -->\n";
  page += "<script>\n" + script_safe(three) + "\n</script>\n<script>\n" + script_safe(orbit) + "\n</script>\n";
  page += "<script>\nwindow.TRIPODYN_MOTION = " + script_safe(data) + ";\n</script>\n";
  page += "<script>\n" + script_safe(player_js) + "\n</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace tripodyn::cli
