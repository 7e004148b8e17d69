// VideoWriter::flush: a fragmented, zero-latency recording left open is playable up to its last
// frame
#include <gtest/gtest.h>

#include <stdexcept>

#include "bondsim/render/video_writer.h"
#include "video_probe.h"

namespace bondsim::render {
namespace {

namespace fs = std::filesystem;
using testing::probeVideo;
using testing::syntheticFrame;
using testing::testFolder;

TEST(VideoFlush, AnOpenFragmentedFileHoldsEveryFrameAfterFlush) {
  for (int queue : {0, 4}) {
    SCOPED_TRACE("queue " + std::to_string(queue));
    const fs::path file = testFolder() / ("paused" + std::to_string(queue) + ".mp4");
    VideoWriter writer;
    writer.open(file, 320, 240, 20,
                VideoSettings{.fragmented = true, .zeroLatency = true, .queueFrames = queue});
    for (int k = 0; k < 7; ++k) writer.addFrame(syntheticFrame(320, 240, k));
    writer.flush();
    // still open, and already playable with all 7 frames (7 is not a keyframe boundary)
    ASSERT_TRUE(writer.isOpen());
    const auto paused = probeVideo(file);
    ASSERT_TRUE(paused.readable) << paused.output;
    EXPECT_EQ(paused.codec, "h264");
    EXPECT_EQ(paused.frames, 7);
    // recording goes on into the same file
    for (int k = 7; k < 30; ++k) writer.addFrame(syntheticFrame(320, 240, k));
    writer.flush();
    EXPECT_EQ(probeVideo(file).frames, 30);
    for (int k = 30; k < 33; ++k) writer.addFrame(syntheticFrame(320, 240, k));
    writer.close();
    const auto done = probeVideo(file);
    ASSERT_TRUE(done.readable) << done.output;
    EXPECT_EQ(done.frames, 33);
    EXPECT_NEAR(done.duration, 33.0 / 20.0, 1.0 / 20.0);
  }
}

TEST(VideoFlush, APlainFileCannotBeFlushedAndAClosedWriterIgnoresIt) {
  const fs::path file = testFolder() / "plain.mp4";
  VideoWriter writer;
  writer.flush();  // nothing open: nothing to do
  writer.open(file, 160, 120, 20);
  writer.addFrame(syntheticFrame(160, 120, 0));
  try {
    writer.flush();
    FAIL() << "flush of a non-fragmented file did not throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("plain.mp4 is not fragmented"), std::string::npos)
        << e.what();
  }
  writer.close();
  EXPECT_EQ(probeVideo(file).frames, 1);
}

}  // namespace
}  // namespace bondsim::render
