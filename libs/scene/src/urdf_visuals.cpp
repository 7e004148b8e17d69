#include "urdf_visuals.h"

#include <charconv>
#include <cmath>

#include "bondsim/scene/attribute_spec.h"
#include "bondsim/scene/values.h"
#include "urdf_pose.h"

namespace bondsim::scene::detail {

namespace {

// the shortest text that reads back as the same float (URDF colours are floats)
std::string floatText(float v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

bool positive(double v) {
  return std::isfinite(v) && v > 0;
}

struct VisualContext {
  const urdf::Link& link;
  const UrdfSource& source;
  std::string where;  // "<link name="...">: <visual> N"
  [[noreturn]] void fail(const std::string& message) const {
    source.fail(source.linkLine(link.name), where + ": " + message);
  }
};

// the body element of one visual's geometry
std::unique_ptr<Element> bodyOf(const urdf::Geometry& g, const VisualContext& at,
                                UrdfMeshes& meshes) {
  auto body = std::make_unique<Element>();
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& d = static_cast<const urdf::Box&>(g).dim;
      if (!positive(d.x) || !positive(d.y) || !positive(d.z)) {
        at.fail("<box size> must be three positive finite numbers");
      }
      body->name = "cuboid";
      body->setAttribute("size", formatVec3({d.x, d.y, d.z}));
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      if (!positive(c.radius) || !positive(c.length)) {
        at.fail("<cylinder> radius and length must be positive finite numbers");
      }
      body->name = "cylinder";
      body->setAttribute("radius", formatNumber(c.radius));
      body->setAttribute("height", formatNumber(c.length));
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      if (!positive(s.radius)) at.fail("<sphere radius> must be a positive finite number");
      body->name = "sphere";
      body->setAttribute("radius", formatNumber(s.radius));
      break;
    }
    case urdf::Geometry::MESH: {
      const MeshPart part = meshes.part(static_cast<const urdf::Mesh&>(g), at.link.name);
      body->name = "part";
      body->setAttribute("file", part.file);
      if (part.scale != 1.0) body->setAttribute("scale", formatNumber(part.scale));
      break;
    }
    default:
      at.fail("unknown geometry type");
  }
  return body;
}

// the colour of a visual's material: its own, or the robot's material of that name
urdf::MaterialConstSharedPtr materialOf(const urdf::Visual& v, const urdf::ModelInterface& m) {
  if (v.material) return v.material;
  return v.material_name.empty() ? nullptr : m.getMaterial(v.material_name);
}

}  // namespace

void appendVisuals(Element& frame, const urdf::Link& link, const urdf::ModelInterface& model,
                   const UrdfSource& source, UrdfMeshes& meshes, long long& nextId) {
  std::vector<urdf::VisualSharedPtr> visuals = link.visual_array;
  if (visuals.empty() && link.visual) visuals.push_back(link.visual);
  const AttributeSpec nameSpec{"name", ValueType::Name, false, {}, {}, {}};
  for (std::size_t i = 0; i < visuals.size(); ++i) {
    const urdf::Visual& v = *visuals[i];
    const VisualContext at{link, source,
                           "<link name=\"" + link.name + "\">: <visual> " + std::to_string(i + 1)};
    if (!v.geometry) at.fail("has no geometry");
    const urdf::Pose& o = v.origin;
    if (!std::isfinite(o.position.x) || !std::isfinite(o.position.y) ||
        !std::isfinite(o.position.z) || !std::isfinite(o.rotation.x) ||
        !std::isfinite(o.rotation.y) || !std::isfinite(o.rotation.z) ||
        !std::isfinite(o.rotation.w)) {
      at.fail("<origin> has a value that is not a finite number");
    }
    std::unique_ptr<Element> body = bodyOf(*v.geometry, at, meshes);
    const long long bodyId = nextId++;
    // the link's name; with several visuals, the visual's own name (or its number) after it
    std::string label = link.name;
    if (visuals.size() > 1) {
      label += "_" + (nameSpec.validate(v.name).empty() ? v.name : std::to_string(i + 1));
    }
    body->attributes.insert(body->attributes.begin(),
                            {{"id", std::to_string(bodyId)}, {"name", label}});
    frame.appendChild(std::move(body));
    long long shown = bodyId;
    auto assembly = std::make_unique<Element>("assembly");
    if (appendPose(*assembly, o)) {
      shown = nextId++;
      assembly->attributes = {{"id", std::to_string(shown)}, {"ref", std::to_string(bodyId)}};
      frame.appendChild(std::move(assembly));
    }
    Element& render = frame.appendChild("render");
    render.setAttribute("ref", std::to_string(shown));
    if (const auto material = materialOf(v, model)) {
      const urdf::Color& c = material->color;
      for (float x : {c.r, c.g, c.b, c.a}) {
        if (!std::isfinite(x) || x < 0 || x > 1) {
          at.fail("material '" + material->name + "': rgba must be four numbers in 0..1");
        }
      }
      if (material->texture_filename.empty() || c.r != 0 || c.g != 0 || c.b != 0) {
        render.setAttribute("color", floatText(c.r) + " " + floatText(c.g) + " " + floatText(c.b));
        if (c.a < 1) render.setAttribute("opacity", floatText(c.a));
      }
    }
  }
}

}  // namespace bondsim::scene::detail
