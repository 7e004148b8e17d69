// a URDF file's text, checked as XML, with the source lines of its links and joints
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace bondsim::scene::detail {

/// the text of one URDF file and where its elements are, for error messages
struct UrdfSource {
  std::string file;                       ///< the URDF path as given, for messages
  std::string text;                       ///< the XML text with LF line ends
  int robotLine = 0;                      ///< line of <robot>
  std::map<std::string, int> linkLines;   ///< link name -> line of its <link>
  std::map<std::string, int> jointLines;  ///< joint name -> line of its <joint>

  /// the line of link `name`; robotLine when unknown
  int linkLine(const std::string& name) const;
  /// the line of joint `name`; robotLine when unknown
  int jointLine(const std::string& name) const;
  /// throws SceneError(file, line, message)
  [[noreturn]] void fail(int line, const std::string& message) const;
};

/// reads `file` and checks that it is well-formed XML with a <robot> root; throws SceneError
/// naming the file and line (the XML error with the text near it, or a missing/unreadable file)
UrdfSource readUrdfSource(const std::filesystem::path& file);

}  // namespace bondsim::scene::detail
