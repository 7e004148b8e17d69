// the screenshots of docs/tutorial.md: where the test writes them and how it checks them
#pragma once

#include <QImage>
#include <QString>
#include <QStringList>

namespace bondsim::modeller::testing {

/// The folder the tutorial's screenshots go to: $BONDSIM_DOC_IMAGES when set (e.g.
/// docs/images, to refresh the docs), else `fallback`.
QString tutorialImageFolder(const QString& fallback);

/// Why `image` is not a picture worth showing ("" when it is): it must be at least
/// `minWidth` x `minHeight` px, and no single colour may cover more than 97 % of it, and it
/// must have at least 16 colours.
QString trivialImageProblem(const QImage& image, int minWidth = 200, int minHeight = 150);

/// The tutorial images `markdown` refers to (`images/tutorial_NAME.png` -> `tutorial_NAME.png`),
/// in order of first use, each once.
QStringList referencedTutorialImages(const QString& markdown);

}  // namespace bondsim::modeller::testing
