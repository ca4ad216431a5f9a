#pragma once
// A zip archive made in memory and written whole (libzip): `bondsim export fmu`'s .fmu.

#include <filesystem>
#include <map>
#include <string>

namespace bondsim::cli {

class ZipArchive {
 public:
  // Throws std::runtime_error for a second entry of one name.
  void add(const std::string& name, std::string contents);
  // Written beside `out` and renamed over it, so a failure leaves no half archive.
  // Throws std::runtime_error naming the file and libzip's reason.
  void write(const std::filesystem::path& out) const;

 private:
  std::map<std::string, std::string> entries_;  // name -> contents, alive until zip_close reads them
};

}  // namespace bondsim::cli
