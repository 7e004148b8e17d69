#include "csv_writer.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <clocale>
#include <cmath>
#include <fstream>
#include <sstream>

namespace bondsim::cli {
namespace {

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CsvWriter, NumbersReadBackExactlyWithADecimalPoint) {
  EXPECT_EQ(formatCsvNumber(0.1), "0.1");
  EXPECT_EQ(formatCsvNumber(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(formatCsvNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(std::stod(formatCsvNumber(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(formatCsvNumber(std::nan("")), "nan");
  EXPECT_EQ(formatCsvNumber(-INFINITY), "-inf");
}

TEST(CsvWriter, LocaleDoesNotChangeTheDecimalPoint) {
  // a comma-decimal locale, when the machine has one
  const char* got = std::setlocale(LC_NUMERIC, "de_DE.UTF-8");
  if (got == nullptr) got = std::setlocale(LC_NUMERIC, "de_DE");
  if (got == nullptr) GTEST_SKIP() << "no German locale installed";
  EXPECT_EQ(formatCsvNumber(1.25), "1.25");
  std::setlocale(LC_NUMERIC, "C");
}

TEST(CsvWriter, WritesHeaderAndRowsAndMovesIntoPlace) {
  const auto file = std::filesystem::path(BONDSIM_BINARY_DIR) / "csv_writer_test.csv";
  std::filesystem::remove(file);
  CsvWriter csv(file, {"time", "a,b", "Xc"});
  csv.addRow({0.0, 1.5, -2.0});
  csv.addRow({0.02, 2.0, 0.125});
  EXPECT_FALSE(std::filesystem::exists(file));  // only the .partial exists until finish
  csv.finish();
  EXPECT_EQ(slurp(file), "time,\"a,b\",Xc\n0,1.5,-2\n0.02,2,0.125\n");
  EXPECT_EQ(csv.rows(), 2u);
}

TEST(CsvWriter, RowOfTheWrongWidthIsRefused) {
  const auto file = std::filesystem::path(BONDSIM_BINARY_DIR) / "csv_writer_width.csv";
  CsvWriter csv(file, {"time", "x"});
  try {
    csv.addRow({1.0});
    FAIL() << "expected an exception";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "CsvWriter: row has 1 values, header has 2");
  }
}

TEST(CsvWriter, UnwritablePlaceIsNamed) {
  try {
    CsvWriter csv("/proc/version/out.csv", {"time"});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "/proc/version/out.csv: cannot open '/proc/version/out.csv.partial' for writing");
  }
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(BONDSIM_BINARY_DIR) / "test-scratch" / "csv" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(CsvWriter, ALinkIsFollowedAndStaysALink) {
  const auto dir = scratch("link");
  std::filesystem::create_directories(dir / "real");
  std::ofstream(dir / "real" / "r.csv") << "old";
  std::filesystem::create_symlink("real/r.csv", dir / "r.csv");
  CsvWriter csv(dir / "r.csv", {"time"});
  EXPECT_EQ(csv.partialPath(), dir / "real" / "r.csv.partial");
  csv.addRow({0.5});
  csv.finish();
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "r.csv"));
  EXPECT_EQ(slurp(dir / "real" / "r.csv"), "time\n0.5\n");
}

TEST(CsvWriter, FifoDirectoryAndDeviceAreRefusedNamingTheUsersPath) {
  const auto dir = scratch("refused");
  ASSERT_EQ(::mkfifo((dir / "pipe.csv").c_str(), 0600), 0);
  std::filesystem::create_directories(dir / "folder.csv");
  const std::vector<std::pair<std::filesystem::path, std::string>> cases = {
      {dir / "pipe.csv", "a FIFO (named pipe)"},
      {dir / "folder.csv", "a directory"},
      {"/dev/null", "a device"}};
  for (const auto& [path, kind] : cases) {
    try {
      CsvWriter csv(path, {"time"});
      ADD_FAILURE() << path << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), path.string() + ": refusing to write there: it is " + kind +
                                           "; give the path of a regular file");
    }
  }
  EXPECT_TRUE(std::filesystem::is_fifo(dir / "pipe.csv"));
  EXPECT_TRUE(std::filesystem::is_directory(dir / "folder.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "pipe.csv.partial"));
}

}  // namespace
}  // namespace bondsim::cli
