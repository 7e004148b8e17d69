#include "bondsim/scene/stl_mesh.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "bondsim/scene/scene_error.h"
#include "file_access.h"
#include "stl_ascii.h"

namespace bondsim::scene {

namespace {

static_assert(std::endian::native == std::endian::little, "STL I/O assumes a little-endian host");

constexpr std::size_t kHeader = 80;
constexpr std::size_t kRecord = 50;

float readFloat(const char* p) {
  float f = 0;
  std::memcpy(&f, p, sizeof f);
  return f;
}

Vec3 readVec(const char* p) {
  return {readFloat(p), readFloat(p + 4), readFloat(p + 8)};
}

Mesh parseBinary(std::string_view bytes, std::uint32_t count, const std::string& source) {
  Mesh mesh;
  mesh.triangles.reserve(count);
  const char* p = bytes.data() + kHeader + 4;
  for (std::uint32_t i = 0; i < count; ++i, p += kRecord) {
    Triangle t{readVec(p), {readVec(p + 12), readVec(p + 24), readVec(p + 36)}};
    for (const Vec3& v : t.vertices) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
        throw SceneError(source, 0,
                         "binary STL triangle " + std::to_string(i) + " has a non-finite vertex");
      }
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

void putFloat(std::string& out, double v) {
  const float f = static_cast<float>(v);
  char b[4];
  std::memcpy(b, &f, 4);
  out.append(b, 4);
}

void putVec(std::string& out, const Vec3& v) {
  putFloat(out, v.x);
  putFloat(out, v.y);
  putFloat(out, v.z);
}

}  // namespace

Mesh parseStl(std::string_view bytes, const std::string& sourceName) {
  if (bytes.size() >= kHeader + 4) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + kHeader, 4);
    // a binary file is recognised by its exact size, even when its header starts with "solid"
    if (bytes.size() == kHeader + 4 + std::size_t{count} * kRecord) {
      return parseBinary(bytes, count, sourceName);
    }
  }
  std::size_t first = 0;
  while (first < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[first]))) ++first;
  if (bytes.substr(first, 5) == "solid") return detail::parseAsciiStl(bytes, sourceName);
  throw SceneError(sourceName, 0,
                   "not an STL file: no 'solid' header and the size (" +
                       std::to_string(bytes.size()) + " bytes) does not fit a binary STL");
}

Mesh readStl(const std::filesystem::path& file) {
  return parseStl(detail::readFileBounded(file, kMaxStlFileBytes, "cannot open STL file"),
                  file.string());
}

std::string binaryStlBytes(const Mesh& mesh, std::string_view header) {
  std::string out(kHeader, '\0');
  std::memcpy(out.data(), header.data(), std::min(header.size(), kHeader));
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  char c[4];
  std::memcpy(c, &count, 4);
  out.append(c, 4);
  out.reserve(out.size() + mesh.triangles.size() * kRecord);
  for (const Triangle& t : mesh.triangles) {
    putVec(out, t.normal);
    for (const Vec3& v : t.vertices) putVec(out, v);
    out.append(2, '\0');  // attribute byte count
  }
  return out;
}

void writeBinaryStl(const Mesh& mesh, const std::filesystem::path& file, std::string_view header) {
  detail::writeFileAtomically(file, binaryStlBytes(mesh, header));
}

Vec3 facetNormal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u{b.x - a.x, b.y - a.y, b.z - a.z};
  const Vec3 v{c.x - a.x, c.y - a.y, c.z - a.z};
  const Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
  const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  if (len == 0.0) return {};
  return {n.x / len, n.y / len, n.z / len};
}

}  // namespace bondsim::scene
