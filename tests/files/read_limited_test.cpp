// reads bounded in size, and line numbers for every kind of line end
#include <gtest/gtest.h>

#include "bondsim/files/file_error.h"
#include "bondsim/files/line_index.h"
#include "bondsim/files/read_limited.h"
#include "scratch.h"

namespace bondsim::files {
namespace {

TEST(ReadLimited, ReadsAFileUpToTheLimitAndRefusesOneByteMore) {
  const auto dir = testing::scratch("limited");
  std::ofstream(dir / "ten.txt") << "0123456789";
  EXPECT_EQ(readFileLimited(dir / "ten.txt", 10), "0123456789");
  try {
    (void)readFileLimited(dir / "ten.txt", 9);
    FAIL() << "a file over the limit was read";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "ten.txt").string() + ": the file is larger than the limit of 9 bytes");
  }
  EXPECT_EQ(readFileLimited(dir / "absent.txt", 10), std::nullopt);
}

TEST(ReadLimited, AnEndlessDeviceStopsAtTheLimit) {
  try {
    (void)readFileLimited("/dev/zero", 1u << 20);
    FAIL() << "/dev/zero was read to its end";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/dev/zero: the file is larger than the limit of 1048576 bytes");
  }
}

TEST(LineIndex, CountsLfCrlfAndALoneCrAsOneLineEndEach) {
  const std::string text = "a\nb\r\nc\rd\r\re";
  const LineIndex lines(text);
  EXPECT_EQ(lines.lineOf(0), 1);   // a
  EXPECT_EQ(lines.lineOf(1), 1);   // its LF
  EXPECT_EQ(lines.lineOf(2), 2);   // b
  EXPECT_EQ(lines.lineOf(4), 2);   // the LF of its CRLF
  EXPECT_EQ(lines.lineOf(5), 3);   // c
  EXPECT_EQ(lines.lineOf(7), 4);   // d
  EXPECT_EQ(lines.lineOf(9), 5);   // the empty line between two CRs
  EXPECT_EQ(lines.lineOf(10), 6);  // e
  EXPECT_EQ(lines.lineOf(-1), 0);
}

TEST(LineIndex, OneByteOrderMarkIsFineTwoAreNot) {
  EXPECT_EQ(leadingBomProblem("\xEF\xBB\xBF<a/>"), std::nullopt);
  EXPECT_EQ(leadingBomProblem("<a/>"), std::nullopt);
  EXPECT_EQ(leadingBomProblem("\xEF\xBB\xBF\xEF\xBB\xBF<a/>"),
            "the text starts with two byte order marks");
}

}  // namespace
}  // namespace bondsim::files
