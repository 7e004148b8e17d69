#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "bondsim/render/video_writer.h"
#include "video_probe.h"

namespace bondsim::render {
namespace {

namespace fs = std::filesystem;
using testing::probeVideo;
using testing::syntheticFrame;
using testing::testFolder;

template <typename Error, typename Action>
std::string messageOf(Action action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "no exception";
}

TEST(VideoWriterErrors, UnwritablePath) {
  const fs::path folder = testFolder();
  const fs::path notAFolder = folder / "plain.txt";
  std::ofstream(notAFolder) << "a regular file, not a folder";
  const fs::path file = notAFolder / "clip.mp4";
  VideoWriter writer;
  EXPECT_EQ(messageOf<std::runtime_error>([&] { writer.open(file, 160, 120, 25); }),
            file.string() + ": cannot open for writing: Not a directory");
  EXPECT_FALSE(writer.isOpen());
}

TEST(VideoWriterErrors, FifoDirectoryAndDeviceAreRefusedNamingThePath) {
  const fs::path folder = testFolder();
  const fs::path fifo = folder / "pipe.mp4";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(folder / "folder.mp4");
  const std::vector<std::pair<fs::path, std::string>> cases = {
      {fifo, "a FIFO (named pipe)"},
      {folder / "folder.mp4", "a directory"},
      {"/dev/null", "a device"}};
  for (const auto& [path, kind] : cases) {
    VideoWriter writer;
    EXPECT_EQ(messageOf<std::runtime_error>([&] { writer.open(path, 160, 120, 25); }),
              path.string() + ": refusing to write there: it is " + kind +
                  "; give the path of a regular file");
    EXPECT_FALSE(writer.isOpen());
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_FALSE(fs::exists(folder / "pipe.mp4.part"));
}

TEST(VideoWriterErrors, ALinkIsFollowedAndStaysALink) {
  const fs::path folder = testFolder() / "link";
  fs::remove_all(folder);
  fs::create_directories(folder / "real");
  std::ofstream(folder / "real" / "clip.mp4") << "old";
  fs::create_symlink("real/clip.mp4", folder / "clip.mp4");
  VideoWriter writer;
  writer.open(folder / "clip.mp4", 160, 120, 25);
  writer.addFrame(syntheticFrame(160, 120, 0));
  writer.close();
  EXPECT_TRUE(fs::is_symlink(folder / "clip.mp4"));
  EXPECT_EQ(probeVideo(folder / "real" / "clip.mp4").frames, 1);
  EXPECT_FALSE(fs::exists(folder / "real" / "clip.mp4.part"));
}

TEST(VideoWriterErrors, FrameSizeMismatch) {
  const fs::path file = testFolder() / "mismatch.mp4";
  VideoWriter writer;
  writer.open(file, 160, 120, 25);
  writer.addFrame(syntheticFrame(160, 120, 0));
  EXPECT_EQ(messageOf<std::invalid_argument>([&] { writer.addFrame(RgbImage(100, 120)); }),
            file.string() + ": frame 1 is 100x120 pixels, the video is 160x120");
  // the bad frame was not counted and the file is still fine
  writer.addFrame(syntheticFrame(160, 120, 1));
  writer.close();
  EXPECT_EQ(probeVideo(file).frames, 2);
}

TEST(VideoWriterErrors, BadFrameRate) {
  const fs::path file = testFolder() / "fps.mp4";
  VideoWriter writer;
  EXPECT_EQ(messageOf<std::invalid_argument>([&] { writer.open(file, 160, 120, 0); }),
            file.string() + ": frame rate must be positive, got 0 fps");
  EXPECT_EQ(messageOf<std::invalid_argument>([&] { writer.open(file, 160, 120, -5); }),
            file.string() + ": frame rate must be positive, got -5 fps");
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file.string() + ".part"));
}

TEST(VideoWriterErrors, BadSizeAndSettings) {
  const fs::path file = testFolder() / "bad.mp4";
  VideoWriter writer;
  EXPECT_EQ(messageOf<std::invalid_argument>([&] { writer.open(file, 0, 120, 25); }),
            file.string() + ": frame size must be positive, got 0x120");
  EXPECT_EQ(messageOf<std::invalid_argument>(
                [&] { writer.open(file, 160, 120, 25, VideoSettings{.crf = 52}); }),
            file.string() + ": CRF must be in 0-51, got 52");
  EXPECT_EQ(messageOf<std::invalid_argument>(
                [&] { writer.open(file, 160, 120, 25, VideoSettings{.preset = "fastest"}); }),
            file.string() +
                ": unknown libx264 preset \"fastest\" (use ultrafast, superfast, veryfast, faster, "
                "fast, medium, slow, slower, veryslow or placebo)");
  EXPECT_EQ(messageOf<std::invalid_argument>(
                [&] { writer.open(file, 160, 120, 25, VideoSettings{.bitrate = -1}); }),
            file.string() + ": bit rate must not be negative, got -1 bit/s");
}

// runs `body` in a forked child whose files may not grow past `limit` bytes; returns what
// the body returned (the writer's error message)
std::string inChildWithFileSizeLimit(rlim_t limit, const std::function<std::string()>& body) {
  int fds[2];
  if (pipe(fds) != 0) return "pipe failed";
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    signal(SIGXFSZ, SIG_IGN);  // writes past the limit fail with EFBIG instead
    const rlimit small{limit, limit};
    setrlimit(RLIMIT_FSIZE, &small);
    const std::string message = body();
    const ssize_t written = write(fds[1], message.data(), message.size());
    _exit(written == static_cast<ssize_t>(message.size()) ? 0 : 1);
  }
  close(fds[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) message.append(buffer, n);
  close(fds[0]);
  waitpid(pid, nullptr, 0);
  return message;
}

// records `frames` synthetic frames of width x height at 25 fps; the first error's text, or
// "no exception"
std::string recordUntilAnError(const fs::path& file, int width, int height, int frames,
                               const VideoSettings& settings) {
  VideoWriter writer;
  std::string text = "no exception";
  try {
    writer.open(file, width, height, 25, settings);
    for (int k = 0; k < frames; ++k) writer.addFrame(syntheticFrame(width, height, k));
    writer.close();
  } catch (const std::runtime_error& e) {
    text = e.what();
  }
  try {
    writer.close();
  } catch (const std::runtime_error&) {
    // the index (or trailer) cannot be written either
  }
  return text;
}

// a write error in the middle of a recording (the file may not grow past 40 kB) is
// reported with the file's name by addFrame() or close(), inline and from the worker
// thread alike, and no partial file is left behind
TEST(VideoWriterErrors, WriteErrorMidRecording) {
  const fs::path folder = testFolder();
  for (int queue : {0, 4}) {
    SCOPED_TRACE("queue " + std::to_string(queue));
    const fs::path file = folder / ("full" + std::to_string(queue) + ".mp4");
    const std::string message = inChildWithFileSizeLimit(40'000, [&] {
      return recordUntilAnError(file, 320, 240, 300,
                                VideoSettings{.crf = 10, .queueFrames = queue});
    });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
    EXPECT_NE(message.find(": cannot write a video packet: "), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(file));
    EXPECT_FALSE(fs::exists(file.string() + ".part"));
  }
}

// a full disk in fragmented mode, where every write goes straight to the file (the file may not
// grow past 16 kB), surfaces as an error naming the file from open() (the header is flushed at
// once), addFrame() or close(), inline and from the worker thread alike. (A device such as
// /dev/full is refused before anything is written.)
TEST(VideoWriterErrors, FragmentedWriteErrorIsReported) {
  for (int queue : {0, 4}) {
    SCOPED_TRACE("queue " + std::to_string(queue));
    const fs::path file = testFolder() / ("fragmented_full" + std::to_string(queue) + ".mp4");
    fs::remove(file);
    const std::string message = inChildWithFileSizeLimit(16'000, [&] {
      return recordUntilAnError(file, 160, 120, 200,
                                VideoSettings{.fragmented = true, .queueFrames = queue});
    });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  }
}

TEST(VideoWriterErrors, WrongOrderOfCalls) {
  const fs::path folder = testFolder();
  VideoWriter writer;
  EXPECT_EQ(messageOf<std::logic_error>([&] { writer.addFrame(RgbImage(16, 16)); }),
            "VideoWriter::addFrame: no video file is open");
  writer.open(folder / "one.mp4", 16, 16, 25);
  EXPECT_EQ(
      messageOf<std::logic_error>([&] { writer.open(folder / "two.mp4", 16, 16, 25); }),
      "VideoWriter::open: " + (folder / "one.mp4").string() + " is still open; close it first");
}

}  // namespace
}  // namespace bondsim::render
