// the one atomic writer: whole files or nothing, through links, never over a FIFO or device
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "bondsim/files/atomic_file.h"
#include "bondsim/files/file_error.h"
#include "scratch.h"

namespace bondsim::files {
namespace {

namespace fs = std::filesystem;
using testing::listing;
using testing::scratch;
using testing::slurp;

TEST(AtomicFile, ReplacesAFileKeepingItsModeAndLeavesNoTemporary) {
  const fs::path dir = scratch("replace");
  std::ofstream(dir / "m.xml") << "old";
  fs::permissions(dir / "m.xml", fs::perms::owner_read | fs::perms::owner_write);
  writeFileAtomically(dir / "m.xml", "new content");
  EXPECT_EQ(slurp(dir / "m.xml"), "new content");
  EXPECT_EQ(fs::status(dir / "m.xml").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(listing(dir), "m.xml\n");
  writeFileAtomically(dir / "fresh.xml", "");
  EXPECT_EQ(fs::status(dir / "fresh.xml").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
}

TEST(AtomicFile, WritesThroughALinkAndKeepsTheLink) {
  const fs::path dir = scratch("link");
  fs::create_directories(dir / "real");
  std::ofstream(dir / "real" / "m.xml") << "old";
  fs::create_symlink("real/m.xml", dir / "m.xml");
  writeFileAtomically(dir / "m.xml", "through the link");
  EXPECT_TRUE(fs::is_symlink(dir / "m.xml"));
  EXPECT_EQ(slurp(dir / "real" / "m.xml"), "through the link");
  // the temporary was made beside the target, and is gone
  EXPECT_EQ(listing(dir / "real"), "m.xml\n");
}

TEST(AtomicFile, FifoDirectoryAndDeviceAreRefusedAndLeftAlone) {
  const fs::path dir = scratch("refused");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  fs::create_directories(dir / "folder");
  for (const fs::path& p : {dir / "pipe", dir / "folder", fs::path("/dev/null")}) {
    try {
      writeFileAtomically(p, "data");
      ADD_FAILURE() << p << " was written";
    } catch (const FileError& e) {
      EXPECT_EQ(e.file(), p.string());
      EXPECT_NE(e.message().find("refusing to write there: it is a"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(fs::is_fifo(dir / "pipe"));
  EXPECT_TRUE(fs::is_directory(dir / "folder"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(listing(dir), "folder\npipe\n");
}

TEST(AtomicFile, MissingFolderIsAClearErrorNamingTheFile) {
  const fs::path dir = scratch("nofolder");
  try {
    writeFileAtomically(dir / "absent" / "m.xml", "data");
    FAIL() << "the write succeeded";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "absent" / "m.xml").string() + ": cannot create a temporary file in '" +
                  (dir / "absent").string() + "': No such file or directory");
  }
}

}  // namespace
}  // namespace bondsim::files
