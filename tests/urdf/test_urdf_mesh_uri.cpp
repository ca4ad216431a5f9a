// Where mesh URIs point: --package folders first, then $ROS_PACKAGE_PATH's, then the
// URDF's folder for relative paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bondsim/importers/urdf/mesh_uri.h"

namespace fs = std::filesystem;
using namespace bondsim::importers::urdf;

namespace {

fs::path touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "solid x\nendsolid x\n";
  return p;
}

}  // namespace

TEST(UrdfMeshUri, PackageOptionThenRosPackagePathThenRelative) {
  const fs::path root = fs::temp_directory_path() / ("urdf_mesh_uri_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path in_ros = touch(root / "ros" / "kit" / "meshes" / "a.stl");
  const fs::path named_folder = touch(root / "elsewhere" / "kit" / "meshes" / "b.stl");
  const fs::path given = touch(root / "given" / "meshes" / "a.stl");
  const fs::path relative = touch(root / "robot" / "meshes" / "c.obj");
  MeshSearch search{root / "robot", {}, split_search_path(":" + (root / "ros").string() + "::" +
                                                          (root / "elsewhere" / "kit").string())};
  ASSERT_EQ(search.ros_package_path.size(), 2u);
  const bondsim::SourceLoc here{"r.urdf", 3, 5};
  EXPECT_EQ(resolve_mesh("package://kit/meshes/a.stl", search, here), in_ros);
  // A $ROS_PACKAGE_PATH folder that is itself the package.
  EXPECT_EQ(resolve_mesh("package://kit/meshes/b.stl", search, here), named_folder);
  search.packages = {{"kit", root / "given"}};
  EXPECT_EQ(resolve_mesh("package://kit/meshes/a.stl", search, here), given);
  EXPECT_EQ(resolve_mesh("meshes/c.obj", search, here), relative);
  EXPECT_EQ(resolve_mesh("file://" + relative.string(), search, here), relative);
  EXPECT_THROW(resolve_mesh("http://example/x.stl", search, here), bondsim::SourceError);
  EXPECT_EQ(parse_package_option("kit=/a/b=c").folder, fs::path("/a/b=c"));
  EXPECT_THROW(parse_package_option("kit"), std::invalid_argument);
  fs::remove_all(root);
}
