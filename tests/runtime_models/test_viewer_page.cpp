// tripodyn/viewer/: the page of a generated model along a trajectory, as a
// user of the installed package writes it. The motion read back out of the
// page is checked against leg3's closed-form forward kinematics (thesis eq.
// 3.4 shifted by the platform radius, docs/thesis-errata.md); bad motions
// and bad targets throw and leave nothing; the rows kept and the numbers'
// round trip are checked against their definitions.

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "arm2_free.hpp"
#include "leg3.hpp"
#include "tripodyn/viewer/model_page.hpp"

namespace test_viewer_page {

namespace {

using leg3 = tripodyn::models::leg3;
using tripodyn::Vector;

std::string scratch() {
  static const std::string dir = [] {
    char t[] = "/tmp/tripodyn_viewer_page_XXXXXX";
    REQUIRE(::mkdtemp(t) != nullptr);
    return std::string(t);
  }();
  return dir;
}

bool exists(const std::string& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0;
}

std::string read_file(const std::string& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json motion_of(const std::string& page) {
  const std::string html = read_file(page), mark = "window.TRIPODYN_MOTION = ";
  const auto begin = html.find(mark), end = html.find(";\n</script>", begin);
  REQUIRE(begin != std::string::npos);
  REQUIRE(end != std::string::npos);
  return nlohmann::json::parse(html.substr(begin + mark.size(), end - begin - mark.size()));
}

std::array<double, 3> leg3_foot(const Vector<leg3>& q) {
  const double r = 0.12, d1 = 0.1, d2 = 0.4, d3 = 0.4;  // models/leg3.yaml
  const double rho = d1 + d2 * std::cos(q[1]) + d3 * std::cos(q[1] + q[2]);
  return {r + rho * std::cos(q[0]), rho * std::sin(q[0]), -(d2 * std::sin(q[1]) + d3 * std::sin(q[1] + q[2]))};
}

struct Motion {
  std::vector<double> t;
  std::vector<Vector<leg3>> q;
};

Motion swing(int rows) {
  Motion m;
  for (int i = 0; i < rows; ++i) {
    const double t = 0.01 * i;
    m.t.push_back(t);
    m.q.push_back(Vector<leg3>(0.3 * std::sin(3 * t), -0.4 + t, 0.9 - 0.5 * t));
  }
  return m;
}

bool three_js_installed() { return exists(tripodyn::viewer::three_js_dir() + "/three.min.js"); }

}  // namespace

TEST_CASE("viewer page: the feet where leg3's forward kinematics put them", "[viewer]") {
  if (!three_js_installed()) {
    WARN("three.js not installed (apt-get install libjs-three): skipped");
    return;
  }
  const Motion m = swing(40);
  const std::string page = scratch() + "/leg3.html";
  tripodyn::viewer::write_page<leg3>(page, leg3::Params{}, m.t, m.q);
  const auto j = motion_of(page);
  CHECK(j["model"] == "leg3");
  CHECK(j["thickness"] == 0.02);  // models/leg3.yaml's t
  REQUIRE(j["t"].size() == 40);
  for (std::size_t r = 0; r < 40; ++r) {
    CHECK(j["t"][r].get<double>() == m.t[r]);  // shortest round-trip numbers: the same doubles
    const auto foot = leg3_foot(m.q[r]);
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(std::abs(j["P"][r][i].get<double>() - foot[i]) < 1e-12);
      CHECK(std::abs(j["T"][r][12 * 3 + 9 + i].get<double>() - foot[i]) < 1e-12);  // the shank frame's origin
    }
  }
  tripodyn::viewer::PageOptions thin;
  thin.max_rows = 7;
  thin.title = "a <b>title</b> & more";
  tripodyn::viewer::write_page<leg3>(page, leg3::Params{}, m.t, m.q, thin);
  CHECK(motion_of(page)["t"].size() == 7);  // 39 gaps into at most 6: k = 7, rows 0, 7, .., 35 and 39
  CHECK(read_file(page).find("<title>a &lt;b&gt;title&lt;/b&gt; &amp; more</title>") != std::string::npos);
}

TEST_CASE("viewer page: a model without contacts", "[viewer]") {
  if (!three_js_installed()) return;
  using A = tripodyn::models::arm2_free;
  const std::string page = scratch() + "/arm2_free.html";
  tripodyn::viewer::write_page<A>(page, A::Params{}, {0.0, 1.0}, {Vector<A>::Zero(), Vector<A>::Ones()});
  const auto j = motion_of(page);
  CHECK(j["contacts"].empty());
  CHECK(j["P"] == nlohmann::json::array({nlohmann::json::array(), nlohmann::json::array()}));
}

TEST_CASE("viewer page: a bad motion or target throws and writes nothing", "[viewer]") {
  using tripodyn::viewer::ViewerError;
  using tripodyn::viewer::WriteError;
  const std::string page = scratch() + "/bad.html";
  Motion m = swing(5);
  const auto refused = [&](const Motion& x, const std::vector<std::vector<double>>& forces = {}) {
    CHECK_THROWS_AS(tripodyn::viewer::write_page<leg3>(page, leg3::Params{}, x.t, x.q, {}, forces), ViewerError);
    CHECK_FALSE(exists(page));
  };
  Motion fewer = m;
  fewer.q.pop_back();
  refused(fewer);
  refused(Motion{});
  Motion back = m;
  back.t[3] = 0.0;
  refused(back);
  Motion nan = m;
  nan.q[2][1] = std::numeric_limits<double>::quiet_NaN();
  refused(nan);
  refused(m, {{0, 0, 1}});                                 // forces for one row of five
  refused(m, std::vector<std::vector<double>>(5, {0, 0}));  // 2 values, leg3 has one contact: 3
  if (!three_js_installed()) return;
  CHECK_THROWS_AS(tripodyn::viewer::write_page<leg3>(scratch() + "/no/such/folder.html", leg3::Params{}, m.t, m.q),
                  WriteError);
  const std::string elsewhere = scratch() + "/elsewhere.html";
  REQUIRE(::symlink(elsewhere.c_str(), page.c_str()) == 0);  // a link would be replaced, not written through
  CHECK_THROWS_AS(tripodyn::viewer::write_page<leg3>(page, leg3::Params{}, m.t, m.q), WriteError);
  CHECK_FALSE(exists(elsewhere));
  ::unlink(page.c_str());
  ::setenv("TRIPODYN_THREE_JS_DIR", scratch().c_str(), 1);  // a folder without three.js
  CHECK_THROWS_AS(tripodyn::viewer::write_page<leg3>(page, leg3::Params{}, m.t, m.q), tripodyn::viewer::ThreeJsMissing);
  ::unsetenv("TRIPODYN_THREE_JS_DIR");
  CHECK_FALSE(exists(page));
}

TEST_CASE("viewer page: the rows kept and the numbers' round trip", "[viewer]") {
  using tripodyn::viewer::thinned_rows;
  CHECK(thinned_rows(5, 10) == std::vector<std::size_t>{0, 1, 2, 3, 4});
  CHECK(thinned_rows(11, 3) == std::vector<std::size_t>{0, 5, 10});
  CHECK(thinned_rows(12, 3) == std::vector<std::size_t>{0, 6, 11});  // k = ceil(11 / 2)
  for (std::size_t rows : {2u, 3u, 100u, 1001u, 10001u})
    for (std::size_t max : {2u, 3u, 10u, 500u}) {
      const auto kept = thinned_rows(rows, max);
      CHECK(kept.size() <= max);
      CHECK(kept.front() == 0);
      CHECK(kept.back() == rows - 1);
    }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double x = u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20);
    std::string s;
    tripodyn::viewer::json::number(s, x);
    CHECK(std::strtod(s.c_str(), nullptr) == x);
    CHECK(s.size() <= 24);
  }
  std::string s;
  tripodyn::viewer::json::string(s, "a\"b\\c\n\x01");
  CHECK(s == "\"a\\\"b\\\\c\\u000a\\u0001\"");
  CHECK(nlohmann::json::parse(s) == "a\"b\\c\n\x01");
}

}  // namespace test_viewer_page
