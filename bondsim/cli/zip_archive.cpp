#include "bondsim/cli/zip_archive.h"

#include <zip.h>

#include <stdexcept>

namespace bondsim::cli {

void ZipArchive::add(const std::string& name, std::string contents) {
  if (!entries_.emplace(name, std::move(contents)).second)
    throw std::runtime_error("found two files for " + name + " in the archive, expected file names that differ");
}

void ZipArchive::write(const std::filesystem::path& out) const {
  const std::filesystem::path tmp = out.string() + ".partial";
  int err = 0;
  zip_t* z = zip_open(tmp.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (!z) throw std::runtime_error("cannot create " + tmp.string() + " (libzip error " + std::to_string(err) + ")");
  for (const auto& [name, contents] : entries_) {
    zip_source_t* src = zip_source_buffer(z, contents.data(), contents.size(), 0);
    if (!src || zip_file_add(z, name.c_str(), src, ZIP_FL_ENC_UTF_8) < 0) {
      const std::string why = zip_strerror(z);
      if (src) zip_source_free(src);
      zip_discard(z);
      throw std::runtime_error("cannot add " + name + " to " + tmp.string() + ": " + why);
    }
  }
  if (zip_close(z) != 0) {
    const std::string why = zip_strerror(z);
    zip_discard(z);
    throw std::runtime_error("cannot write " + tmp.string() + ": " + why);
  }
  std::filesystem::rename(tmp, out);
}

}  // namespace bondsim::cli
