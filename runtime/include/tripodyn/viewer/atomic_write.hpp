#pragma once
/// @file viewer/atomic_write.hpp
/// A file written whole or not at all: the text goes to a temporary beside
/// the target (mkstemp), is synced, and is renamed onto the target, so that
/// a reader never sees half a page and a failure leaves the old file. The
/// target may not be a folder, a symbolic link or a device (the rename would
/// replace the link instead of writing where it points).

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "tripodyn/viewer/page.hpp"

namespace tripodyn::viewer {

/// The file cannot be written (no such folder, not a regular file, a full disk).
struct WriteError : ViewerError {
  using ViewerError::ViewerError;
};

inline void write_file_atomically(const std::string& path, std::string_view text) {
  const auto fail = [&](const std::string& why) { throw WriteError(path + ": " + why); };
  if (path.empty()) throw WriteError("viewer: empty file name");
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if (base.empty()) fail("names a folder, expected a file name");
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) fail("folder '" + dir + "' does not exist");
  if (::lstat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail("is a folder, expected a file name");
    if (S_ISLNK(st.st_mode)) fail("is a symbolic link; give the path of the file itself");
    if (!S_ISREG(st.st_mode)) fail("exists and is not a regular file (a device, pipe or socket)");
  }
  std::string tmp = path.substr(0, slash == std::string::npos ? 0 : slash + 1) + "." + base + ".tmp.XXXXXX";
  std::vector<char> name(tmp.begin(), tmp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) fail("cannot create a file in folder '" + dir + "': " + std::strerror(errno));
  tmp.assign(name.data());
  const mode_t mask = ::umask(0);  // reading the umask sets it: put it back
  ::umask(mask);
  ::fchmod(fd, 0644 & ~mask);
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      fail("cannot write " + tmp + ": " + why);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  const int sync_errno = errno;
  if (::close(fd) != 0 || !synced) {
    const std::string why = std::strerror(synced ? errno : sync_errno);
    ::unlink(tmp.c_str());
    fail("cannot write " + tmp + ": " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail("cannot rename " + tmp + " onto it: " + why);
  }
}

}  // namespace tripodyn::viewer
