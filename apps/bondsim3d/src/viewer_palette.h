#pragma once

#include <QColor>
#include <QPalette>

namespace bondsim::viewer {

/// the viewer's own accent colours, chosen for the palette they are drawn on
struct ViewerColours {
  QColor tag;             ///< XML tags and brackets
  QColor attributeName;   ///< XML attribute names, the tree's attribute rows
  QColor attributeValue;  ///< XML attribute values
  QColor comment;         ///< XML comments
  QColor warning;         ///< the REC indicator, problems in dialogs
};

/// true when `palette`'s window colour is dark (a dark theme, -platformtheme or a set palette)
bool isDarkPalette(const QPalette& palette);

/// the accent colours that stay legible (contrast 4.5:1 or more) on `palette`'s base and window
/// colours: deep tones on a light palette, light tones on a dark one
ViewerColours viewerColours(const QPalette& palette);

/// the contrast ratio of two colours after WCAG 2 (1 to 21), e.g. text on its background
double contrastRatio(const QColor& a, const QColor& b);

}  // namespace bondsim::viewer
