#pragma once
// Writing a file so that its final name only ever holds complete contents: the data
// goes to a hidden temporary file in the same directory, which is then renamed over
// the final name (rename(2) is atomic within one file system).  A run killed half-way
// leaves at most a ".NAME.tmp-*" file, never a truncated NAME.

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>

namespace bondsim::visual {

struct FileWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws FileWriteError naming the path and the system's reason; on failure neither
// the temporary nor a partial final file is left behind (an older file under the
// final name, if any, stays untouched).
void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> data);

// The temporary name used for `path` by this process (exposed for tests).
std::filesystem::path temporary_name_for(const std::filesystem::path& path);

}  // namespace bondsim::visual
