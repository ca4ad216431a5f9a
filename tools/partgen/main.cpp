// bondsim-partgen OUTDIR: writes the project's part meshes (models/parts/*.stl).
// Each part is checked closed and outward-facing before it is written; its volume is
// reported on stderr.  Regenerate the shipped parts with `bondsim-partgen models/parts`.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <set>
#include <system_error>
#include <string>
#include <vector>

#include "geometry/mass/mesh_mass_properties.h"
#include "geometry/meshfile/write_stl.h"
#include "tools/partgen/part_catalog.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using bondsim::partgen::part_catalog;

  CLI::App app{"Generates the project's part meshes as binary STL files (millimetres)."};
  std::string out_dir;
  std::vector<std::string> only;
  bool list = false;
  app.add_option("OUTDIR", out_dir, "folder to write NAME.stl into (created if missing)");
  app.add_option("--only", only, "write only this part (repeatable)")->allow_extra_args(false)->delimiter(',');
  app.add_flag("--list", list, "list the parts and exit");
  CLI11_PARSE(app, argc, argv);

  if (list) {
    for (const auto& p : part_catalog()) std::cout << p.name << "  " << p.summary << "\n";
    return 0;
  }
  if (out_dir.empty()) {
    std::cerr << "bondsim-partgen: error: no OUTDIR given, expected a folder (e.g. models/parts)\n";
    return 2;
  }
  std::set<std::string> wanted(only.begin(), only.end());
  for (const auto& name : wanted) {
    bool known = false;
    for (const auto& p : part_catalog()) known = known || p.name == name;
    if (!known) {
      std::cerr << "bondsim-partgen: error: unknown part '" << name
                << "', expected one of --list\n";
      return 2;
    }
  }
  std::error_code ec;
  if (fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec)) {
    std::cerr << "bondsim-partgen: " << out_dir << ": error: not a folder, expected a folder to write the parts into\n";
    return 1;
  }
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << "bondsim-partgen: " << out_dir << ": error: cannot create the folder (" << ec.message()
              << "), expected a writable place\n";
    return 1;
  }
  try {
    for (const auto& part : part_catalog()) {
      if (!wanted.empty() && !wanted.contains(part.name)) continue;
      const auto soup = part.build();
      // Unit density: the volume is what matters; refuse to ship an open mesh.
      const auto props = bondsim::geometry::mass_properties(soup, 1.0);
      const fs::path file = fs::path(out_dir) / (part.name + ".stl");
      bondsim::geometry::write_binary_stl(file, soup, part.name);
      std::fprintf(stderr, "bondsim-partgen: %s: %zu triangles, volume %.1f cm^3\n",
                   file.string().c_str(), soup.triangle_count(), props.volume / 1000.0);
    }
  } catch (const std::exception& e) {
    std::cerr << "bondsim-partgen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
