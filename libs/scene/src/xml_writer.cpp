#include "bondsim/scene/xml_writer.h"

#include "bondsim/scene/scene_error.h"
#include "file_access.h"

namespace bondsim::scene {

namespace {

bool isNameStart(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == ':' ||
         static_cast<unsigned char>(c) >= 0x80;
}

bool isNameChar(char c) {
  return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

// throws when `name` cannot be written as an XML name
void checkName(const std::string& name, const Element& where, const char* what) {
  bool ok = !name.empty() && isNameStart(name[0]);
  for (char c : name) ok = ok && isNameChar(c);
  if (!ok) {
    throw SceneError("<memory>", where.line,
                     "<" + where.name + ">: invalid XML " + what + " name '" + name + "'");
  }
}

// escapes a value for use inside double quotes; whitespace controls survive a reload
void appendEscaped(std::string& out, const std::string& value) {
  for (char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        out.push_back(c);
    }
  }
}

void appendElement(std::string& out, const Element& e, int depth) {
  checkName(e.name, e, "element");
  out.append(static_cast<std::size_t>(depth) * 2, ' ');
  out += '<';
  out += e.name;
  for (const Attribute& a : e.attributes) {
    checkName(a.name, e, "attribute");
    out += ' ';
    out += a.name;
    out += "=\"";
    appendEscaped(out, a.value);
    out += '"';
  }
  if (e.children.empty()) {
    out += "/>\n";
    return;
  }
  out += ">\n";
  for (const auto& c : e.children) appendElement(out, *c, depth + 1);
  out.append(static_cast<std::size_t>(depth) * 2, ' ');
  out += "</";
  out += e.name;
  out += ">\n";
}

}  // namespace

std::string writeString(const Element& root) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  appendElement(out, root, 0);
  return out;
}

void writeFile(const Element& root, const std::filesystem::path& file) {
  std::string text;
  try {
    text = writeString(root);
  } catch (const SceneError& e) {
    throw SceneError(file.string(), e.line(), e.message());
  }
  detail::writeFileAtomically(file, text);
}

}  // namespace bondsim::scene
