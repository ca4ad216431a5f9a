// The frame writer (visual/image/frame_writer.h): frames submitted from one thread are
// encoded on workers and land on disk complete and correct; the queue stays within its
// bound; a failure is reported, not lost, and does not stop frames queued before it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "visual/image/frame_writer.h"

namespace bv = bondsim::visual;
namespace fs = std::filesystem;

namespace {

bv::Image numbered_image(int n) {
  bv::Image image(64, 48);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::size_t o = image.offset(x, y);
      image.rgba[o] = static_cast<std::uint8_t>(n);
      image.rgba[o + 1] = static_cast<std::uint8_t>(x * 3 + n);
      image.rgba[o + 2] = static_cast<std::uint8_t>(y * 5);
      image.rgba[o + 3] = 255;
    }
  return image;
}

bv::Image read_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return bv::decode_png(bytes, p.string());
}

class FrameWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bondsim_frames_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(FrameWriterTest, EveryFrameArrivesIntactWithSeveralThreads) {
  bv::FrameWriterOptions options;
  options.threads = 3;
  options.queue_capacity = 2;
  bv::FrameWriter writer(options);
  const int frames = 40;
  for (int i = 0; i < frames; ++i) writer.submit(numbered_image(i), dir_ / ("f" + std::to_string(i) + ".png"));
  writer.wait();
  EXPECT_EQ(writer.frames_written(), static_cast<std::size_t>(frames));
  EXPECT_LE(writer.max_queued(), options.queue_capacity);
  std::size_t bytes = 0;
  for (int i = 0; i < frames; ++i) {
    const fs::path p = dir_ / ("f" + std::to_string(i) + ".png");
    EXPECT_EQ(read_png(p), numbered_image(i)) << p;
    bytes += fs::file_size(p);
  }
  EXPECT_EQ(writer.bytes_written(), bytes);
  // Only the frames, no temporaries.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), frames);
}

TEST_F(FrameWriterTest, AFailureIsReportedByWaitAndEarlierFramesAreKept) {
  bv::FrameWriter writer;
  writer.submit(numbered_image(1), dir_ / "good.png");
  writer.submit(numbered_image(2), dir_ / "missing_dir" / "bad.png");
  try {
    writer.wait();
    FAIL() << "no error reported";
  } catch (const bv::FrameWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("missing_dir/bad.png"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_png(dir_ / "good.png"), numbered_image(1));
  EXPECT_EQ(writer.frames_written(), 1u);
}

TEST_F(FrameWriterTest, SubmitAfterAFailureThrows) {
  bv::FrameWriter writer;
  writer.submit(numbered_image(1), dir_ / "missing_dir" / "bad.png");
  EXPECT_THROW(writer.wait(), bv::FrameWriteError);
  EXPECT_THROW(writer.submit(numbered_image(2), dir_ / "later.png"), bv::FrameWriteError);
  EXPECT_FALSE(fs::exists(dir_ / "later.png"));
}

TEST_F(FrameWriterTest, DestructorFinishesQueuedFrames) {
  {
    bv::FrameWriter writer;
    for (int i = 0; i < 6; ++i) writer.submit(numbered_image(i), dir_ / ("f" + std::to_string(i) + ".png"));
  }
  for (int i = 0; i < 6; ++i) EXPECT_EQ(read_png(dir_ / ("f" + std::to_string(i) + ".png")), numbered_image(i));
}

TEST_F(FrameWriterTest, RejectsNonsenseOptions) {
  bv::FrameWriterOptions none;
  none.threads = 0;
  EXPECT_THROW(bv::FrameWriter{none}, std::invalid_argument);
  bv::FrameWriterOptions no_queue;
  no_queue.queue_capacity = 0;
  EXPECT_THROW(bv::FrameWriter{no_queue}, std::invalid_argument);
}
