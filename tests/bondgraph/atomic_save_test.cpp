// saves replace the file atomically and leave the old one alone when they fail
#include <sys/resource.h>
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bondsim/bondgraph/model_compare.h"
#include "bondsim/bondgraph/model_io.h"
#include "sample_model.h"

namespace bondsim::bondgraph {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path dir = fs::path(BONDSIM_BINARY_DIR) / "test-scratch" / "atomic_save" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void put(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

int entries(const fs::path& dir) {
  return static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicSave, WritesANewFileAndLeavesNoTemporary) {
  const fs::path dir = freshFolder("new");
  const Model model = testing::sampleModel();
  writeModelFile(model, dir / "m.bgm");
  EXPECT_EQ(slurp(dir / "m.bgm"), writeModelString(model));
  EXPECT_EQ(entries(dir), 1);
  EXPECT_EQ(modelDifference(readModelFile(dir / "m.bgm"), model), "");
}

TEST(AtomicSave, ReplacesAnOldFileAndKeepsItsPermissions) {
  const fs::path dir = freshFolder("replace");
  put(dir / "m.bgm", "old");
  fs::permissions(dir / "m.bgm", fs::perms::owner_read | fs::perms::owner_write);
  writeModelFile(testing::sampleModel(), dir / "m.bgm");
  EXPECT_EQ(slurp(dir / "m.bgm"), writeModelString(testing::sampleModel()));
  EXPECT_EQ(fs::status(dir / "m.bgm").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicSave, FailsCleanlyWhenTheFolderIsAFile) {
  // tests run as root, so an unwritable folder is made by putting a regular file where it should be
  const fs::path dir = freshFolder("not_a_folder");
  put(dir / "plain", "untouched");
  try {
    writeModelFile(testing::sampleModel(), dir / "plain" / "m.bgm");
    FAIL() << "the save succeeded";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), (dir / "plain" / "m.bgm").string());
    EXPECT_NE(e.message().find("cannot save: cannot create"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("Not a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(dir / "plain"), "untouched");
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicSave, AFailedRenameKeepsTheOldTarget) {
  // a non-empty directory cannot be replaced by a file: the rename fails after a full write
  const fs::path dir = freshFolder("rename");
  fs::create_directories(dir / "m.bgm");
  put(dir / "m.bgm" / "inside", "old");
  EXPECT_THROW(writeModelFile(testing::sampleModel(), dir / "m.bgm"), ModelError);
  EXPECT_EQ(slurp(dir / "m.bgm" / "inside"), "old");
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicSave, ALinkIsFollowedAndAFifoIsRefused) {
  const fs::path dir = freshFolder("link_fifo");
  fs::create_directories(dir / "real");
  put(dir / "real" / "m.bgm", "old");
  fs::create_symlink("real/m.bgm", dir / "m.bgm");
  writeModelFile(testing::sampleModel(), dir / "m.bgm");
  EXPECT_TRUE(fs::is_symlink(dir / "m.bgm"));
  EXPECT_EQ(slurp(dir / "real" / "m.bgm"), writeModelString(testing::sampleModel()));
  ASSERT_EQ(::mkfifo((dir / "pipe.bgm").c_str(), 0600), 0);
  try {
    writeModelFile(testing::sampleModel(), dir / "pipe.bgm");
    FAIL() << "the save succeeded";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), (dir / "pipe.bgm").string());
    EXPECT_EQ(e.message(),
              "cannot save: refusing to write there: it is a FIFO (named pipe); give the path of "
              "a regular file");
  }
  EXPECT_TRUE(fs::is_fifo(dir / "pipe.bgm"));
}

TEST(AtomicSave, AFailedWriteKeepsTheOldFile) {
  // a file size limit makes the write itself fail part way (root is bound by it too)
  const fs::path dir = freshFolder("short_write");
  put(dir / "m.bgc", "old contents");
  ComponentDefinition definition;
  definition.name = "Big";
  definition.description = std::string(64 * 1024, 'x');
  struct rlimit saved {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    writeComponentFile(definition, dir / "m.bgc");
  } catch (const ModelError& e) {
    threw = true;
    EXPECT_NE(e.message().find("cannot write"), std::string::npos) << e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(threw);
  EXPECT_EQ(slurp(dir / "m.bgc"), "old contents");
  EXPECT_EQ(entries(dir), 1);
}

}  // namespace
}  // namespace bondsim::bondgraph
