#include "schema_table.h"

namespace bondsim::scene::detail {

namespace {

AttributeSpec req(std::string name, ValueType type, std::string description) {
  return {std::move(name), type, true, {}, {}, std::move(description)};
}

AttributeSpec opt(std::string name, ValueType type, std::string dflt, std::string description) {
  return {std::move(name), type, false, std::move(dflt), {}, std::move(description)};
}

const std::vector<std::string> kBodies{"part", "cuboid", "cylinder",
                                       "cone", "sphere", "revolution"};

// children of anything that carries a link frame: a robot/object/tool root or a joint
std::vector<ChildRule> frameContent(bool withLink) {
  std::vector<ChildRule> out;
  if (withLink) out.push_back({"link", 1, true});
  for (const auto& b : kBodies) out.push_back({b, 0, false});
  for (const char* n : {"assembly", "render", "probe", "joint", "object", "tool"})
    out.push_back({n, 0, false});
  return out;
}

std::vector<ChildRule> transformList() {
  return {{"translate", 0, false}, {"rotate", 0, false}};
}

AttributeSpec resolution() {
  return opt("resolution", ValueType::Resolution, "24", "facets around the circumference");
}

ElementSpec body(std::string name, std::string description, std::vector<AttributeSpec> dims) {
  ElementSpec e{std::move(name), ElementRole::Nested, std::move(description), {}, {}, false};
  e.attributes.push_back(req("id", ValueType::Id, "unique number within the file"));
  e.attributes.push_back(opt("name", ValueType::Name, "", "optional label"));
  for (auto& d : dims) e.attributes.push_back(std::move(d));
  return e;
}

ElementSpec root(std::string name, std::string description, std::vector<ChildRule> children) {
  return {std::move(name),
          ElementRole::Root,
          std::move(description),
          {req("id", ValueType::Id, "machine-generated unique number"),
           req("name", ValueType::Name, "model name; also the file name without .xml")},
          std::move(children),
          false};
}

ElementSpec reference(std::string name, std::string folder) {
  return {std::move(name),
          ElementRole::Nested,
          "an instance of the model file " + folder + "/<name>.xml",
          {req("name", ValueType::Name, "the referenced model's name"),
           opt("instance", ValueType::Name, "", "instance name in paths; defaults to name")},
          {{"base", 1, false}},
          false};
}

}  // namespace

std::vector<ElementSpec> buildSchemaTable() {
  std::vector<ElementSpec> t;
  // roots
  t.push_back(root("robot", "a robot model (Robots/<name>.xml)", frameContent(false)));
  t.push_back(root("object", "an object model (Objects/<name>.xml)", frameContent(false)));
  t.push_back(root("tool", "a tool model (Tools/<name>.xml)", frameContent(false)));
  t.push_back(root("project", "a work-space of objects, robots and tools (Projects/<name>.xml)",
                   {{"object", 0, false}, {"robot", 0, false}, {"tool", 0, false}}));
  // references to other files
  t.push_back(reference("object", "Objects"));
  t.push_back(reference("robot", "Robots"));
  t.push_back(reference("tool", "Tools"));
  t.push_back({"base",
               ElementRole::Nested,
               "places a referenced model in its parent frame",
               {},
               transformList(),
               false});
  // joints and their link
  t.push_back(
      {"joint",
       ElementRole::Nested,
       "a joint; its link defines the next body frame",
       {req("id", ValueType::Id, "unique number within the file"),
        req("name", ValueType::Name, "unique joint name within the file"),
        opt("value", ValueType::Number, "0", "initial joint value (rad or m)"),
        opt("lower", ValueType::Number, "", "lower joint limit (rad or m); kept, not enforced"),
        opt("upper", ValueType::Number, "", "upper joint limit (rad or m); kept, not enforced"),
        opt("effort", ValueType::Number, "", "largest joint effort (N m or N)"),
        opt("velocity", ValueType::Number, "", "largest joint speed (rad/s or m/s)"),
        opt("damping", ValueType::Number, "", "viscous damping (N m s/rad or N s/m)"),
        opt("friction", ValueType::Number, "", "static friction (N m or N)")},
       frameContent(true),
       false});
  t.push_back({"link",
               ElementRole::Nested,
               "pre transforms, drive and post transforms",
               {},
               {{"pre", 1, false}, {"drive", 1, false}, {"post", 1, false}},
               true});
  t.push_back({"pre",
               ElementRole::Nested,
               "transforms from the parent frame to the joint frame",
               {},
               transformList(),
               false});
  t.push_back({"post",
               ElementRole::Nested,
               "transforms from the driven frame to the link frame",
               {},
               transformList(),
               false});
  AttributeSpec driveType = req("type", ValueType::Enum, "rotation (rad) or translation (m)");
  driveType.choices = {"rotation", "translation"};
  t.push_back({"drive",
               ElementRole::Nested,
               "the motion by the joint value along/about an axis",
               {driveType, req("axis", ValueType::Axis, "axis direction (normalised on load)")},
               {},
               false});
  t.push_back({"translate",
               ElementRole::Nested,
               "a translation",
               {req("xyz", ValueType::Vec3, "offset in m")},
               {},
               false});
  t.push_back({"rotate",
               ElementRole::Nested,
               "a rotation about an axis through the origin",
               {req("axis", ValueType::Axis, "rotation axis"),
                req("angle", ValueType::Number, "angle in degrees, right-handed")},
               {},
               false});
  // bodies
  t.push_back(body("part", "a body from an STL file (ASCII or binary) in Parts/",
                   {req("file", ValueType::FilePath, "STL path relative to Parts/"),
                    opt("scale", ValueType::PositiveNumber, "1", "factor from file units to m")}));
  t.push_back(body("cuboid", "a box centred at the origin",
                   {req("size", ValueType::Size3, "edge lengths along x, y, z in m")}));
  t.push_back(
      body("cylinder", "a cylinder along z centred at the origin",
           {req("radius", ValueType::PositiveNumber, "radius in m"),
            req("height", ValueType::PositiveNumber, "length along z in m"), resolution()}));
  t.push_back(
      body("cone", "a cone along z: base at z = -height/2, apex at z = +height/2",
           {req("radius", ValueType::PositiveNumber, "base radius in m"),
            req("height", ValueType::PositiveNumber, "length along z in m"), resolution()}));
  t.push_back(body("sphere", "a sphere centred at the origin",
                   {req("radius", ValueType::PositiveNumber, "radius in m"), resolution()}));
  t.push_back(body("revolution", "a profile of (r, z) points revolved about z",
                   {req("points", ValueType::Profile, "r0 z0 r1 z1 ... in m"), resolution()}));
  // grouping, rendering, probing
  t.push_back({"assembly",
               ElementRole::Nested,
               "groups earlier bodies/assemblies of the same frame and transforms them",
               {req("id", ValueType::Id, "unique number within the file"),
                opt("name", ValueType::Name, "", "optional label"),
                req("ref", ValueType::IdList, "ids of bodies or assemblies above")},
               transformList(),
               false});
  t.push_back({"render",
               ElementRole::Nested,
               "makes a body or assembly visible with a colour",
               {opt("id", ValueType::Id, "", "optional unique number"),
                req("ref", ValueType::Id, "id of a body or assembly above"),
                opt("color", ValueType::Colour, "lightgray", "CSS/X11 name or 'r g b' in 0..1"),
                opt("opacity", ValueType::UnitInterval, "1", "0 transparent .. 1 opaque")},
               {},
               false});
  t.push_back({"probe",
               ElementRole::Nested,
               "a point of the link frame whose world position is reported",
               {req("id", ValueType::Id, "unique number within the file"),
                req("name", ValueType::Name, "unique name within the file"),
                opt("position", ValueType::Vec3, "0 0 0", "point in the link frame in m")},
               {},
               false});
  return t;
}

}  // namespace bondsim::scene::detail
