// expands a project or model document into the flat instance tree of SceneInstance
#pragma once

#include <map>
#include <string>
#include <vector>

#include "bondsim/scene/scene_error.h"
#include "bondsim/scene/scene_instance.h"
#include "bondsim/scene/scene_loader.h"
#include "model_library.h"

namespace bondsim::scene::detail {

/// walks documents depth first, resolving references through a ModelLibrary
class InstanceBuilder {
 public:
  /// a builder that appends to `out`
  InstanceBuilder(ModelLibrary& library, const LoadOptions& options, SceneInstance& out)
      : library_(library), options_(options), out_(out) {}
  /// expands the document of `file` (already read by the library) as the top of the scene
  void build(const std::filesystem::path& file);

 private:
  // where the children being expanded belong
  struct Context {
    std::string file;          // source file of the elements
    std::string instancePath;  // path of the model instance (prefix of joint/probe paths)
    std::string framePath;     // path of the enclosing frame (prefix of nested instances)
    int frame = -1;            // index of the enclosing frame
  };
  // per-container table of drawable ids: body or assembly id -> bodies with offsets
  struct LocalItems {
    std::map<long long, std::vector<VisualItem>> items;
    std::map<long long, std::string> labels;
  };

  void expandContent(const Element& container, const Context& ctx);
  void addInstance(const Element& ref, const Context& ctx);
  void addJoint(const Element& joint, const Context& ctx);
  void addBody(const Element& body, const Context& ctx, LocalItems& local);
  void addAssembly(const Element& assembly, const std::string& file, LocalItems& local);
  void addRender(const Element& render, const Context& ctx, const LocalItems& local);
  void addProbe(const Element& probe, const Context& ctx);
  void claimPath(const std::string& path, const std::string& file, const Element& e);
  std::string relative(const std::filesystem::path& p) const;

  ModelLibrary& library_;
  const LoadOptions& options_;
  SceneInstance& out_;
  std::vector<std::string> stack_;  // normalised files being expanded, for cycle detection
  std::map<std::string, std::string> paths_;  // claimed path -> "file:line"
  long long triangles_ = 0;                   // drawn by the renders so far, for the scene's budget
};

}  // namespace bondsim::scene::detail
