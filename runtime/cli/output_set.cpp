// OutputSet (output_set.hpp): a staging folder, then one rename per file.

#include "output_set.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "cli_common.hpp"

namespace tripodyn::cli {

OutputSet::OutputSet(std::string dir) : dir_(std::move(dir)) {
  std::string templ = dir_ + "/.tripodyn-set-XXXXXX";
  if (::mkdtemp(templ.data()) == nullptr)
    throw std::runtime_error(fmt::format("cannot make a staging folder in '{}': {}", dir_, std::strerror(errno)));
  staging_ = templ;
  register_temporary(staging_.c_str());  // removed (when empty) on a signal
}

OutputSet::~OutputSet() {
  for (const auto& name : names_) {
    const std::string path = staging_ + "/" + name;
    forget_temporary(path.c_str());
    ::unlink(path.c_str());
  }
  forget_temporary(staging_.c_str());
  ::rmdir(staging_.c_str());
}

std::string OutputSet::staged(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos)
    throw std::logic_error(fmt::format("OutputSet: '{}' is not a file name", name));
  names_.push_back(name);
  const std::string path = staging_ + "/" + name;
  register_temporary(path.c_str());  // removed on a signal
  return path;
}

void OutputSet::commit() {
  if (committed_) return;
  for (const auto& name : names_) {  // every file first: a missing one moves nothing
    struct stat st {};
    const std::string path = staging_ + "/" + name;
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      throw std::runtime_error(fmt::format("'{}' was not written; nothing of the set was moved", name));
  }
  for (const auto& name : names_) {
    const std::string from = staging_ + "/" + name, to = dir_ + "/" + name;
    if (std::rename(from.c_str(), to.c_str()) != 0)
      throw std::runtime_error(fmt::format("cannot move '{}' onto '{}': {}", from, to, std::strerror(errno)));
    forget_temporary(from.c_str());
  }
  committed_ = true;
}

}  // namespace tripodyn::cli
