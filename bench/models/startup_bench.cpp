// start-up of the programs, side by side with a process that loads nothing: the best and the
// median of many runs of `bondsim-cli --version`, a run that draws a plot (which loads the plot
// module and Qt Gui), and /bin/true, with the ratios to /bin/true
//   startup_bench [--runs 40]
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "process_timing.h"

namespace {

using bondsim::models::bench::runTimed;

struct Timing {
  double best, median;
};

Timing measure(const std::vector<std::string>& args, int runs) {
  const auto log = std::filesystem::temp_directory_path() / "bondsim-startup.log";
  std::vector<double> walls;
  for (int i = 0; i < runs; ++i) {
    const auto p = runTimed(args, log);
    if (p.status != 0) {
      std::fprintf(stderr, "startup_bench: %s failed:\n%s\n", args[0].c_str(), p.output.c_str());
      std::exit(1);
    }
    walls.push_back(p.wallSeconds);
  }
  std::sort(walls.begin(), walls.end());
  return {walls.front(), walls[walls.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 40;
  if (argc == 3 && std::string(argv[1]) == "--runs") runs = std::stoi(argv[2]);
  const std::string cli = BONDSIM_CLI;
  const auto tmp = std::filesystem::temp_directory_path();
  const Timing none = measure({"/bin/true"}, runs);
  const Timing version = measure({cli, "--version"}, runs);
  const Timing info = measure({cli, "info", BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm"}, runs);
  const Timing plot =
      measure({cli, "run", BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm", "--out",
               (tmp / "startup.csv").string(), "--plot", (tmp / "startup.png").string(), "--quiet"},
              std::max(3, runs / 4));
  std::printf("%-40s %10s %10s %12s\n", "process", "best ms", "median ms", "best / true");
  const auto row = [&](const char* name, const Timing& t) {
    std::printf("%-40s %10.2f %10.2f %12.2f\n", name, 1e3 * t.best, 1e3 * t.median,
                t.best / none.best);
  };
  row("/bin/true", none);
  row("bondsim-cli --version", version);
  row("bondsim-cli info rlc.bgm", info);
  row("bondsim-cli run rlc.bgm --plot (Qt Gui)", plot);
  return 0;
}
