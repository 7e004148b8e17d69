#include "instance_builder.h"

#include <algorithm>

#include "bondsim/scene/values.h"
#include "transform_math.h"

namespace bondsim::scene::detail {

namespace {
std::string tag(const Element& e) {
  return "<" + e.name + ">";
}
std::string key(const std::filesystem::path& p) {
  return p.lexically_normal().string();
}
}  // namespace

std::string InstanceBuilder::relative(const std::filesystem::path& p) const {
  return p.lexically_relative(library_.root()).generic_string();
}

void InstanceBuilder::claimPath(const std::string& path, const std::string& file,
                                const Element& e) {
  // a chain of models that each use the next several times grows exponentially
  constexpr std::size_t kMaxPaths = 200000;
  if (paths_.size() >= kMaxPaths) {
    throw SceneError(file, e.line,
                     tag(e) + ": the scene has more than " + std::to_string(kMaxPaths) +
                         " joints, probes and instances");
  }
  const std::string where = file + ":" + std::to_string(e.line);
  const auto [it, fresh] = paths_.emplace(path, where);
  if (!fresh) {
    throw SceneError(file, e.line,
                     tag(e) + ": path '" + path + "' is already used (by " + it->second + ")");
  }
}

void InstanceBuilder::build(const std::filesystem::path& file) {
  const auto doc = library_.document(file);
  const Element& root = *doc->root;
  stack_.push_back(key(file));
  if (root.name == "project") {
    const Context ctx{doc->sourceName, "", "", -1};
    for (const auto& c : root.children) addInstance(*c, ctx);
  } else {
    // a single model shown alone: its instance path is its name
    const std::string path = root.attributeOr("name", "");
    claimPath(path, doc->sourceName, root);
    FrameNode frame;
    frame.path = path;
    frame.file = doc->sourceName;
    frame.line = root.line;
    out_.frames.push_back(frame);
    expandContent(root, {doc->sourceName, path, path, static_cast<int>(out_.frames.size() - 1)});
  }
  stack_.pop_back();
}

void InstanceBuilder::addInstance(const Element& ref, const Context& ctx) {
  const std::string name = ref.attributeOr("name", "");
  const std::string inst = ref.attributeOr("instance", name);
  const std::string path = ctx.framePath.empty() ? inst : ctx.framePath + "/" + inst;
  const std::filesystem::path file = library_.fileFor(ref.name, name);
  if (!std::filesystem::is_regular_file(file)) {
    throw SceneError(ctx.file, ref.line,
                     tag(ref) + ": no model file '" + relative(file) + "' for name '" + name +
                         "' in " + library_.root().string());
  }
  if (std::find(stack_.begin(), stack_.end(), key(file)) != stack_.end()) {
    std::string chain;
    for (const auto& s : stack_) chain += relative(s) + " -> ";
    throw SceneError(ctx.file, ref.line, tag(ref) + ": reference cycle: " + chain + relative(file));
  }
  const auto doc = library_.document(file);
  const Element& root = *doc->root;
  if (root.name != ref.name) {
    throw SceneError(ctx.file, ref.line,
                     tag(ref) + ": '" + relative(file) + "' holds a <" + root.name +
                         "> root, expected <" + ref.name + ">");
  }
  if (root.attributeOr("name", "") != name) {
    throw SceneError(ctx.file, ref.line,
                     tag(ref) + ": '" + relative(file) + "' is named '" +
                         root.attributeOr("name", "") + "', expected '" + name + "'");
  }
  claimPath(path, ctx.file, ref);
  FrameNode frame;
  frame.path = path;
  frame.parent = ctx.frame;
  if (const Element* base = ref.firstChild("base")) frame.before = transformListOf(*base);
  frame.file = ctx.file;
  frame.line = ref.line;
  out_.frames.push_back(frame);
  const int index = static_cast<int>(out_.frames.size() - 1);
  stack_.push_back(key(file));
  expandContent(root, {doc->sourceName, path, path, index});
  stack_.pop_back();
}

void InstanceBuilder::addJoint(const Element& joint, const Context& ctx) {
  FrameNode frame;
  frame.path = ctx.instancePath + "/" + joint.attributeOr("name", "");
  claimPath(frame.path, ctx.file, joint);
  frame.isJoint = true;
  frame.parent = ctx.frame;
  frame.initialValue = parseNumber(joint.attributeOr("value", "0")).value_or(0.0);
  if (const Element* link = joint.firstChild("link")) {
    if (const Element* pre = link->firstChild("pre")) frame.before = transformListOf(*pre);
    if (const Element* post = link->firstChild("post")) frame.after = transformListOf(*post);
    if (const Element* drive = link->firstChild("drive")) {
      frame.drive = drive->attributeOr("type", "") == "rotation" ? DriveType::Rotation
                                                                 : DriveType::Translation;
      // the validator refused an axis unitAxis() cannot normalise
      const Vec3 a = parseVec3(drive->attributeOr("axis", "0 0 1")).value_or(Vec3{0, 0, 1});
      frame.axis = unitAxis(a).value_or(Vec3{0, 0, 1});
    }
  }
  frame.file = ctx.file;
  frame.line = joint.line;
  out_.frames.push_back(frame);
  const int index = static_cast<int>(out_.frames.size() - 1);
  expandContent(joint, {ctx.file, ctx.instancePath, out_.frames[index].path, index});
}

void InstanceBuilder::expandContent(const Element& container, const Context& ctx) {
  LocalItems local;
  for (const auto& c : container.children) {
    const std::string& n = c->name;
    if (n == "link") continue;  // evaluated by addJoint
    if (n == "assembly") {
      addAssembly(*c, ctx.file, local);
    } else if (n == "render") {
      addRender(*c, ctx, local);
    } else if (n == "probe") {
      addProbe(*c, ctx);
    } else if (n == "joint") {
      addJoint(*c, ctx);
    } else if (n == "object" || n == "tool" || n == "robot") {
      addInstance(*c, ctx);
    } else {
      addBody(*c, ctx, local);
    }
  }
}

}  // namespace bondsim::scene::detail
