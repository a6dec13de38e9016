#pragma once
/// @file motion_csv.hpp
/// A trajectory CSV of the CLI read back for the viewer: the time column and
/// the model's coordinates, by name (simulate writes t,<q names>,qd_..,energy;
/// a phase-portrait trajectory t, the passive coordinate and the others on the
/// constraint). Coordinates the
/// file lacks stay at the model's posture (the model file's `posture`).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model_registry.hpp"

namespace tripodyn::cli {

struct Motion {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q;     ///< one per row, nq each
  std::vector<std::string> missing;   ///< coordinates not in the file (held at the posture)
  /// The ground's force on each contact, world axes, 3 a contact a row, from columns
  /// F_<contact>_x/_y/_z (a missing column or an empty cell 0); empty if the file has none.
  std::vector<std::vector<double>> forces;
};

/// Throws UsageError "file:line: what is wrong" for a missing or unreadable
/// file, no `t` column, no coordinate column, a cell that is not a finite
/// number, times that go backwards, or no rows. With a `trajectory` column
/// (phase-portrait), the rows of trajectory `trajectory` only, sorted by time
/// (the file has its forward run, then its backward one).
Motion read_motion_csv(const std::string& path, const Model& model, const Eigen::VectorXd& posture, int trajectory = 0);

/// Keeps every k-th row (and the last), the smallest k that leaves at most
/// `max_rows`, so that a long fine-stepped run still makes a page of a few MB.
void thin_motion(Motion& motion, std::size_t max_rows);

}  // namespace tripodyn::cli
