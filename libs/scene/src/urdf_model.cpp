#include "urdf_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <cmath>
#include <set>

namespace bondsim::scene::detail {

namespace {

// collects urdfdom's error messages while it parses (console_bridge's handler is process-wide)
class CapturedErrors : public console_bridge::OutputHandler {
 public:
  CapturedErrors() { console_bridge::useOutputHandler(this); }
  ~CapturedErrors() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedErrors(const CapturedErrors&) = delete;
  CapturedErrors& operator=(const CapturedErrors&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!messages.empty()) messages += "; ";
    messages += text;
  }
  std::string messages;
};

// the first joint or link named in brackets or quotes in an urdfdom message
struct NamedElement {
  int line = 0;     // its line; the robot's when none is named
  std::string tag;  // "<joint name=\"j\">: ", or "" when none is named
};

NamedElement elementNamedIn(const std::string& message, const UrdfSource& source) {
  for (std::size_t i = 0; i < message.size(); ++i) {
    const char open = message[i];
    if (open != '[' && open != '\'') continue;
    const char close = open == '[' ? ']' : '\'';
    const std::size_t end = message.find(close, i + 1);
    if (end == std::string::npos) break;
    const std::string name = message.substr(i + 1, end - i - 1);
    if (source.jointLines.count(name)) {
      return {source.jointLines.at(name), "<joint name=\"" + name + "\">: "};
    }
    if (source.linkLines.count(name)) {
      return {source.linkLines.at(name), "<link name=\"" + name + "\">: "};
    }
    i = end;
  }
  return {source.robotLine, ""};
}

bool finite(const urdf::Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const urdf::Pose& p) {
  const urdf::Rotation& r = p.rotation;
  return finite(p.position) && std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z) &&
         std::isfinite(r.w);
}

std::string jointTag(const urdf::Joint& j) {
  return "<joint name=\"" + j.name + "\">";
}

void checkJoint(const urdf::Joint& j, const UrdfSource& source) {
  const int line = source.jointLine(j.name);
  if (j.type == urdf::Joint::FLOATING || j.type == urdf::Joint::PLANAR) {
    source.fail(line, jointTag(j) + ": joint type '" +
                          std::string(j.type == urdf::Joint::FLOATING ? "floating" : "planar") +
                          "' is not supported (revolute, continuous, prismatic and fixed are)");
  }
  if (j.type == urdf::Joint::UNKNOWN) source.fail(line, jointTag(j) + ": unknown joint type");
  if (!finite(j.parent_to_joint_origin_transform)) {
    source.fail(line, jointTag(j) + ": <origin> has a value that is not a finite number");
  }
  if (!finite(j.axis)) source.fail(line, jointTag(j) + ": <axis> is not finite");
  if (j.type != urdf::Joint::FIXED && j.axis.x == 0 && j.axis.y == 0 && j.axis.z == 0) {
    source.fail(line, jointTag(j) + ": <axis xyz=\"0 0 0\"> has no direction");
  }
  if (const auto& l = j.limits) {
    if (!std::isfinite(l->lower) || !std::isfinite(l->upper) || !std::isfinite(l->effort) ||
        !std::isfinite(l->velocity)) {
      source.fail(line, jointTag(j) + ": <limit> has a value that is not a finite number");
    }
  }
  if (const auto& d = j.dynamics) {
    if (!std::isfinite(d->damping) || !std::isfinite(d->friction)) {
      source.fail(line, jointTag(j) + ": <dynamics> has a value that is not a finite number");
    }
  }
}

// one parent per link, and every link reachable from the root: otherwise the graph has a loop
void checkGraph(const urdf::ModelInterface& model, const UrdfSource& source) {
  std::map<std::string, const urdf::Joint*> parentJoint;
  for (const auto& [name, joint] : model.joints_) {
    const auto [it, fresh] = parentJoint.emplace(joint->child_link_name, joint.get());
    if (!fresh) {
      const auto* first = it->second;
      const auto* second =
          source.jointLine(first->name) <= source.jointLine(name) ? joint.get() : first;
      const auto* other = second == first ? joint.get() : first;
      source.fail(source.jointLine(second->name),
                  jointTag(*second) + ": link '" + joint->child_link_name +
                      "' already has the parent joint '" + other->name +
                      "'; a link has one parent (the joint graph must be a tree)");
    }
  }
  std::set<std::string> reached;
  std::vector<const urdf::Link*> stack{model.root_link_.get()};
  while (!stack.empty()) {
    const urdf::Link* link = stack.back();
    stack.pop_back();
    if (!reached.insert(link->name).second) continue;
    for (const auto& child : link->child_links) stack.push_back(child.get());
  }
  for (const auto& [name, link] : model.links_) {
    if (reached.count(name)) continue;
    // walk up the parents from the unreached link until a link repeats: that is the loop
    std::vector<std::string> walk{name};
    std::string at = name;
    while (parentJoint.count(at)) {
      at = parentJoint.at(at)->parent_link_name;
      const bool repeated = std::find(walk.begin(), walk.end(), at) != walk.end();
      walk.push_back(at);
      if (repeated) break;
    }
    std::string chain;
    for (const auto& w : walk) chain += (chain.empty() ? "" : " -> ") + w;
    const std::string joint = parentJoint.count(name) ? parentJoint.at(name)->name : "";
    source.fail(joint.empty() ? source.linkLine(name) : source.jointLine(joint),
                "<link name=\"" + name + "\">: not connected to the root link '" +
                    model.root_link_->name +
                    "': a loop in the joint graph (child -> parent: " + chain + ")");
  }
}

// urdfdom's links hold their child links by shared_ptr, so a loop in the joint graph (which
// checkGraph refuses) is a reference cycle that would outlive the model: the returned pointer
// clears every link's children when the last owner lets go
std::shared_ptr<urdf::ModelInterface> breakingCycles(std::shared_ptr<urdf::ModelInterface> model) {
  urdf::ModelInterface* raw = model.get();
  return {raw, [owner = std::move(model)](urdf::ModelInterface*) mutable {
            for (const auto& [name, link] : owner->links_) {
              link->child_links.clear();
              link->child_joints.clear();
            }
            owner.reset();
          }};
}

}  // namespace

std::shared_ptr<urdf::ModelInterface> parseUrdfModel(const UrdfSource& source) {
  std::shared_ptr<urdf::ModelInterface> model;
  std::string messages;
  {
    CapturedErrors errors;
    try {
      model = urdf::parseURDF(source.text);
      if (model) model = breakingCycles(std::move(model));
    } catch (const std::exception& e) {
      errors.messages += (errors.messages.empty() ? "" : "; ") + std::string(e.what());
      model.reset();
    }
    messages = errors.messages;
  }
  // urdfdom leaves out a malformed visual or material but keeps the model: any error fails
  if (!model || !messages.empty()) {
    if (messages.empty()) messages = "urdfdom could not parse the file";
    const NamedElement at = elementNamedIn(messages, source);
    source.fail(at.line, at.tag + "invalid URDF: " + messages);
  }
  for (const auto& [name, joint] : model->joints_) checkJoint(*joint, source);
  checkGraph(*model, source);
  return model;
}

std::vector<urdf::JointSharedPtr> childJointsInOrder(const urdf::Link& link,
                                                     const UrdfSource& source) {
  std::vector<urdf::JointSharedPtr> out = link.child_joints;
  std::stable_sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
    return source.jointLine(a->name) < source.jointLine(b->name);
  });
  return out;
}

}  // namespace bondsim::scene::detail
