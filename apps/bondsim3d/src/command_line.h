#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bondsim::viewer {

/// What the viewer was asked to do on its command line.
struct CommandLine {
  std::vector<std::string> files;  ///< scene files to open as documents
  std::string screenshot;          ///< --screenshot FILE: render the 3D view to PNG and exit
  std::string windowScreenshot;    ///< --window-screenshot FILE: grab the whole window and exit
  int width = 800;                 ///< --size WxH: image width, px
  int height = 600;                ///< --size WxH: image height, px
  std::string camera = "iso";      ///< --camera iso|top|front|fit|follow:PATH
  double followDistance = 1.0;     ///< --follow-distance M: follow camera to target, m
  double followElevation = 35.0;   ///< --follow-elevation DEG: follow camera elevation, degrees
  double zoom = 1.0;               ///< --zoom F: camera zoom factor after fitting the view (> 0)
  bool sample = false;             ///< --sample: open the built-in sample scene
  std::map<std::string, double> jointValues;  ///< --set PATH=VALUE: joint values (rad or m)
  bool printProbes = false;  ///< --print-probes: print every probe's world position as JSON
  bool showXml = false;      ///< --show-xml: start on the XML Output tab (window modes)
  bool openPipe = false;     ///< --open-pipe [NAME]: the window opens the pipe at start
  bool serve = false;        ///< --serve [NAME]: answer a simulator over the pipe, headless
  std::string channel;       ///< the pipe's NAME ("" = the default)
  int sessions = 0;          ///< --sessions N: exit after N sessions (0 = serve until killed)
  std::string record;        ///< --record FILE.mp4: record every frame received
  double fps = 20.0;         ///< --fps N: the simulator's frame rate, for the video's time base
  bool timeStamp = false;    ///< --time-stamp: burn the simulated time into recorded frames
  std::string trace;         ///< --trace PROBE: draw that probe's path in recorded frames
  std::string importUrdf;    ///< --import-urdf FILE.urdf: import a URDF (with --save), headless
  std::string save;          ///< --save OUT.xml: where --import-urdf writes the robot file
  std::vector<std::string> packagePaths;  ///< --package-path DIR: where package:// URIs resolve
  bool help = false;                      ///< --help
  bool version = false;                   ///< --version
};

/// Parses argv (without the program name). Returns the error text on a bad
/// option, else fills `out`.
std::optional<std::string> parseCommandLine(const std::vector<std::string>& args, CommandLine& out);

/// The --help text.
std::string usageText();

}  // namespace bondsim::viewer
