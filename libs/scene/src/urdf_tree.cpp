#include "urdf_tree.h"

#include <map>

#include "bondsim/scene/attribute_spec.h"
#include "bondsim/scene/values.h"
#include "urdf_model.h"
#include "urdf_pose.h"
#include "urdf_visuals.h"

namespace bondsim::scene::detail {

namespace {

// the scene reader refuses deeper nesting (each joint adds one level)
constexpr int kMaxChain = 240;

class TreeBuilder {
 public:
  TreeBuilder(const urdf::ModelInterface& model, const UrdfSource& source, UrdfMeshes& meshes,
              UrdfTreeCounts& counts)
      : model_(model), source_(source), meshes_(meshes), counts_(counts) {}

  // the content of `link`'s frame: visuals, the probe, then the joints below it
  void fillFrame(Element& frame, const urdf::Link& link, int depth) {
    checkName(link.name, source_.linkLine(link.name), "<link name=\"" + link.name + "\">");
    ++counts_.links;
    appendVisuals(frame, link, model_, source_, meshes_, nextId_);
    Element& probe = frame.appendChild("probe");
    probe.setAttribute("id", std::to_string(nextId_++));
    probe.setAttribute("name", link.name);
    for (const auto& joint : childJointsInOrder(link, source_)) {
      if (depth >= kMaxChain) {
        source_.fail(source_.jointLine(joint->name), "<joint name=\"" + joint->name +
                                                         "\">: a chain deeper than " +
                                                         std::to_string(kMaxChain) + " joints");
      }
      frame.appendChild(jointElement(*joint, depth + 1));
    }
  }

 private:
  // a valid scene name, not used by another joint or probe (they share one namespace)
  void checkName(const std::string& name, int line, const std::string& tag) {
    const std::string error =
        AttributeSpec{"name", ValueType::Name, true, {}, {}, {}}.validate(name);
    if (!error.empty()) source_.fail(line, tag + ": the name cannot be a scene name: " + error);
    const auto [it, fresh] = used_.emplace(name, tag + " at line " + std::to_string(line));
    if (!fresh) {
      source_.fail(line, tag + ": the name is also used by " + it->second +
                             "; scene joints and probes need distinct names");
    }
  }

  std::unique_ptr<Element> jointElement(const urdf::Joint& j, int depth) {
    const std::string tag = "<joint name=\"" + j.name + "\">";
    checkName(j.name, source_.jointLine(j.name), tag);
    auto out = std::make_unique<Element>("joint");
    out->setAttribute("id", std::to_string(nextId_++));
    out->setAttribute("name", j.name);
    const bool fixed = j.type == urdf::Joint::FIXED;
    ++(fixed ? counts_.fixedJoints : counts_.movingJoints);
    if (!fixed && j.limits) {
      if (j.type != urdf::Joint::CONTINUOUS) {
        out->setAttribute("lower", formatNumber(j.limits->lower));
        out->setAttribute("upper", formatNumber(j.limits->upper));
      }
      out->setAttribute("effort", formatNumber(j.limits->effort));
      out->setAttribute("velocity", formatNumber(j.limits->velocity));
    }
    if (!fixed && j.dynamics) {
      out->setAttribute("damping", formatNumber(j.dynamics->damping));
      out->setAttribute("friction", formatNumber(j.dynamics->friction));
    }
    auto link = std::make_unique<Element>("link");
    auto pre = std::make_unique<Element>("pre");
    if (appendPose(*pre, j.parent_to_joint_origin_transform)) link->appendChild(std::move(pre));
    if (!fixed) {
      Element& drive = link->appendChild("drive");
      drive.setAttribute("type", j.type == urdf::Joint::PRISMATIC ? "translation" : "rotation");
      drive.setAttribute("axis", formatVec3({j.axis.x, j.axis.y, j.axis.z}));
    }
    if (!link->children.empty()) out->appendChild(std::move(link));
    const urdf::LinkConstSharedPtr child = model_.getLink(j.child_link_name);
    fillFrame(*out, *child, depth);
    return out;
  }

  const urdf::ModelInterface& model_;
  const UrdfSource& source_;
  UrdfMeshes& meshes_;
  UrdfTreeCounts& counts_;
  long long nextId_ = 1;
  std::map<std::string, std::string> used_;  // joint and probe names -> the URDF element
};

}  // namespace

std::unique_ptr<Element> buildRobotTree(const urdf::ModelInterface& model, const UrdfSource& source,
                                        UrdfMeshes& meshes, const std::string& name, long long id,
                                        UrdfTreeCounts& counts) {
  auto root = std::make_unique<Element>("robot");
  root->setAttribute("id", std::to_string(id));
  root->setAttribute("name", name);
  TreeBuilder(model, source, meshes, counts).fillFrame(*root, *model.getRoot(), 0);
  return root;
}

}  // namespace bondsim::scene::detail
