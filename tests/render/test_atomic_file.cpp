// Atomic file writing (visual/image/atomic_file.h): the final name holds either the old
// contents or the complete new ones, and no temporary is left behind on success or
// failure.  The kill case is tested by a child process killed while it writes.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "visual/image/atomic_file.h"

namespace bv = bondsim::visual;
namespace fs = std::filesystem;

namespace {

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bondsim_atomic_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::vector<std::uint8_t> read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

}  // namespace

TEST_F(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
  const std::vector<std::uint8_t> data = {1, 2, 3, 0, 255, 7};
  bv::write_file_atomically(dir_ / "a.png", data);
  EXPECT_EQ(read(dir_ / "a.png"), data);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
  bv::write_file_atomically(dir_ / "a.png", std::vector<std::uint8_t>(1000, 1));
  bv::write_file_atomically(dir_ / "a.png", std::vector<std::uint8_t>{9, 9});
  EXPECT_EQ(read(dir_ / "a.png"), (std::vector<std::uint8_t>{9, 9}));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, TemporaryIsHiddenInTheSameFolderAndUnique) {
  const fs::path a = bv::temporary_name_for(dir_ / "frame_00001.png");
  const fs::path b = bv::temporary_name_for(dir_ / "frame_00001.png");
  EXPECT_EQ(a.parent_path(), dir_);
  EXPECT_EQ(a.filename().string().rfind(".frame_00001.png.tmp-", 0), 0u) << a;
  EXPECT_NE(a, b);
}

TEST_F(AtomicFile, MissingFolderIsAClearErrorAndLeavesNothing) {
  try {
    bv::write_file_atomically(dir_ / "no_such_dir" / "a.png", std::vector<std::uint8_t>{1});
    FAIL() << "no error";
  } catch (const bv::FileWriteError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no_such_dir"), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  }
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFile, FailedRenameKeepsTheOldTargetAndRemovesTheTemporary) {
  // A non-empty directory under the final name: rename(2) must fail.
  fs::create_directories(dir_ / "a.png" / "inside");
  EXPECT_THROW(bv::write_file_atomically(dir_ / "a.png", std::vector<std::uint8_t>{1, 2}), bv::FileWriteError);
  EXPECT_TRUE(fs::is_directory(dir_ / "a.png" / "inside"));
  EXPECT_EQ(entries(), 1u);  // no temporary left beside it
}

TEST_F(AtomicFile, AProcessKilledWhileWritingNeverLeavesAPartialFinalFile) {
  // The child writes large files in a loop under the same name; it is killed at an
  // arbitrary moment.  Whatever is under the final name must be one complete file.
  const fs::path target = dir_ / "big.png";
  const std::size_t size = 8u << 20;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::vector<std::uint8_t> data(size);
    for (std::uint8_t round = 1;; ++round) {
      std::fill(data.begin(), data.end(), round);
      try {
        bv::write_file_atomically(target, data);
      } catch (...) {
        ::_exit(3);
      }
    }
  }
  // Wait until at least one file is complete, then kill mid-way through a later one.
  // (Up to 30 s for the first file: a loaded machine or a sanitizer build is slow.)
  for (int i = 0; i < 30000 && !fs::exists(target); ++i) ::usleep(1000);
  ::usleep(20000);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself";
  ASSERT_TRUE(fs::exists(target));
  const std::vector<std::uint8_t> data = read(target);
  ASSERT_EQ(data.size(), size);
  EXPECT_EQ(std::count(data.begin(), data.end(), data.front()), static_cast<std::ptrdiff_t>(size));
}
