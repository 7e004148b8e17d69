#include "urdf_source.h"

#include <fstream>
#include <sstream>

#include <pugixml.hpp>

#include "bondsim/scene/scene_error.h"
#include "xml_text.h"

namespace bondsim::scene::detail {

namespace {
// larger files are refused rather than read into memory
constexpr std::uintmax_t kMaxUrdfBytes = 64u << 20;
}  // namespace

int UrdfSource::linkLine(const std::string& name) const {
  const auto it = linkLines.find(name);
  return it == linkLines.end() ? robotLine : it->second;
}

int UrdfSource::jointLine(const std::string& name) const {
  const auto it = jointLines.find(name);
  return it == jointLines.end() ? robotLine : it->second;
}

void UrdfSource::fail(int line, const std::string& message) const {
  throw SceneError(file, line, message);
}

UrdfSource readUrdfSource(const std::filesystem::path& file) {
  UrdfSource out;
  out.file = file.string();
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) out.fail(0, "cannot open URDF file: " + ec.message());
  if (size > kMaxUrdfBytes) {
    out.fail(0, "URDF file of " + std::to_string(size) + " bytes is larger than the limit of " +
                    std::to_string(kMaxUrdfBytes));
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (!in || in.bad()) out.fail(0, "cannot read URDF file");
  out.text = normaliseLineEnds(buffer.str());

  const LineIndex lines(out.text);
  pugi::xml_document doc;
  const pugi::xml_parse_result result =
      doc.load_buffer(out.text.data(), out.text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    out.fail(lines.lineOf(result.offset),
             std::string("XML syntax error: ") + result.description() +
                 snippetAt(out.text, static_cast<std::size_t>(result.offset)));
  }
  const pugi::xml_node robot = doc.document_element();
  if (!robot) out.fail(0, "no root element; a URDF file has a <robot>");
  out.robotLine = lines.lineOf(robot.offset_debug());
  if (std::string(robot.name()) != "robot") {
    out.fail(out.robotLine, "<" + std::string(robot.name()) +
                                ">: the root element of a URDF file must be <robot>");
  }
  for (const pugi::xml_node& c : robot.children()) {
    const std::string tag = c.name();
    if (tag != "link" && tag != "joint") continue;
    auto& table = tag == "link" ? out.linkLines : out.jointLines;
    table.emplace(c.attribute("name").value(), lines.lineOf(c.offset_debug()));
  }
  return out;
}

}  // namespace bondsim::scene::detail
