// triangle meshes and the STL file format (ASCII and binary), without any renderer
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "bondsim/scene/geometry_types.h"

namespace bondsim::scene {

/// one triangle: facet normal and three corners (counter-clockwise seen from outside)
struct Triangle {
  Vec3 normal;                   ///< unit facet normal as stored (may be zero in files)
  std::array<Vec3, 3> vertices;  ///< corners in file units
};

/// a triangle soup as read from or written to an STL file
struct Mesh {
  std::vector<Triangle> triangles;  ///< in file order
};

/// the largest STL file read, bytes (256 MiB, about 5 million binary triangles): a larger (or
/// endless) file is refused while reading, before it is all in memory
inline constexpr std::size_t kMaxStlFileBytes = 256u * 1024u * 1024u;

/// reads an ASCII or binary STL file; throws SceneError naming the file (and line for ASCII)
Mesh readStl(const std::filesystem::path& file);
/// parses STL bytes; `sourceName` names them in errors; throws SceneError
Mesh parseStl(std::string_view bytes, const std::string& sourceName);
/// the binary STL bytes of `mesh` (80-byte header from `header`, float32 little endian)
std::string binaryStlBytes(const Mesh& mesh, std::string_view header);
/// writes `mesh` as binary STL atomically; throws SceneError naming the file
void writeBinaryStl(const Mesh& mesh, const std::filesystem::path& file, std::string_view header);
/// the facet normal of corners a, b, c by the right-hand rule (zero when degenerate)
Vec3 facetNormal(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace bondsim::scene
