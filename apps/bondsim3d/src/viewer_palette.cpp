#include "viewer_palette.h"

#include <algorithm>
#include <cmath>

namespace bondsim::viewer {

namespace {

// WCAG 2 relative luminance of an sRGB colour
double luminance(const QColor& c) {
  const auto channel = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * channel(c.redF()) + 0.7152 * channel(c.greenF()) + 0.0722 * channel(c.blueF());
}

}  // namespace

bool isDarkPalette(const QPalette& palette) {
  return palette.color(QPalette::Window).lightnessF() < 0.5;
}

ViewerColours viewerColours(const QPalette& palette) {
  if (isDarkPalette(palette)) {
    return {QColor(0x8c, 0xb8, 0xff), QColor(0xff, 0xb8, 0x80), QColor(0x9a, 0xdc, 0x9e),
            QColor(0xb0, 0xb0, 0xb0), QColor(0xff, 0x80, 0x80)};
  }
  return {QColor(0x1f, 0x4e, 0x9c), QColor(0x8a, 0x3b, 0x12), QColor(0x1c, 0x6c, 0x28),
          QColor(0x5f, 0x5f, 0x5f), QColor(0xc0, 0x00, 0x00)};
}

double contrastRatio(const QColor& a, const QColor& b) {
  const double la = luminance(a);
  const double lb = luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

}  // namespace bondsim::viewer
