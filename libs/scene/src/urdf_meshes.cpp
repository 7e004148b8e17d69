#include "urdf_meshes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "bondsim/scene/scene_error.h"
#include "bondsim/scene/stl_mesh.h"
#include "bondsim/scene/values.h"

namespace bondsim::scene::detail {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// a part file name of letters, digits, '_', '-' and '.'
std::string safeFileName(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  }
  return out.empty() || out.front() == '.' ? "mesh" + out : out;
}

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// the mesh with every vertex multiplied by `s` component-wise; a mirroring scale keeps the
// triangles facing outwards by swapping two corners
Mesh scaled(const Mesh& mesh, const urdf::Vector3& s) {
  Mesh out = mesh;
  const bool mirrored = s.x * s.y * s.z < 0;
  for (Triangle& t : out.triangles) {
    for (Vec3& v : t.vertices) v = {v.x * s.x, v.y * s.y, v.z * s.z};
    if (mirrored) std::swap(t.vertices[1], t.vertices[2]);
    t.normal = facetNormal(t.vertices[0], t.vertices[1], t.vertices[2]);
  }
  return out;
}

}  // namespace

UrdfMeshes::UrdfMeshes(const UrdfSource& source, std::vector<fs::path> packagePaths,
                       std::string modelName)
    : source_(source), packagePaths_(std::move(packagePaths)), modelName_(std::move(modelName)) {}

fs::path UrdfMeshes::resolve(const std::string& uri, const std::string& where) const {
  const fs::path urdfDir = fs::absolute(source_.file).parent_path();
  const std::string packageScheme = "package://", fileScheme = "file://";
  if (uri.rfind(fileScheme, 0) == 0) return fs::path(uri.substr(fileScheme.size()));
  if (uri.rfind(packageScheme, 0) != 0) {
    if (uri.find("://") != std::string::npos) {
      throw SceneError(
          source_.file, 0,
          where + ": mesh URI '" + uri + "' has a scheme other than package:// or file://");
    }
    return fs::path(uri).is_absolute() ? fs::path(uri) : urdfDir / uri;
  }
  const std::string rest = uri.substr(packageScheme.size());
  const std::size_t slash = rest.find('/');
  const std::string package = rest.substr(0, slash);
  const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  std::vector<fs::path> candidates;
  for (const fs::path& dir : packagePaths_) {
    candidates.push_back(dir / package / inside);
    fs::path named = fs::absolute(dir).lexically_normal();
    if (!named.has_filename()) named = named.parent_path();  // "DIR/"
    if (named.filename() == package) {
      candidates.push_back(dir / inside);
    }
  }
  // the ROS layout: the URDF lives somewhere inside the package folder
  for (fs::path dir = urdfDir; dir.has_relative_path(); dir = dir.parent_path()) {
    if (dir.filename() == package) candidates.push_back(dir / inside);
  }
  for (const fs::path& c : candidates) {
    if (fs::is_regular_file(c)) return c;
  }
  std::string searched;
  for (const fs::path& dir : packagePaths_)
    searched += (searched.empty() ? "" : ", ") + dir.string();
  throw SceneError(
      source_.file, 0,
      where + ": cannot resolve '" + uri + "': package '" + package +
          "' was not found in the package paths (" +
          (searched.empty() ? std::string("none given; use --package-path DIR") : searched) +
          ") nor as a folder around the URDF");
}

std::string UrdfMeshes::freeName(const fs::path& source) {
  const std::string stem = safeFileName(source.stem().string());
  std::string name = stem + ".stl";
  for (int n = 2;
       std::any_of(files_.begin(), files_.end(),
                   [&](const ImportedMesh& m) { return m.part == modelName_ + "/" + name; });
       ++n) {
    name = stem + "_" + std::to_string(n) + ".stl";
  }
  return modelName_ + "/" + name;
}

MeshPart UrdfMeshes::part(const urdf::Mesh& mesh, const std::string& linkName) {
  const int line = source_.linkLine(linkName);
  const std::string where =
      "<link name=\"" + linkName + "\">: <mesh filename=\"" + mesh.filename + "\">";
  const urdf::Vector3& s = mesh.scale;
  if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z) || s.x == 0 || s.y == 0 ||
      s.z == 0) {
    source_.fail(line, where + ": scale must be three finite non-zero numbers");
  }
  fs::path file;
  try {
    file = resolve(mesh.filename, where);
  } catch (const SceneError& e) {
    source_.fail(line, e.message());
  }
  const std::string ext = lower(file.extension().string());
  if (ext != ".stl") {
    source_.fail(line, where + ": only STL meshes can be imported, not '" + ext +
                           "' files; convert the mesh to STL (binary or ASCII)");
  }
  if (!fs::is_regular_file(file)) {
    source_.fail(line, where + ": mesh file not found: " + file.string());
  }
  const bool uniform = s.x == s.y && s.y == s.z && s.x > 0;
  const std::string key =
      (uniform ? "1" : formatNumber(s.x) + " " + formatNumber(s.y) + " " + formatNumber(s.z)) +
      "|" + fs::absolute(file).lexically_normal().string();
  if (auto it = done_.find(key); it != done_.end()) {
    return {it->second.file, uniform ? s.x : 1.0};
  }
  std::string bytes = readBytes(file);
  Mesh parsed;
  try {
    parsed = parseStl(bytes, file.string());
  } catch (const SceneError& e) {
    source_.fail(line, where + ": not a readable STL file: " + e.what());
  }
  if (parsed.triangles.empty()) source_.fail(line, where + ": the STL file has no triangles");
  if (!uniform) bytes = binaryStlBytes(scaled(parsed, s), "scaled on URDF import");
  const MeshPart out{freeName(file), 1.0};
  done_.emplace(key, out);
  files_.push_back({out.file, std::move(bytes), file});
  return {out.file, uniform ? s.x : 1.0};
}

}  // namespace bondsim::scene::detail
