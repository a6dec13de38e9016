#pragma once
/// @file atomic_file.hpp
/// A file written whole or not at all: the text goes to a temporary beside
/// the target (mkstemp, `.<name>.tmp.XXXXXX`, with the permissions of a new
/// file, 0644 less the umask), and commit() flushes it, syncs it and renames
/// it onto the target, so that a reader never sees half a file and a failure
/// leaves the old one. Without commit() (an error, an exception) the
/// temporary is removed. The target may not be a folder, a symbolic link or
/// a device: the rename would replace the link instead of writing where it
/// points. The CLI's outputs and the viewer's pages are written by it.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tripodyn {

/// The target cannot be a file written atomically (the caller's mistake),
/// e.g. "'out' is a folder, expected a file name", "folder 'no/such' does not exist".
struct AtomicFileTargetError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writing, syncing or renaming failed (a full disk, an I/O error), e.g.
/// "cannot write .out.csv.tmp.Ab12Cd: No space left on device".
struct AtomicFileWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The permissions of a new output file: 0644 less the umask (mkstemp makes 0600).
inline mode_t new_file_mode() {
  const mode_t mask = ::umask(0);  // reading the umask sets it: put it back
  ::umask(mask);
  return 0644 & ~mask;
}

class AtomicFile {
 public:
  /// Checks the target and creates the temporary; throws AtomicFileTargetError.
  explicit AtomicFile(std::string path) : path_(std::move(path)) {
    const auto refuse = [](const std::string& why) { throw AtomicFileTargetError(why); };
    if (path_.empty()) refuse("empty file name");
    const auto slash = path_.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path_.substr(0, slash));
    const std::string base = slash == std::string::npos ? path_ : path_.substr(slash + 1);
    if (base.empty()) refuse("'" + path_ + "' names a folder, expected a file name");
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) refuse("folder '" + dir + "' does not exist");
    if (::lstat(path_.c_str(), &st) == 0) {
      if (S_ISDIR(st.st_mode)) refuse("'" + path_ + "' is a folder, expected a file name");
      if (S_ISLNK(st.st_mode)) refuse("'" + path_ + "' is a symbolic link; give the path of the file itself");
      if (!S_ISREG(st.st_mode)) refuse("'" + path_ + "' exists and is not a regular file (a device, pipe or socket)");
    }
    tmp_ = path_.substr(0, slash == std::string::npos ? 0 : slash + 1) + "." + base + ".tmp.XXXXXX";
    std::vector<char> name(tmp_.begin(), tmp_.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) refuse("cannot create a file in folder '" + dir + "': " + std::strerror(errno));
    tmp_.assign(name.data());
    ::fchmod(fd, new_file_mode());
    f_ = ::fdopen(fd, "w");
    if (!f_) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp_.c_str());
      throw AtomicFileWriteError("cannot open " + tmp_ + ": " + why);
    }
  }
  ~AtomicFile() { discard(); }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() const noexcept { return f_; }
  void write(std::string_view s) {
    if (std::fwrite(s.data(), 1, s.size(), f_) != s.size()) fail("cannot write");
  }
  /// Bytes written so far.
  long tell() const { return std::ftell(f_); }
  /// Flushes the stream to the temporary (see temp_path()).
  void flush() {
    if (std::fflush(f_) != 0) fail("cannot write");
  }
  /// Drops everything after byte `offset`.
  void truncate(long offset) {
    if (std::fflush(f_) != 0 || ::ftruncate(::fileno(f_), offset) != 0 || std::fseek(f_, offset, SEEK_SET) != 0)
      fail("cannot truncate");
  }
  /// Flushes, syncs and renames onto the target; throws AtomicFileWriteError.
  void commit() {
    if (std::fflush(f_) != 0 || ::fsync(::fileno(f_)) != 0) fail("cannot write");
    const int rc = std::fclose(f_);
    f_ = nullptr;
    if (rc != 0) fail("cannot write");
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("cannot rename", true);
    committed_ = true;
  }
  /// Closes and removes the temporary unless committed (the destructor does it).
  void discard() noexcept {
    if (f_) std::fclose(f_);
    f_ = nullptr;
    if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
    committed_ = true;  // once
  }
  const std::string& path() const noexcept { return path_; }
  const std::string& temp_path() const noexcept { return tmp_; }

 private:
  /// "cannot write .<name>.tmp.XXXXXX: <why>" (errno read first: building the message may change it).
  [[noreturn]] void fail(const char* action, bool onto_target = false) const {
    const int error = errno;
    throw AtomicFileWriteError(std::string(action) + " " + tmp_ + (onto_target ? " to " + path_ : std::string()) + ": " +
                               std::strerror(error));
  }

  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  bool committed_ = false;
};

}  // namespace tripodyn
