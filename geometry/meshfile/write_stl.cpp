#include "geometry/meshfile/write_stl.h"

#include <bit>
#include <cstdint>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace bondsim::geometry {
namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void put_f32(std::string& out, float f) { put_u32(out, std::bit_cast<std::uint32_t>(f)); }

Eigen::Vector3f facet_normal(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                             const Eigen::Vector3f& c) {
  const Eigen::Vector3f n = (b - a).cross(c - a);
  const float len = n.norm();
  return len > 0.0f ? Eigen::Vector3f(n / len) : Eigen::Vector3f::Zero();
}

std::string encode(const TriangleSoup& soup, const std::string& name, const std::string& where) {
  if (soup.triangles.size() > 0xffffffffu) {
    throw MeshFileError(where, "too many triangles for STL, expected at most 2^32-1");
  }
  std::string out;
  out.reserve(84 + 50 * soup.triangles.size());
  // 80-byte header: never "solid..." (that marks ASCII STL); padded with spaces.
  std::string header = "bondsim part " + name;
  header.resize(80, ' ');
  out += header;
  put_u32(out, static_cast<std::uint32_t>(soup.triangles.size()));
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    Eigen::Vector3f corner[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = soup.triangles[t][static_cast<std::size_t>(k)];
      if (i >= soup.positions.size()) {
        throw MeshFileError(where, "triangle " + std::to_string(t) + " refers to vertex " +
                                       std::to_string(i) + ", expected an index below " +
                                       std::to_string(soup.positions.size()));
      }
      corner[k] = soup.positions[i].cast<float>();
    }
    const Eigen::Vector3f n = facet_normal(corner[0], corner[1], corner[2]);
    for (int k = 0; k < 3; ++k) put_f32(out, n[k]);
    for (const auto& c : corner) {
      for (int k = 0; k < 3; ++k) put_f32(out, c[k]);
    }
    out.push_back('\0');  // attribute byte count: 0
    out.push_back('\0');
  }
  return out;
}

}  // namespace

void write_binary_stl(const std::filesystem::path& path, const TriangleSoup& soup,
                      const std::string& name) {
  const std::string where = path.string();
  const std::string bytes = encode(soup, name, where);
  std::filesystem::path temp = path;
  temp += ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw MeshFileError(where, "cannot create '" + temp.string() + "' (" +
                                     std::strerror(errno) + "), expected a writable folder");
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      throw MeshFileError(where, "writing '" + temp.string() + "' failed (" +
                                     std::strerror(errno) + "), expected room on the disk");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(temp, ec);
    throw MeshFileError(where, "cannot rename the temporary file into place (" + reason +
                                   "), expected a writable destination");
  }
}

}  // namespace bondsim::geometry
