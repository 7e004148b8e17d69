#include "viewer_messages.h"

#include <QObject>
#include <charconv>

namespace bondsim::modeller {

std::string shortNumber(double v) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}

QString connectedMessage(const coupling::ViewerCoupling& coupling,
                         const coupling::CouplingOptions& options) {
  const std::string_view pace = ipc::toString(options.pacing.mode);
  return QObject::tr("Connected to viewer '%1' at %2 FPS, %3 pacing")
      .arg(QString::fromStdString(coupling.channel()),
           QString::fromStdString(shortNumber(options.pacing.fps)),
           QString::fromLatin1(pace.data(), static_cast<qsizetype>(pace.size())));
}

std::string connectFailure(const ipc::LinkError& error, const std::string& channel,
                           double timeout) {
  const std::string what = error.what();
  // the link's two timeouts: no queues, or queues but no binding report
  if (what.rfind("no viewer is serving", 0) == 0 || what.rfind("no binding report", 0) == 0) {
    return "no viewer answered on pipe '" + channel + "' within " + shortNumber(timeout) +
           " s: start bondsim3d and open the pipe '" + channel +
           "' (Scene > Open Pipe), or run bondsim3d --serve " + channel;
  }
  return "cannot connect to the viewer on pipe '" + channel + "': " + what;
}

}  // namespace bondsim::modeller
