#include "command_line.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "bondsim/render/camera_view.h"

namespace bondsim::viewer {

namespace {

// "WxH" with both positive and at most 8192
bool parseSize(const std::string& text, int& w, int& h) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return false;
  const char* begin = text.data();
  auto [p1, e1] = std::from_chars(begin, begin + x, w);
  auto [p2, e2] = std::from_chars(begin + x + 1, begin + text.size(), h);
  return e1 == std::errc() && e2 == std::errc() && p1 == begin + x && p2 == begin + text.size() &&
         w > 0 && h > 0 && w <= 8192 && h <= 8192;
}

// "PATH=VALUE" with a finite number in C syntax
bool parseJointSetting(const std::string& text, std::string& path, double& value) {
  const size_t eq = text.rfind('=');
  if (eq == std::string::npos || eq == 0) return false;
  path = text.substr(0, eq);
  const char* begin = text.data() + eq + 1;
  const char* end = text.data() + text.size();
  auto [p, e] = std::from_chars(begin, end, value);
  return e == std::errc() && p == end && begin != end && std::isfinite(value);
}

// pipe names are short words of letters, digits, '-' and '_'
bool isChannelWord(const std::string& word) {
  if (word.empty() || word.size() > 64 || word.front() == '-') return false;
  for (char c : word) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return false;
  }
  return true;
}

// Qt's own options (QApplication reads them): -1 for none, else how many values follow
int qtOptionValues(const std::string& a) {
  static const char* const withValue[] = {
      "-platform",    "-platformpluginpath", "-platformtheme", "-plugin",   "-qwindowgeometry",
      "-qwindowicon", "-qwindowtitle",       "-display",       "-geometry", "-name",
      "-style",       "-stylesheet",         "-session"};
  static const char* const alone[] = {"-reverse", "-widgetcount", "-nograb", "-dograb", "-sync"};
  for (const char* o : withValue) {
    if (a == o) return 1;
    if (a.rfind(std::string(o) + "=", 0) == 0) return 0;  // -style=Fusion
  }
  for (const char* o : alone) {
    if (a == o) return 0;
  }
  return -1;
}

}  // namespace

std::optional<std::string> parseCommandLine(const std::vector<std::string>& args,
                                            CommandLine& out) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    // options that take a value
    auto value = [&](std::string& into) -> std::optional<std::string> {
      if (i + 1 >= args.size()) return "option " + a + " needs a value";
      into = args[++i];
      return std::nullopt;
    };
    if (const int n = qtOptionValues(a); n >= 0) {
      // left to QApplication, e.g. -stylesheet dark.qss or -platformtheme gtk3
      if (i + n >= args.size()) return "option " + a + " needs a value";
      i += static_cast<size_t>(n);
    } else if (a == "--help" || a == "-h") {
      out.help = true;
    } else if (a == "--sample") {
      out.sample = true;
    } else if (a == "--show-xml") {
      out.showXml = true;
    } else if (a == "--open-pipe") {
      out.openPipe = true;
      if (i + 1 < args.size() && isChannelWord(args[i + 1])) out.channel = args[++i];
    } else if (a == "--serve") {
      out.serve = true;
      // an optional pipe name: a plain word, never a file
      if (i + 1 < args.size() && isChannelWord(args[i + 1])) out.channel = args[++i];
    } else if (a == "--sessions") {
      std::string text;
      if (auto err = value(text)) return err;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out.sessions);
      if (ec != std::errc() || end != text.data() + text.size() || out.sessions < 0) {
        return "--sessions expects a count, got '" + text + "'";
      }
    } else if (a == "--record") {
      if (auto err = value(out.record)) return err;
    } else if (a == "--time-stamp") {
      out.timeStamp = true;
    } else if (a == "--trace") {
      if (auto err = value(out.trace)) return err;
    } else if (a == "--fps") {
      std::string text;
      if (auto err = value(text)) return err;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out.fps);
      if (ec != std::errc() || end != text.data() + text.size() || !(out.fps > 0) ||
          out.fps > 1000) {
        return "--fps expects a frame rate in (0, 1000], got '" + text + "'";
      }
    } else if (a == "--import-urdf") {
      if (auto err = value(out.importUrdf)) return err;
    } else if (a == "--save") {
      if (auto err = value(out.save)) return err;
    } else if (a == "--package-path") {
      std::string dir;
      if (auto err = value(dir)) return err;
      out.packagePaths.push_back(dir);
    } else if (a == "--print-probes") {
      out.printProbes = true;
    } else if (a == "--set") {
      std::string text, path;
      double v = 0.0;
      if (auto err = value(text)) return err;
      if (!parseJointSetting(text, path, v)) {
        return "--set expects PATH=VALUE with a number in rad or m, got '" + text + "'";
      }
      out.jointValues[path] = v;
    } else if (a == "--version") {
      out.version = true;
    } else if (a == "--screenshot") {
      if (auto err = value(out.screenshot)) return err;
    } else if (a == "--window-screenshot") {
      if (auto err = value(out.windowScreenshot)) return err;
    } else if (a == "--size") {
      std::string text;
      if (auto err = value(text)) return err;
      if (!parseSize(text, out.width, out.height)) {
        return "--size expects WxH with positive integers up to 8192, got '" + text + "'";
      }
    } else if (a == "--camera") {
      if (auto err = value(out.camera)) return err;
      const bool follow = out.camera.rfind("follow:", 0) == 0 && out.camera.size() > 7;
      if (!render::parseCameraView(out.camera) && out.camera != "fit" && !follow) {
        return "--camera expects iso, top, front, fit or follow:PATH, got '" + out.camera + "'";
      }
    } else if (a == "--follow-distance" || a == "--follow-elevation") {
      std::string text;
      if (auto err = value(text)) return err;
      double v = 0.0;
      const auto [p, e] = std::from_chars(text.data(), text.data() + text.size(), v);
      const bool distance = a == "--follow-distance";
      const bool ok = e == std::errc() && p == text.data() + text.size() && std::isfinite(v) &&
                      (distance ? v > 0.0 : std::abs(v) <= 89.0);
      if (!ok) {
        return a +
               (distance ? " expects a positive number of metres, got '"
                         : " expects degrees from -89 to 89, got '") +
               text + "'";
      }
      (distance ? out.followDistance : out.followElevation) = v;
    } else if (a == "--zoom") {
      std::string text;
      if (auto err = value(text)) return err;
      const auto [p, e] = std::from_chars(text.data(), text.data() + text.size(), out.zoom);
      if (e != std::errc() || p != text.data() + text.size() || !(out.zoom > 0.0) ||
          !std::isfinite(out.zoom)) {
        return "--zoom expects a positive number, got '" + text + "'";
      }
    } else if (a == "--open" || a == "--project") {
      std::string file;
      if (auto err = value(file)) return err;
      out.files.push_back(file);
    } else if (!a.empty() && a.front() == '-') {
      return "unknown option '" + a + "' (see --help)";
    } else {
      out.files.push_back(a);
    }
  }
  if (!out.importUrdf.empty() && out.save.empty()) {
    return "--import-urdf needs --save OUT.xml (e.g. <model root>/Robots/NAME.xml)";
  }
  if (out.importUrdf.empty() && (!out.save.empty() || !out.packagePaths.empty())) {
    return "--save and --package-path go with --import-urdf";
  }
  return std::nullopt;
}

std::string usageText() {
  return "Usage: bondsim3d [options] [FILE...]\n"
         "The BondSim 3D viewer: edits robot, object, tool and project scene trees and\n"
         "renders them.\n\n"
         "Options:\n"
         "  --open FILE, --project FILE  open a scene file (also a bare FILE)\n"
         "  --sample                     open the built-in sample scene\n"
         "  --set PATH=VALUE             set a joint (rad or m), e.g. Robotino/Phi=0.5; "
         "repeatable\n"
         "  --screenshot FILE            render the first file (or the sample) to PNG, exit\n"
         "  --print-probes               print every probe's world position (m) as JSON, exit\n"
         "  --open-pipe [NAME]           open the pipe NAME in the window at start\n"
         "  --serve [NAME]               headless: open the pipe NAME ($BONDSIM_CHANNEL or\n"
         "                               'default'), move the scene to each frame received,\n"
         "                               render it and reply with the probes\n"
         "  --sessions N                 with --serve: exit after N sessions (default: never)\n"
         "  --record FILE.mp4            with --serve: record every frame received (H.264)\n"
         "  --fps N                      with --record: the simulator's frame rate (default 20)\n"
         "  --time-stamp                 with --record: burn the simulated time into each frame\n"
         "  --trace PROBE                with --record: draw the path of PROBE, e.g.\n"
         "                               Robotino/center\n"
         "  --import-urdf FILE.urdf      headless: import a URDF robot (STL meshes) and write\n"
         "                               it with --save; exit\n"
         "  --save OUT.xml               with --import-urdf: the robot file, e.g.\n"
         "                               ROOT/Robots/NAME.xml (meshes go to ROOT/Parts/NAME/)\n"
         "  --package-path DIR           with --import-urdf: a folder holding the packages of\n"
         "                               package:// mesh URIs; repeatable\n"
         "  --window-screenshot FILE     grab the whole main window to PNG, exit\n"
         "  --show-xml                   start on the XML Output tab\n"
         "  --size WxH                   image size in pixels (default 800x600)\n"
         "  --camera iso|top|front       viewpoint for the screenshot (default iso)\n"
         "  --camera fit                 frame the probe trace so far (else the whole scene)\n"
         "  --camera follow:PATH         keep probe or element PATH centred (damped per frame)\n"
         "  --follow-distance M          follow camera's distance to PATH, m (default 1)\n"
         "  --follow-elevation DEG       follow camera's elevation, degrees (default 35)\n"
         "  --zoom F                     zoom the fitted camera by F (default 1)\n"
         "  --version                    print the version and exit\n"
         "  --help                       print this help and exit\n\n"
         "Qt's own options pass through to the window, e.g. -stylesheet FILE.qss,\n"
         "-platformtheme NAME, -style Fusion.\n\n"
         "Exit codes: 0 success, 1 a file or rendering error, 2 a command-line error.\n";
}

}  // namespace bondsim::viewer
