// Reading meshes through assimp and writing binary STL: round trip, determinism,
// winding kept, vertices welded, other formats read, and every error names the file.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>
#include <string>

#include "geometry/meshfile/read_mesh.h"
#include "geometry/meshfile/write_stl.h"

namespace fs = std::filesystem;
using bondsim::geometry::MeshFileError;
using bondsim::geometry::read_mesh;
using bondsim::geometry::TriangleSoup;
using bondsim::geometry::write_binary_stl;

namespace {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            (std::string("bondsim_meshfile_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A unit-ish box, 12 outward triangles on 8 shared corners; coordinates not exactly
// representable in float (0.1) so that the float rounding of STL shows.
TriangleSoup box_soup() {
  TriangleSoup s;
  const double x0 = 0.1, x1 = 2.0, y0 = -1.0, y1 = 3.5, z0 = 0.0, z1 = 1.25;
  s.positions = {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0},
                 {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}};
  s.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return s;
}

// What a double becomes through an STL file's single-precision field.
double through_float(double v) { return static_cast<double>(static_cast<float>(v)); }

void expect_error_mentions(const fs::path& p, const std::string& fragment) {
  try {
    (void)read_mesh(p);
    FAIL() << "no error for " << p;
  } catch (const MeshFileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(p.string() + ": error: ", 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

}  // namespace

TEST(MeshFile, BinaryStlRoundTripKeepsCornersWindingAndWeldsVertices) {
  TempDir dir;
  const TriangleSoup box = box_soup();
  const fs::path file = dir.path() / "box.stl";
  write_binary_stl(file, box, "box");
  const TriangleSoup back = read_mesh(file);
  EXPECT_EQ(back.source, file.string());
  ASSERT_EQ(back.triangle_count(), box.triangle_count());
  EXPECT_EQ(back.positions.size(), 8u);  // STL repeats corners; the reader welds them
  for (std::size_t t = 0; t < box.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      // Same corner in the same place of the same triangle: winding is kept.  STL
      // stores single precision, so the exact expectation is the float-rounded corner.
      const Eigen::Vector3d& got = back.positions[back.triangles[t][k]];
      const Eigen::Vector3d& put = box.positions[box.triangles[t][k]];
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(got[c], through_float(put[c])) << "triangle " << t << " corner " << k;
      }
    }
  }
}

TEST(MeshFile, BinaryStlLayoutIsTheStandardOneAndDeterministic) {
  TempDir dir;
  const TriangleSoup box = box_soup();
  write_binary_stl(dir.path() / "a.stl", box, "box");
  write_binary_stl(dir.path() / "b.stl", box, "box");
  const std::string a = read_bytes(dir.path() / "a.stl");
  EXPECT_EQ(a, read_bytes(dir.path() / "b.stl"));
  ASSERT_EQ(a.size(), 84u + 50u * 12u);
  EXPECT_NE(a.rfind("solid", 0), 0u);  // would mark ASCII STL to readers
  std::uint32_t count = 0;
  std::memcpy(&count, a.data() + 80, 4);  // little-endian on this platform
  EXPECT_EQ(count, 12u);
  // First facet's normal: triangle (0, 2, 1) is the bottom face, normal -z.
  float n[3];
  std::memcpy(n, a.data() + 84, 12);
  EXPECT_EQ(n[0], 0.0f);
  EXPECT_EQ(n[1], 0.0f);
  EXPECT_EQ(n[2], -1.0f);
  EXPECT_FALSE(fs::exists(dir.path() / "a.stl.tmp"));  // renamed into place
}

TEST(MeshFile, WriteIntoMissingFolderFailsNamingTheFile) {
  TempDir dir;
  const fs::path file = dir.path() / "no" / "such" / "dir" / "x.stl";
  try {
    write_binary_stl(file, box_soup(), "x");
    FAIL() << "no error";
  } catch (const MeshFileError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": error: cannot create"), std::string::npos)
        << e.what();
  }
}

TEST(MeshFile, WriteRejectsAnIndexBeyondThePositions) {
  TempDir dir;
  TriangleSoup bad = box_soup();
  bad.triangles[3][1] = 99;
  EXPECT_THROW(write_binary_stl(dir.path() / "bad.stl", bad, "bad"), MeshFileError);
  EXPECT_FALSE(fs::exists(dir.path() / "bad.stl"));
}

TEST(MeshFile, AsciiStlObjAndPlyAreRead) {
  TempDir dir;
  // One quad in each format, counter-clockwise seen from +z; triangulated to two.
  write_text(dir.path() / "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  write_text(dir.path() / "quad.ply",
             "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
             "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  write_text(dir.path() / "quad.stl",
             "solid quad\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
             "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\n"
             "vertex 0 1 0\nendloop\nendfacet\nendsolid quad\n");
  for (const char* name : {"quad.obj", "quad.ply", "quad.stl"}) {
    const TriangleSoup s = read_mesh(dir.path() / name);
    ASSERT_EQ(s.triangle_count(), 2u) << name;
    EXPECT_EQ(s.positions.size(), 4u) << name;
    double area_z = 0.0;  // signed: positive only if the winding stayed counter-clockwise
    for (const auto& t : s.triangles) {
      area_z += 0.5 * (s.positions[t[1]] - s.positions[t[0]])
                          .cross(s.positions[t[2]] - s.positions[t[0]])
                          .z();
    }
    EXPECT_DOUBLE_EQ(area_z, 1.0) << name;
  }
}

TEST(MeshFile, MissingFileIsReported) {
  TempDir dir;
  expect_error_mentions(dir.path() / "nothing.stl", "no such file");
}

TEST(MeshFile, FolderIsNotAMeshFile) {
  TempDir dir;
  expect_error_mentions(dir.path(), "not a regular file");
}

TEST(MeshFile, EmptyFileIsReported) {
  TempDir dir;
  write_text(dir.path() / "empty.stl", "");
  expect_error_mentions(dir.path() / "empty.stl", "empty file");
}

TEST(MeshFile, GarbageBytesAreReported) {
  TempDir dir;
  std::string junk(1000, '\0');
  std::uint32_t x = 12345;
  for (auto& c : junk) {  // a fixed xorshift sequence: the same junk every run
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    c = static_cast<char>(x & 0xffu);
  }
  write_text(dir.path() / "junk.stl", junk);
  expect_error_mentions(dir.path() / "junk.stl", "assimp cannot read it");
}

TEST(MeshFile, TextFileIsReported) {
  TempDir dir;
  write_text(dir.path() / "notes.txt", "These are not the vertices you are looking for.\n");
  expect_error_mentions(dir.path() / "notes.txt", "expected a mesh");
}

TEST(MeshFile, ObjWithoutFacesHasNoTriangles) {
  TempDir dir;
  write_text(dir.path() / "points.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2\nl 2 3\n");
  expect_error_mentions(dir.path() / "points.obj", "expected a");
}

TEST(MeshFile, MirroringNodeTransformKeepsOutsideOutside) {
  // A COLLADA scene whose node mirrors x: the triangle (0,0,0) (1,0,0) (0,1,0) faces +z
  // in the mesh; mirrored, its corners are reversed in order, which would make it face
  // -z, but a mirrored solid's faces keep facing out: the reader swaps two corners back.
  TempDir dir;
  write_text(dir.path() / "mirror.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="tri"><mesh>
    <source id="pos"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n">
    <matrix>-1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url="#tri"/>
  </node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)");
  const TriangleSoup s = read_mesh(dir.path() / "mirror.dae");
  ASSERT_EQ(s.triangle_count(), 1u);
  const auto& t = s.triangles[0];
  const Eigen::Vector3d n =
      (s.positions[t[1]] - s.positions[t[0]]).cross(s.positions[t[2]] - s.positions[t[0]]);
  EXPECT_EQ(n, Eigen::Vector3d(0, 0, 1));
  double min_x = 0.0;
  for (const auto& p : s.positions) min_x = std::min(min_x, p.x());
  EXPECT_EQ(min_x, -1.0);  // the corner (1, 0, 0) was mirrored to (-1, 0, 0)
}
