#pragma once
/// @file viewer/atomic_write.hpp
/// A page written whole or not at all, by tripodyn::AtomicFile
/// (atomic_file.hpp, as the CLI writes its outputs), its failures as the
/// viewer's WriteError.

#include <string>
#include <string_view>

#include "tripodyn/atomic_file.hpp"
#include "tripodyn/viewer/page.hpp"

namespace tripodyn::viewer {

/// The file cannot be written (no such folder, not a regular file, a full disk).
struct WriteError : ViewerError {
  using ViewerError::ViewerError;
};

inline void write_file_atomically(const std::string& path, std::string_view text) {
  try {
    AtomicFile file(path);
    file.write(text);
    file.commit();
  } catch (const AtomicFileTargetError& e) {  // "viewer: 'page.html' is a folder, expected a file name"
    throw WriteError(std::string("viewer: ") + e.what());
  } catch (const AtomicFileWriteError& e) {  // "page.html: cannot write .page.html.tmp.Ab12Cd: No space left on device"
    throw WriteError(path + ": " + e.what());
  }
}

}  // namespace tripodyn::viewer
