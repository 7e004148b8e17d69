#pragma once

#include <QPalette>
#include <QRegularExpression>
#include <QSyntaxHighlighter>

namespace bondsim::viewer {

/// Colours XML text: tags, attribute names, attribute values and comments.
class XmlHighlighter : public QSyntaxHighlighter {
  Q_OBJECT

 public:
  /// Highlights the given document in colours legible on `palette` (viewerColours()).
  XmlHighlighter(QTextDocument* document, const QPalette& palette);
  /// Takes the colours for a new palette (e.g. a theme change) and highlights again.
  void setPalette(const QPalette& palette);

 protected:
  /// colours one line
  void highlightBlock(const QString& text) override;

 private:
  struct Rule {
    QRegularExpression pattern;
    QTextCharFormat format;
  };
  std::vector<Rule> rules_;
};

}  // namespace bondsim::viewer
