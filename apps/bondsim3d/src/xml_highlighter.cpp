#include "xml_highlighter.h"

#include "viewer_palette.h"

namespace bondsim::viewer {

XmlHighlighter::XmlHighlighter(QTextDocument* document, const QPalette& palette)
    : QSyntaxHighlighter(document) {
  setPalette(palette);
}

void XmlHighlighter::setPalette(const QPalette& palette) {
  const ViewerColours colours = viewerColours(palette);
  QTextCharFormat tag;
  tag.setForeground(colours.tag);
  tag.setFontWeight(QFont::Bold);
  QTextCharFormat name;
  name.setForeground(colours.attributeName);
  QTextCharFormat value;
  value.setForeground(colours.attributeValue);
  QTextCharFormat comment;
  comment.setForeground(colours.comment);
  comment.setFontItalic(true);
  // later rules win where they overlap
  rules_.clear();
  rules_.push_back({QRegularExpression(R"(</?[A-Za-z_][\w.\-]*|/?>|<\?xml|\?>)"), tag});
  rules_.push_back({QRegularExpression(R"(\b[A-Za-z_][\w.\-]*(?==))"), name});
  rules_.push_back({QRegularExpression(R"("[^"]*")"), value});
  rules_.push_back({QRegularExpression(R"(<!--.*-->)"), comment});
  rehighlight();
}

void XmlHighlighter::highlightBlock(const QString& text) {
  for (const Rule& rule : rules_) {
    auto it = rule.pattern.globalMatch(text);
    while (it.hasNext()) {
      const auto m = it.next();
      setFormat(static_cast<int>(m.capturedStart()), static_cast<int>(m.capturedLength()),
                rule.format);
    }
  }
}

}  // namespace bondsim::viewer
