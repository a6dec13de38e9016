// tripodyn::AtomicFile (atomic_file.hpp), which the CLI's outputs and the
// viewer's pages are written by: the target replaced whole on commit(), left
// as it was without it, no temporary left either way, the permissions of a
// new file, and each target it refuses named.

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <catch2/catch.hpp>

#include "process_helpers.hpp"
#include "tripodyn/atomic_file.hpp"
#include "tripodyn/viewer/atomic_write.hpp"

namespace test_atomic_file {

namespace fs = std::filesystem;
using tripodyn::AtomicFile;
using tripodyn::test::slurp;
using tripodyn::test::TempDir;

namespace {

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// The message of the AtomicFileTargetError that opening `path` throws ("" if none).
std::string refusal(const std::string& path) {
  try {
    AtomicFile f(path);
  } catch (const tripodyn::AtomicFileTargetError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("AtomicFile: commit replaces the target whole; without it the old file stays", "[atomic_file]") {
  TempDir dir;
  const std::string path = (dir.path / "out.csv").string();
  std::ofstream(path) << "old\n";
  {
    AtomicFile f(path);
    f.write("new ");
    CHECK(f.tell() == 4);
    f.write("text\n");
    f.flush();
    CHECK(slurp(f.temp_path()) == "new text\n");
    CHECK(slurp(path) == "old\n");  // not yet
    CHECK(files_in(dir.path).size() == 2);
    f.truncate(3);
    f.write("!\n");
    f.commit();
  }
  CHECK(slurp(path) == "new!\n");
  CHECK(files_in(dir.path) == std::set<std::string>{"out.csv"});
  {
    AtomicFile f(path);
    f.write("lost");
  }  // an error before commit()
  CHECK(slurp(path) == "new!\n");
  CHECK(files_in(dir.path) == std::set<std::string>{"out.csv"});
}

TEST_CASE("AtomicFile: a new file has the permissions 0644 less the umask", "[atomic_file]") {
  TempDir dir;
  const mode_t before = ::umask(027);
  const std::string path = (dir.path / "new.json").string();
  {
    AtomicFile f(path);
    f.commit();
  }
  ::umask(before);
  struct stat st {};
  REQUIRE(::stat(path.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0640);
}

TEST_CASE("AtomicFile: folders, links, devices and missing folders are refused, nothing created", "[atomic_file]") {
  TempDir dir;
  const std::string d = dir.path.string();
  CHECK(refusal("") == "empty file name");
  CHECK(refusal(d + "/") == "'" + d + "/' names a folder, expected a file name");
  CHECK(refusal(d + "/no/such.csv") == "folder '" + d + "/no' does not exist");
  CHECK(refusal(d) == "'" + d + "' is a folder, expected a file name");
  REQUIRE(::symlink((d + "/elsewhere").c_str(), (d + "/link.csv").c_str()) == 0);
  CHECK(refusal(d + "/link.csv") == "'" + d + "/link.csv' is a symbolic link; give the path of the file itself");
  CHECK(refusal("/dev/null") == "'/dev/null' exists and is not a regular file (a device, pipe or socket)");
  CHECK(files_in(dir.path) == std::set<std::string>{"link.csv"});
  if (::geteuid() != 0) {  // root writes into a read-only folder
    fs::create_directory(dir.path / "locked");
    fs::permissions(dir.path / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    CHECK(refusal(d + "/locked/x.csv").rfind("cannot create a file in folder '" + d + "/locked': ", 0) == 0);
  }
}

TEST_CASE("viewer::write_file_atomically: AtomicFile's failures as the viewer's WriteError", "[atomic_file]") {
  TempDir dir;
  const std::string page = (dir.path / "page.html").string();
  tripodyn::viewer::write_file_atomically(page, "<html></html>\n");
  CHECK(slurp(page) == "<html></html>\n");
  try {
    tripodyn::viewer::write_file_atomically(dir.path.string() + "/no/page.html", "x");
    FAIL("no WriteError");
  } catch (const tripodyn::viewer::WriteError& e) {
    CHECK(std::string(e.what()) == "viewer: folder '" + dir.path.string() + "/no' does not exist");
  }
  CHECK(files_in(dir.path) == std::set<std::string>{"page.html"});
}

}  // namespace test_atomic_file
