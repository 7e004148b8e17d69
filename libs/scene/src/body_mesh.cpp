#include "bondsim/scene/body_mesh.h"

#include <cmath>
#include <numbers>

namespace bondsim::scene {

namespace {

void addTriangle(Mesh& m, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = facetNormal(a, b, c);
  if (n == Vec3{}) return;  // degenerate, e.g. on the axis of revolution
  m.triangles.push_back({n, {a, b, c}});
}

// the (r, z) polyline revolved about z; bottom-to-top profiles get outward normals
void revolve(Mesh& m, const std::vector<std::array<double, 2>>& profile, int segments) {
  const double step = 2.0 * std::numbers::pi / segments;
  for (int k = 0; k < segments; ++k) {
    const int k1 = (k + 1) % segments;  // the seam closes exactly
    const double c0 = std::cos(k * step), s0 = std::sin(k * step);
    const double c1 = std::cos(k1 * step), s1 = std::sin(k1 * step);
    for (std::size_t j = 0; j + 1 < profile.size(); ++j) {
      const auto& p = profile[j];
      const auto& q = profile[j + 1];
      const Vec3 a{p[0] * c0, p[0] * s0, p[1]}, b{p[0] * c1, p[0] * s1, p[1]};
      const Vec3 c{q[0] * c1, q[0] * s1, q[1]}, d{q[0] * c0, q[0] * s0, q[1]};
      addTriangle(m, a, b, c);
      addTriangle(m, a, c, d);
    }
  }
}

void cuboid(Mesh& m, const Vec3& size) {
  const double x = size.x / 2, y = size.y / 2, z = size.z / 2;
  const Vec3 v[8] = {{-x, -y, -z}, {x, -y, -z}, {x, y, -z}, {-x, y, -z},
                     {-x, -y, z},  {x, -y, z},  {x, y, z},  {-x, y, z}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : faces) {
    addTriangle(m, v[f[0]], v[f[1]], v[f[2]]);
    addTriangle(m, v[f[0]], v[f[2]], v[f[3]]);
  }
}

}  // namespace

long long bodyTriangleCount(const BodyNode& body) {
  const long long n = std::max(3, body.resolution);
  switch (body.kind) {
    case BodyKind::Part:
      return body.mesh ? static_cast<long long>(body.mesh->triangles.size()) : 0;
    case BodyKind::Cuboid:
      return 12;
    case BodyKind::Cylinder:
      return 2 * n * 3;
    case BodyKind::Cone:
      return 2 * n * 2;
    case BodyKind::Sphere:
      return 2 * n * std::max(2LL, n / 2);
    case BodyKind::Revolution:
      return body.profile.empty() ? 0 : 2 * n * static_cast<long long>(body.profile.size() - 1);
  }
  return 0;
}

Mesh bodyMesh(const BodyNode& body) {
  Mesh m;
  const int n = std::max(3, body.resolution);
  const double r = body.radius, h = body.height / 2;
  switch (body.kind) {
    case BodyKind::Part:
      if (body.mesh) {
        m = *body.mesh;
        for (auto& t : m.triangles) {
          for (auto& p : t.vertices) p = {p.x * body.scale, p.y * body.scale, p.z * body.scale};
        }
      }
      break;
    case BodyKind::Cuboid:
      cuboid(m, body.size);
      break;
    case BodyKind::Cylinder:
      revolve(m, {{0, -h}, {r, -h}, {r, h}, {0, h}}, n);
      break;
    case BodyKind::Cone:
      revolve(m, {{0, -h}, {r, -h}, {0, h}}, n);
      break;
    case BodyKind::Sphere: {
      std::vector<std::array<double, 2>> arc;
      const int rings = std::max(2, n / 2);
      for (int i = 0; i <= rings; ++i) {
        const double a = std::numbers::pi * i / rings;
        arc.push_back({i == 0 || i == rings ? 0.0 : r * std::sin(a), -r * std::cos(a)});
      }
      revolve(m, arc, n);
      break;
    }
    case BodyKind::Revolution:
      revolve(m, body.profile, n);
      break;
  }
  return m;
}

}  // namespace bondsim::scene
