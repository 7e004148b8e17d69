// which paths an output may replace: regular files and new names, links followed to their end,
// and a clear refusal naming the user's path for directories, FIFOs and devices
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "bondsim/files/file_error.h"
#include "bondsim/files/output_path.h"
#include "scratch.h"

namespace bondsim::files {
namespace {

namespace fs = std::filesystem;
using testing::scratch;

std::string refusal(const fs::path& path) {
  try {
    (void)resolveOutputPath(path);
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), path.string());
    return e.what();
  }
  ADD_FAILURE() << path << " was not refused";
  return {};
}

TEST(OutputPath, RegularFilesAndNewNamesAreTheirOwnTarget) {
  const fs::path dir = scratch("plain");
  std::ofstream(dir / "old.csv") << "x";
  EXPECT_EQ(resolveOutputPath(dir / "old.csv"), dir / "old.csv");
  EXPECT_EQ(resolveOutputPath(dir / "new.csv"), dir / "new.csv");
}

TEST(OutputPath, LinksAreFollowedToTheEndEvenWhenDangling) {
  const fs::path dir = scratch("links");
  fs::create_directories(dir / "real");
  std::ofstream(dir / "real" / "data.csv") << "x";
  fs::create_symlink("real/data.csv", dir / "one");  // relative to the link's folder
  fs::create_symlink(dir / "one", dir / "two");      // absolute, to another link
  EXPECT_EQ(resolveOutputPath(dir / "two"), dir / "real" / "data.csv");
  fs::create_symlink("real/later.csv", dir / "dangling");
  EXPECT_EQ(resolveOutputPath(dir / "dangling"), dir / "real" / "later.csv");
}

TEST(OutputPath, DirectoryIsRefusedNamingTheUsersPath) {
  const fs::path dir = scratch("dir");
  fs::create_directories(dir / "out.csv");
  EXPECT_EQ(refusal(dir / "out.csv"),
            (dir / "out.csv").string() +
                ": refusing to write there: it is a directory; give the path of a regular file");
}

TEST(OutputPath, FifoIsRefusedWithoutOpeningIt) {
  const fs::path dir = scratch("fifo");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  // opening a FIFO with no reader would block: the refusal must come from inspecting it
  EXPECT_EQ(refusal(dir / "pipe"),
            (dir / "pipe").string() +
                ": refusing to write there: it is a FIFO (named pipe); give the path of a "
                "regular file");
}

TEST(OutputPath, DeviceIsRefused) {
  EXPECT_EQ(refusal("/dev/null"),
            "/dev/null: refusing to write there: it is a device; give the path of a regular "
            "file");
}

TEST(OutputPath, LinkToAFifoIsRefusedNamingBoth) {
  const fs::path dir = scratch("link_fifo");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  fs::create_symlink("pipe", dir / "out.csv");
  EXPECT_EQ(refusal(dir / "out.csv"),
            (dir / "out.csv").string() +
                ": refusing to write there: it is a FIFO (named pipe) (the link leads to '" +
                (dir / "pipe").string() + "'); give the path of a regular file");
}

TEST(OutputPath, LinkLoopIsRefused) {
  const fs::path dir = scratch("loop");
  fs::create_symlink("b", dir / "a");
  fs::create_symlink("a", dir / "b");
  EXPECT_EQ(refusal(dir / "a"), (dir / "a").string() + ": too many levels of symbolic links");
}

}  // namespace
}  // namespace bondsim::files
