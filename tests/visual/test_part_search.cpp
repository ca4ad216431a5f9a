// Parts: the search path (script folder, its parts/, the project's models/parts found by
// walking up, --parts, BONDSIM_PARTS) and its order, NAME.stl before other formats,
// loading with scale, and the errors: a missing part lists every folder searched, an
// unreadable file and a file without triangles are reported at the Part statement.

#include <gtest/gtest.h>

#include "tests/visual/temp_dir.h"
#include "visual/mesh/part_search.h"
#include "geometry/meshfile/write_stl.h"
#include "visual/script/load_script.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::testing;
namespace fs = std::filesystem;

namespace {

// A binary STL box [0,s]^3 through the project's STL writer.
void write_box_stl(const fs::path& p, double s) {
  bondsim::geometry::TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 0}, {0, 0, s}, {s, 0, s}, {s, s, s}, {0, s, s}};
  const std::array<std::array<std::uint32_t, 4>, 6> quads = {
      {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}}};
  for (const auto& q : quads) {
    soup.triangles.push_back({q[0], q[1], q[2]});
    soup.triangles.push_back({q[0], q[2], q[3]});
  }
  fs::create_directories(p.parent_path());
  bondsim::geometry::write_binary_stl(p, soup, "test box");
}

// A one-triangle OBJ, to tell formats apart by triangle count.
const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

bv::Scene load(const fs::path& script, const std::vector<fs::path>& dirs = {}, const std::string& env = "") {
  bv::BuildOptions o;
  o.part_dirs = dirs;
  o.env_parts = env;
  return bv::load_scene(script, o);
}

std::string error_of(const fs::path& script, const std::vector<fs::path>& dirs = {},
                     const std::string& env = "") {
  try {
    load(script, dirs, env);
  } catch (const bv::ScriptError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kOnePart = "Project P;\nPart Box;\nSet P add Box; Render P;\n";

}  // namespace

TEST(PartSearch, FolderOrder) {
  bt::TempDir d;
  const fs::path script = d.write("proj/scripts/deep/s.scn", "");
  const auto path = bv::make_part_search_path(script, {d.path() / "extra1", d.path() / "extra2"},
                                              (d.path() / "env1").string() + "::" + (d.path() / "env2").string());
  // models/parts must exist for the walk up to stop at the project.
  ASSERT_EQ(path.folders.size(), 6u);
  fs::create_directories(d.path() / "proj/models/parts");
  const auto with_project = bv::make_part_search_path(script, {d.path() / "extra1"}, "");
  ASSERT_EQ(with_project.folders.size(), 4u);
  EXPECT_EQ(with_project.folders[0], d.path() / "proj/scripts/deep");
  EXPECT_EQ(with_project.folders[1], d.path() / "proj/scripts/deep/parts");
  EXPECT_EQ(fs::canonical(with_project.folders[2]), fs::canonical(d.path() / "proj/models/parts"));
  EXPECT_EQ(with_project.folders[3], d.path() / "extra1");
  EXPECT_EQ(path.folders[2], d.path() / "extra1");
  EXPECT_EQ(path.folders[4], d.path() / "env1");  // the empty entry of "::" is skipped
  EXPECT_EQ(path.folders[5], d.path() / "env2");
  // A folder named twice is searched once.
  const auto dup = bv::make_part_search_path(script, {d.path() / "proj/scripts/deep/"}, "");
  EXPECT_EQ(dup.folders.size(), 3u);
}

TEST(PartSearch, FirstFolderWithTheFileWinsAndStlBeforeOtherFormats) {
  bt::TempDir d;
  const fs::path script = d.write("proj/scripts/s.scn", kOnePart);
  write_box_stl(d.path() / "proj/models/parts/Box.stl", 3);  // found by walking up
  EXPECT_EQ(fs::canonical(load(script).parts.at(0).path), fs::canonical(d.path() / "proj/models/parts/Box.stl"));
  write_box_stl(d.path() / "proj/scripts/parts/Box.stl", 2);  // <script folder>/parts first
  EXPECT_EQ(load(script).parts.at(0).path, (d.path() / "proj/scripts/parts/Box.stl").string());
  d.write("proj/scripts/Box.obj", kTriangleObj);  // the script's folder before parts/
  bv::Scene s = load(script);
  EXPECT_EQ(s.parts.at(0).path, (d.path() / "proj/scripts/Box.obj").string());
  EXPECT_EQ(s.parts.at(0).triangles, 1u);
  write_box_stl(d.path() / "proj/scripts/Box.STL", 1);  // in one folder, STL beats OBJ
  s = load(script);
  EXPECT_EQ(s.parts.at(0).path, (d.path() / "proj/scripts/Box.STL").string());
  EXPECT_EQ(s.parts.at(0).triangles, 12u);
}

TEST(PartSearch, PartsOptionThenEnvironment) {
  bt::TempDir d;
  const fs::path script = d.write("s.scn", kOnePart);
  write_box_stl(d.path() / "env/Box.stl", 1);
  EXPECT_EQ(load(script, {}, (d.path() / "env").string()).parts.at(0).path, (d.path() / "env/Box.stl").string());
  write_box_stl(d.path() / "opt/Box.stl", 1);
  EXPECT_EQ(load(script, {d.path() / "opt"}, (d.path() / "env").string()).parts.at(0).path,
            (d.path() / "opt/Box.stl").string());
}

TEST(PartSearch, PartIsScaledIntoTheBody) {
  bt::TempDir d;
  const fs::path script = d.write("s.scn", "Project P;\nPart Box scale 1000;\nSet P add Box (shift x 5); Render P;\n");
  write_box_stl(d.path() / "Box.stl", 0.002);  // 2 mm drawn in metres
  const bv::Scene s = load(script);
  ASSERT_EQ(s.bodies[0].meshes.size(), 1u);
  Eigen::Vector3f hi = Eigen::Vector3f::Constant(-1e30f);
  for (const auto& p : s.bodies[0].meshes[0].positions) hi = hi.cwiseMax(p);
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(7, 2, 2), 1e-6f));
  EXPECT_EQ(s.parts.at(0).scale, 1000.0);
  EXPECT_EQ(s.parts.at(0).triangles, 12u);
}

TEST(PartSearch, MissingPartListsEveryFolderSearched) {
  bt::TempDir d;
  const fs::path script = d.write("proj/scripts/s.scn", kOnePart);
  fs::create_directories(d.path() / "proj/models/parts");
  fs::create_directories(d.path() / "opt");
  const std::string project_parts = fs::canonical(d.path() / "proj/models/parts").string();
  const std::string e = error_of(script, {d.path() / "opt"}, (d.path() / "nowhere").string());
  const std::string s = (d.path() / "proj/scripts").string();
  EXPECT_EQ(e, script.string() + ":2:6: error: part 'Box' not found, expected Box.stl (or Box.EXT in "
                                 "another format assimp reads) in a folder of the part search path "
                                 "(--parts DIR, BONDSIM_PARTS)\n"
                                 "  note: searched " + s + "\n"
                                 "  note: searched " + s + "/parts (no such folder)\n"
                                 "  note: searched " + project_parts + "\n"
                                 "  note: searched " + (d.path() / "opt").string() + "\n"
                                 "  note: searched " + (d.path() / "nowhere").string() + " (no such folder)");
}

TEST(PartSearch, UnreadablePartIsReportedAtThePartStatement) {
  bt::TempDir d;
  const fs::path script = d.write("s.scn", kOnePart);
  const fs::path stl = d.write("Box.stl", "this is not an STL file at all, just some words\n");
  const std::string e = error_of(script);
  EXPECT_EQ(e.rfind(script.string() + ":2:6: error: part 'Box' in " + stl.string() + ": assimp cannot read it (", 0), 0u) << e;
  EXPECT_NE(e.find("expected a mesh in a format assimp reads"), std::string::npos) << e;
}

TEST(PartSearch, FileWithoutTrianglesIsNotAMesh) {
  bt::TempDir d;
  const fs::path script = d.write("s.scn", kOnePart);
  const fs::path obj = d.write("Box.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");  // a line only
  const std::string e = error_of(script);
  EXPECT_EQ(e.rfind(script.string() + ":2:6: error: part 'Box' in " + obj.string() + ": ", 0), 0u) << e;
  EXPECT_NE(e.find("expected a triangle mesh"), std::string::npos) << e;
}

TEST(PartSearch, EmptyFileIsNotAMesh) {
  bt::TempDir d;
  const fs::path script = d.write("s.scn", kOnePart);
  const fs::path stl = d.write("Box.stl", "");
  EXPECT_EQ(error_of(script), script.string() + ":2:6: error: part 'Box' in " + stl.string() +
                                  ": empty file (0 bytes), expected a mesh");
}

TEST(PartSearch, ExtensionsAssimpReads) {
  EXPECT_TRUE(bv::mesh_extension_supported("stl"));
  EXPECT_TRUE(bv::mesh_extension_supported("OBJ"));
  EXPECT_TRUE(bv::mesh_extension_supported("ply"));
  EXPECT_FALSE(bv::mesh_extension_supported("txt"));
  EXPECT_FALSE(bv::mesh_extension_supported(""));
}
