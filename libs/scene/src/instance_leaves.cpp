// InstanceBuilder's leaf elements: bodies (reading STL parts), assemblies, renders, probes
#include <algorithm>

#include "bondsim/scene/body_mesh.h"
#include "bondsim/scene/values.h"
#include "instance_builder.h"
#include "transform_math.h"

namespace bondsim::scene::detail {

namespace {

double number(const Element& e, const char* key, double fallback) {
  const std::string* v = e.attribute(key);
  return v ? parseNumber(*v).value_or(fallback) : fallback;
}

BodyKind kindOf(const std::string& name) {
  if (name == "part") return BodyKind::Part;
  if (name == "cuboid") return BodyKind::Cuboid;
  if (name == "cylinder") return BodyKind::Cylinder;
  if (name == "cone") return BodyKind::Cone;
  if (name == "sphere") return BodyKind::Sphere;
  return BodyKind::Revolution;
}

}  // namespace

void InstanceBuilder::addBody(const Element& e, const Context& ctx, LocalItems& local) {
  BodyNode b;
  b.kind = kindOf(e.name);
  b.id = parseInteger(e.attributeOr("id", "0")).value_or(0);
  b.name = e.attributeOr("name", "");
  b.frame = ctx.frame;
  b.file = ctx.file;
  b.line = e.line;
  b.size = parseVec3(e.attributeOr("size", "1 1 1")).value_or(Vec3{1, 1, 1});
  b.radius = number(e, "radius", 0.0);
  b.height = number(e, "height", 0.0);
  b.resolution = static_cast<int>(parseInteger(e.attributeOr("resolution", "24")).value_or(24));
  const auto points = parseNumberList(e.attributeOr("points", "")).value_or(std::vector<double>{});
  for (std::size_t i = 0; i + 1 < points.size(); i += 2)
    b.profile.push_back({points[i], points[i + 1]});
  if (b.kind == BodyKind::Part) {
    b.scale = number(e, "scale", 1.0);
    b.stlFile = library_.root() / "Parts" / e.attributeOr("file", "");
    if (!std::filesystem::is_regular_file(b.stlFile)) {
      throw SceneError(ctx.file, e.line, "<part>: STL file not found: " + b.stlFile.string());
    }
    if (options_.loadMeshes) {
      try {
        b.mesh = library_.mesh(b.stlFile);
      } catch (const SceneError& err) {
        throw SceneError(ctx.file, e.line, std::string("<part>: cannot read STL: ") + err.what());
      }
      if (b.mesh->triangles.empty()) {
        throw SceneError(ctx.file, e.line,
                         "<part>: STL file has no triangles: " + b.stlFile.string());
      }
    }
  }
  if (const long long triangles = bodyTriangleCount(b);
      b.kind != BodyKind::Part && triangles > kMaxPrimitiveTriangles) {
    throw SceneError(ctx.file, e.line,
                     "<" + e.name + ">: " + std::to_string(triangles) + " triangles (resolution " +
                         std::to_string(b.resolution) +
                         (b.kind == BodyKind::Revolution
                              ? ", " + std::to_string(b.profile.size()) + " profile points"
                              : std::string()) +
                         ") are over the limit of " + std::to_string(kMaxPrimitiveTriangles) +
                         " for one primitive");
  }
  out_.bodies.push_back(std::move(b));
  const int index = static_cast<int>(out_.bodies.size() - 1);
  const BodyNode& stored = out_.bodies.back();
  local.items[stored.id] = {VisualItem{index, identityTransform()}};
  local.labels[stored.id] = stored.name.empty() ? e.name + std::to_string(stored.id) : stored.name;
}

void InstanceBuilder::addAssembly(const Element& assembly, const std::string& file,
                                  LocalItems& local) {
  const Transform t = transformListOf(assembly);
  std::vector<VisualItem> items;
  long long weight = 0;
  for (double r :
       parseNumberList(assembly.attributeOr("ref", "")).value_or(std::vector<double>{})) {
    for (const VisualItem& item : local.items[static_cast<long long>(r)]) {
      items.push_back({item.body, multiply(t, item.offset)});
      // nested assemblies multiply: each item draws at least one triangle
      weight +=
          std::max(1LL, bodyTriangleCount(out_.bodies.at(static_cast<std::size_t>(item.body))));
      if (weight > kMaxSceneTriangles) {
        throw SceneError(file, assembly.line,
                         "<assembly>: its bodies make more than the budget of " +
                             std::to_string(kMaxSceneTriangles) + " triangles for one scene");
      }
    }
  }
  const long long id = parseInteger(assembly.attributeOr("id", "0")).value_or(0);
  local.items[id] = std::move(items);
  local.labels[id] = assembly.attributeOr("name", "assembly" + std::to_string(id));
}

void InstanceBuilder::addRender(const Element& render, const Context& ctx,
                                const LocalItems& local) {
  const long long ref = parseInteger(render.attributeOr("ref", "0")).value_or(0);
  VisualNode v;
  v.label = ctx.framePath + "/" + local.labels.at(ref);
  v.frame = ctx.frame;
  v.colour = parseColour(render.attributeOr("color", "lightgray")).value_or(Colour{});
  v.opacity = parseNumber(render.attributeOr("opacity", "1")).value_or(1.0);
  v.items = local.items.at(ref);
  for (const VisualItem& item : v.items) {
    triangles_ += bodyTriangleCount(out_.bodies.at(static_cast<std::size_t>(item.body)));
  }
  if (triangles_ > kMaxSceneTriangles) {
    throw SceneError(ctx.file, render.line,
                     "<render>: with it the scene draws " + std::to_string(triangles_) +
                         " triangles, over the budget of " + std::to_string(kMaxSceneTriangles) +
                         " for one scene");
  }
  v.file = ctx.file;
  v.line = render.line;
  out_.visuals.push_back(std::move(v));
}

void InstanceBuilder::addProbe(const Element& probe, const Context& ctx) {
  ProbeNode p;
  p.path = ctx.instancePath + "/" + probe.attributeOr("name", "");
  claimPath(p.path, ctx.file, probe);
  p.frame = ctx.frame;
  p.position = parseVec3(probe.attributeOr("position", "0 0 0")).value_or(Vec3{});
  p.file = ctx.file;
  p.line = probe.line;
  out_.probes.push_back(std::move(p));
}

}  // namespace bondsim::scene::detail
