#include "bondsim/bondgraph/library.h"

#include <algorithm>
#include <string>

#include "bondsim/bondgraph/model_io.h"
#include "bondsim/files/file_error.h"
#include "bondsim/files/line_index.h"
#include "bondsim/files/read_limited.h"

namespace bondsim::bondgraph {

namespace {

// the 1-based line of the root element, for a name mismatch message
int rootLine(const std::filesystem::path& file) {
  std::string content;
  try {
    content = files::readFileLimited(file, kMaxModelFileBytes).value_or("");
  } catch (const files::FileError&) {
    return 1;  // it was read moments ago; the name mismatch is the message that matters
  }
  const auto at = content.find("<component-definition");
  if (at == std::string::npos) return 1;
  return files::LineIndex(content).lineOf(static_cast<std::ptrdiff_t>(at));
}

}  // namespace

Library::Library(std::vector<std::filesystem::path> folders) : folders_(std::move(folders)) {}

Library Library::forModel(const Model& model) {
  const std::filesystem::path base = std::filesystem::path(model.sourceFile).parent_path();
  std::vector<std::filesystem::path> folders;
  for (const std::string& path : model.libraryPaths) {
    const std::filesystem::path p(path);
    folders.push_back((p.is_absolute() ? p : base / p).lexically_normal());
  }
  return Library(std::move(folders));
}

const ComponentDefinition& Library::find(const std::string& name, const std::string& file, int line,
                                         const std::string& element) const {
  if (const auto it = cache_.find(name); it != cache_.end()) return *it->second;
  std::string searched;
  for (const std::filesystem::path& folder : folders_) {
    const std::filesystem::path candidate = folder / (name + ".bgc");
    searched += (searched.empty() ? "'" : ", '") + folder.string() + "'";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(candidate, ec)) continue;
    auto definition = std::make_unique<ComponentDefinition>(readComponentFile(candidate));
    if (definition->name != name) {
      throw ModelError(
          candidate.string(), rootLine(candidate),
          "<component-definition name=\"" + definition->name + "\">",
          "the file defines '" + definition->name + "' but its file name says '" + name + "'");
    }
    return *cache_.emplace(name, std::move(definition)).first->second;
  }
  throw ModelError(file, line, element,
                   "no library component '" + name + "': " + name + ".bgc is not in " +
                       (searched.empty() ? std::string("any folder (the model names no <library>)")
                                         : "the library folders " + searched));
}

}  // namespace bondsim::bondgraph
