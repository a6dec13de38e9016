#pragma once
/// @file viewer/page.hpp
/// The self-contained HTML page that animates a model along a motion, the
/// one `tripodyn view` writes: three.js and its OrbitControls inlined
/// (Debian's libjs-three, MIT licence), the frame poses and foot positions
/// of every row as JSON, and the player (viewer/player_script.hpp). A Scene
/// is what the page draws, already computed; viewer/model_page.hpp makes one
/// from a generated model and a trajectory. Nothing here knows a model type.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tripodyn/viewer/json_text.hpp"
#include "tripodyn/viewer/player_script.hpp"

namespace tripodyn::viewer {

/// A page that cannot be made (a bad motion, a pose that is not finite).
struct ViewerError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// three.js is not where the page is made from (install libjs-three, or set TRIPODYN_THREE_JS_DIR).
struct ThreeJsMissing : ViewerError {
  using ViewerError::ViewerError;
};

/// Everything the page draws, per row already computed.
struct Scene {
  std::string model;
  std::vector<std::string> frames;          ///< the model file's frames
  std::vector<int> parents;                 ///< each frame's parent (index into frames, -1 the world)
  std::vector<std::string> contacts;
  std::vector<int> contact_frames;          ///< the frame each contact is fixed in (-1 the world)
  std::vector<std::string> pinned;          ///< feet always on the ground that are not contacts (drawn at the origin)
  double thickness = 0.0;                   ///< link thickness; 0: the page picks 2 % of the scene's size
  std::vector<std::string> held_at_posture; ///< coordinates the motion did not give (listed in the page)
  std::vector<double> t;
  std::vector<std::vector<double>> T;       ///< per row: 12 a frame (3 x 4 column-major: rotation columns, origin)
  std::vector<std::vector<double>> P;       ///< per row: 3 a contact, world position
  std::vector<std::vector<double>> F;       ///< per row: 3 a contact, the ground's force (world axes); empty: none
};

/// The folder of three.min.js and examples/js/controls/OrbitControls.js: `dir` if not empty, else the
/// environment's TRIPODYN_THREE_JS_DIR, else TRIPODYN_THREE_JS_DIR as compiled in, else Debian's folder.
inline std::string three_js_dir(const std::string& dir = {}) {
  if (!dir.empty()) return dir;
  if (const char* env = std::getenv("TRIPODYN_THREE_JS_DIR"); env && *env) return env;
#ifdef TRIPODYN_THREE_JS_DIR
  return TRIPODYN_THREE_JS_DIR;
#else
  return "/usr/share/javascript/three";
#endif
}

/// The rows a page of at most `max_rows` keeps of `rows`: every k-th (the smallest k that fits) and the last.
inline std::vector<std::size_t> thinned_rows(std::size_t rows, std::size_t max_rows) {
  std::vector<std::size_t> kept;
  if (max_rows < 2 || rows <= max_rows) {
    for (std::size_t r = 0; r < rows; ++r) kept.push_back(r);
    return kept;
  }
  const std::size_t k = (rows - 1 + max_rows - 2) / (max_rows - 1);  // rows 0, k, 2k, .. and the last
  for (std::size_t r = 0; r < rows; r += k) kept.push_back(r);
  if ((rows - 1) % k != 0) kept.push_back(rows - 1);
  return kept;
}

namespace detail {

inline std::string read_three_js(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ThreeJsMissing("cannot read " + path +
                         " (three.js: install Debian's libjs-three, or set TRIPODYN_THREE_JS_DIR to a folder with "
                         "three.min.js and examples/js/controls/OrbitControls.js)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "</script" inside inlined text would end the script element early.
inline std::string script_safe(std::string s) {
  for (std::size_t i = 0; (i = s.find("</script", i)) != std::string::npos; i += 2) s.replace(i, 2, "<\\/");
  return s;
}

inline std::string html_escaped(const std::string& s) {
  std::string e;
  for (char c : s) e += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return e;
}

/// The largest force of the scene (0 if it has none).
inline double largest_force(const Scene& s) {
  double largest = 0.0;
  for (const auto& row : s.F)
    for (std::size_t k = 0; k + 2 < row.size(); k += 3)
      largest = std::max(largest, std::sqrt(row[k] * row[k] + row[k + 1] * row[k + 1] + row[k + 2] * row[k + 2]));
  return largest;
}

}  // namespace detail

/// window.TRIPODYN_MOTION: the scene as one JSON object (the player's input).
inline std::string motion_json(const Scene& s) {
  std::string j = "{";
  json::key(j, "model"), json::string(j, s.model);
  json::key(j, "frames"), json::array(j, s.frames);
  json::key(j, "parents"), json::array(j, s.parents);
  json::key(j, "contacts"), json::array(j, s.contacts);
  json::key(j, "contact_frames"), json::array(j, s.contact_frames);
  json::key(j, "pinned"), json::array(j, s.pinned);
  json::key(j, "thickness"), json::number(j, s.thickness);
  json::key(j, "held_at_posture"), json::array(j, s.held_at_posture);
  json::key(j, "t"), json::array(j, s.t);
  if (const double largest = detail::largest_force(s); largest > 0) {
    json::key(j, "F"), json::rows(j, s.F);
    json::key(j, "F_max"), json::number(j, largest);
  }
  json::key(j, "T"), json::rows(j, s.T);
  json::key(j, "P"), json::rows(j, s.P);
  return j + "}";
}

/// Throws ViewerError unless every row has its time, frame poses and foot positions, the times do not go back,
/// and every number is finite (naming the row).
inline void check_scene(const Scene& s) {
  const std::size_t rows = s.t.size();
  if (rows == 0) throw ViewerError("viewer: the motion has no rows");
  if (s.parents.size() != s.frames.size() || s.contact_frames.size() != s.contacts.size())
    throw ViewerError("viewer: the scene's frames or contacts are inconsistent");
  if (s.T.size() != rows || s.P.size() != rows || (!s.F.empty() && s.F.size() != rows))
    throw ViewerError("viewer: the scene has not one pose a row");
  for (std::size_t r = 0; r < rows; ++r) {
    const auto where = [&] { return " at row " + std::to_string(r + 1) + " (t = " + std::to_string(s.t[r]) + ")"; };
    if (!std::isfinite(s.t[r])) throw ViewerError("viewer: the time of row " + std::to_string(r + 1) + " is not finite");
    if (r > 0 && s.t[r] < s.t[r - 1]) throw ViewerError("viewer: the times go back" + where());
    if (s.T[r].size() != 12 * s.frames.size() || s.P[r].size() != 3 * s.contacts.size() ||
        (!s.F.empty() && s.F[r].size() != 3 * s.contacts.size()))
      throw ViewerError("viewer: a pose of the wrong size" + where());
    for (double v : s.T[r])
      if (!std::isfinite(v)) throw ViewerError("viewer: a frame pose is not finite" + where());
    for (double v : s.P[r])
      if (!std::isfinite(v)) throw ViewerError("viewer: a foot position is not finite" + where());
    if (!s.F.empty())
      for (double v : s.F[r])
        if (!std::isfinite(v)) throw ViewerError("viewer: a foot force is not finite" + where());
  }
}

/// The page: `title` in its title bar (HTML-escaped here); three.js from three_js_dir(three_dir).
/// Throws ThreeJsMissing without three.js, ViewerError for a scene check_scene refuses.
inline std::string page_html(const Scene& scene, const std::string& title, const std::string& three_dir = {}) {
  check_scene(scene);
  const std::string dir = three_js_dir(three_dir);
  const std::string three = detail::read_three_js(dir + "/three.min.js");
  const std::string orbit = detail::read_three_js(dir + "/examples/js/controls/OrbitControls.js");
  const std::string data = motion_json(scene);
  const std::string escaped = detail::html_escaped(title);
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
          "     inlined from " + detail::html_escaped(dir) + " so that the page needs nothing from the network -->\n";
  page += "<script>\n" + detail::script_safe(three) + "\n</script>\n<script>\n" + detail::script_safe(orbit) + "\n</script>\n";
  page += "<script>\nwindow.TRIPODYN_MOTION = " + detail::script_safe(data) + ";\n</script>\n";
  page += "<script>\n" + detail::script_safe(player_script) + "\n</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace tripodyn::viewer
