#include "visual/image/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

namespace bondsim::visual {
namespace {

std::atomic<unsigned long> temporary_counter{0};

// "cannot write PATH: <step> TEMP failed: <reason>": the final name first, since that
// is the one the user asked for.
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& step,
                       const std::filesystem::path& temporary, int error) {
  throw FileWriteError("cannot write " + path.string() + ": " + step + " " + temporary.string() +
                       " failed: " + std::strerror(error));
}

}  // namespace

std::filesystem::path temporary_name_for(const std::filesystem::path& path) {
  // Hidden and unique per process and call, so concurrent writers (encoder threads,
  // two runs into one folder) never share a temporary.
  const std::string name = "." + path.filename().string() + ".tmp-" +
                           std::to_string(::getpid()) + "-" +
                           std::to_string(temporary_counter.fetch_add(1));
  return path.parent_path() / name;
}

void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> data) {
  if (path.filename().empty()) throw FileWriteError("cannot write " + path.string() + ": no file name");
  const std::filesystem::path temporary = temporary_name_for(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "creating the temporary file", temporary, errno);

  const std::uint8_t* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      fail(path, "writing the temporary file", temporary, error);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // No fsync: the guarantee wanted is against a killed process, not a power cut, and
  // an fsync per frame would cost more than encoding it.
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, "closing the temporary file", temporary, error);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, "renaming into place the temporary file", temporary, error);
  }
}

}  // namespace bondsim::visual
