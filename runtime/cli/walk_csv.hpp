#pragma once
/// @file walk_csv.hpp
/// The two tables of `tripodyn walk` (command_walk.cpp), model-independent:
///
///  * the walk: one row per output time, `t, step, mode, <q>, qd_<q>, qdd_<q>,
///    tau_<q>, F_<foot>_x, F_<foot>_y, F_<foot>_z` — everything the
///    constrained equations of motion D q̈ + C q̇ + g = τ + J_Sᵀ λ,
///    J_S q̈ + J̇_S q̇ = 0 need, so that they can be checked from the file
///    alone. `mode` names the stance feet joined by '+' (e.g.
///    foot_A+foot_B); a free foot's force is 0 (the ground does not touch
///    it). The force columns are those `tripodyn view` draws.
///  * the events: one row per event, `step, t, kind, foot, before, after,
///    kinetic_before, kinetic_after, table_3_8_row, <q>, qd_before_<q>,
///    qd_after_<q>, Lambda_<foot>_x, .._y, .._z` (the impulse, N s): the
///    state an impact happened at, so that `tripodyn impact` can be run at it.
///
/// Numbers are written in the shortest form that reads back to the same
/// double, so a check from the file sees the program's own values.

#include <string>
#include <string_view>
#include <vector>

namespace tripodyn::cli {

/// The names the headers are made of.
struct WalkColumns {
  std::vector<std::string> coordinates;  ///< nq names
  std::vector<std::string> contacts;     ///< contact names
};

/// One output sample (pointers to nq numbers, forces 3 per contact).
struct WalkRow {
  double t = 0.0;
  int step = 0;
  std::string_view mode;  ///< stance feet joined by '+', "" for none
  const double *q = nullptr, *qd = nullptr, *qdd = nullptr, *tau = nullptr, *force = nullptr;
};

/// One event (pointers to nq numbers, impulses 3 per contact).
struct WalkEventRow {
  int step = 0;
  double t = 0.0;
  std::string_view kind, foot, before, after;
  double kinetic_before = 0.0, kinetic_after = 0.0;
  int table_3_8_row = 0;
  const double *q = nullptr, *qd_before = nullptr, *qd_after = nullptr, *impulse = nullptr;
};

std::string walk_header(const WalkColumns& c);
/// Appends the row and its newline to `line`.
void append_walk_row(std::string& line, const WalkColumns& c, const WalkRow& r);

std::string walk_events_header(const WalkColumns& c);
void append_walk_event_row(std::string& line, const WalkColumns& c, const WalkEventRow& r);

/// The feet of a mode (contact indices) joined by '+'.
std::string mode_name(const WalkColumns& c, const std::vector<int>& feet);

}  // namespace tripodyn::cli
