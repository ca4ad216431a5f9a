// Atomic file writing (visual/image/atomic_file.h): the final name holds either the old
// contents or the complete new ones, and no temporary is left behind on success or
// failure.  The kill case is tested by a child process killed while it writes.

#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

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

namespace {

// Reads inotify events from fd until one satisfies want(name, mask); false if `limit`
// passes first (a guard against a hang, far above what a passing run waits).
bool wait_for_event(int fd, const std::function<bool(const std::string&, std::uint32_t)>& want,
                    std::chrono::seconds limit = std::chrono::seconds(120)) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  alignas(inotify_event) char buffer[4096];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
      if (want(e->len > 0 ? std::string(e->name) : std::string(), e->mask)) return true;
      at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
    }
  }
}

}  // namespace

TEST_F(AtomicFile, AProcessKilledWhileWritingNeverLeavesAPartialFinalFile) {
  // The child writes large files in a loop under the same name; it is killed at an
  // arbitrary moment.  Whatever is under the final name must be one complete file.
  const fs::path target = dir_ / "big.png";
  const std::size_t size = 8u << 20;
  // Watched before the child starts, so none of its renames and writes is missed.
  const int events = ::inotify_init1(IN_CLOEXEC);
  ASSERT_GE(events, 0);
  ASSERT_GE(::inotify_add_watch(events, dir_.c_str(), IN_MOVED_TO | IN_MODIFY), 0);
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
  // Kill once one file is complete (renamed to the final name) and a later one is being
  // written (its temporary has grown), whenever that is on a loaded machine.
  const bool renamed = wait_for_event(events, [](const std::string& name, std::uint32_t mask) {
    return (mask & IN_MOVED_TO) && name == "big.png";
  });
  const bool writing = renamed && wait_for_event(events, [](const std::string& name, std::uint32_t mask) {
                         return (mask & IN_MODIFY) && name.rfind(".big.png.tmp-", 0) == 0;
                       });
  ::kill(child, SIGKILL);
  ::close(events);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(renamed) << "no file was ever completed under the final name";
  ASSERT_TRUE(writing) << "no later file was ever written";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself";
  ASSERT_TRUE(fs::exists(target));
  const std::vector<std::uint8_t> data = read(target);
  ASSERT_EQ(data.size(), size);
  EXPECT_EQ(std::count(data.begin(), data.end(), data.front()), static_cast<std::ptrdiff_t>(size));
}
