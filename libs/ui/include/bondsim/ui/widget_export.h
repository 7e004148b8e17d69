#pragma once

#include <QString>

class QWidget;

namespace bondsim::ui {

/// Draws `widget` as it is on screen into an SVG picture of its size (1 user unit = 1 px),
/// titled `title`; throws std::runtime_error naming the file when it cannot be written.
void writeWidgetSvg(QWidget& widget, const QString& file, const QString& title);

/// Draws `widget` into a one-page PDF of its size (at 96 px per inch), titled `title`; throws
/// std::runtime_error naming the file when it cannot be written.
void writeWidgetPdf(QWidget& widget, const QString& file, const QString& title);

}  // namespace bondsim::ui
