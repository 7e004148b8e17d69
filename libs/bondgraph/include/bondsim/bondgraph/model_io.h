#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "bondsim/bondgraph/model.h"
#include "bondsim/bondgraph/model_error.h"

namespace bondsim::bondgraph {

/// The largest model (.bgm) or component (.bgc) file read, bytes (64 MiB): a larger file, or an
/// endless one such as /dev/zero, is refused while reading, before it is all in memory.
inline constexpr std::size_t kMaxModelFileBytes = 64u * 1024u * 1024u;

/// Reads a model file (`<bondgraph>` root); throws ModelError naming file, line and element.
/// Library references are not resolved here: see checkReferences() in library.h.
Model readModelFile(const std::filesystem::path& file);
/// Reads model XML text; `sourceName` stands for the file in errors and becomes
/// `Model::sourceFile` (so library folders resolve against its folder).
Model readModelString(std::string_view xml, const std::string& sourceName);
/// The XML text of a model: fixed element and attribute order, locale-independent
/// shortest round-trip numbers, two-space indent, LF line ends.
std::string writeModelString(const Model& model);
/// Writes a model atomically (temporary file in the same folder, then rename).
void writeModelFile(const Model& model, const std::filesystem::path& file);

/// Reads a library component file (`<component-definition>` root).
ComponentDefinition readComponentFile(const std::filesystem::path& file);
/// Reads library component XML text.
ComponentDefinition readComponentString(std::string_view xml, const std::string& sourceName);
/// The XML text of a library component, formatted like writeModelString.
std::string writeComponentString(const ComponentDefinition& definition);
/// Writes a library component atomically.
void writeComponentFile(const ComponentDefinition& definition, const std::filesystem::path& file);

}  // namespace bondsim::bondgraph
