// reading scene XML into the element tree (pugixml is used inside only)
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "bondsim/scene/document.h"
#include "bondsim/scene/scene_error.h"

namespace bondsim::scene {

/// the largest scene file read, bytes (64 MiB): a larger (or endless) file is refused while
/// reading, before it is all in memory
inline constexpr std::size_t kMaxSceneFileBytes = 64u * 1024u * 1024u;

/// parses a file into a Document; throws SceneError (file:line) on I/O or syntax errors
Document readFile(const std::filesystem::path& file);
/// parses XML text; `sourceName` names it in errors; throws SceneError (also for a text that
/// starts with two byte order marks); lines end at LF, CRLF or a lone CR
Document readString(std::string_view xml, std::string sourceName);

}  // namespace bondsim::scene
