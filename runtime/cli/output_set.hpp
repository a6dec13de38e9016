#pragma once
/// @file output_set.hpp
/// Files that belong together (a command's CSV and the PNGs drawn from it)
/// written as one set: each into a hidden folder of its own next to the
/// targets, moved onto its target only once every file of the set is
/// complete. A failure before that (gnuplot missing or failing, a full disk,
/// a number that is not finite) leaves the targets as they were and removes
/// the folder; so does SIGINT, SIGTERM, SIGHUP or SIGPIPE. The moves are
/// rename()s within one folder, which fail only if that folder goes away or
/// the disk fails.

#include <string>
#include <vector>

namespace tripodyn::cli {

class OutputSet {
 public:
  /// A hidden staging folder in `dir` (which must exist); throws
  /// std::runtime_error if it cannot be made.
  explicit OutputSet(std::string dir);
  ~OutputSet();  ///< removes the staging folder and what is still in it
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Where to write the file that is to become `dir`/`name` (`name` holds no '/').
  std::string staged(const std::string& name);
  /// Moves every staged file onto its target, in the order staged; throws
  /// std::runtime_error if a file was not written or a move fails.
  void commit();

 private:
  std::string dir_, staging_;
  std::vector<std::string> names_;
  bool committed_ = false;
};

}  // namespace tripodyn::cli
