#include "cli_options.h"

#include "arrange_command.h"
#include "collect_command.h"
#include "info_command.h"
#include "run_command.h"
#include "run_options.h"
#include "sweep_command.h"

namespace bondsim::cli {

std::string usageText() {
  return "Usage: bondsim-cli [--help] [--version] <command> [options]\n"
         "The headless runner of BondSim: compiles bond-graph models into DAEs and\n"
         "solves them with SUNDIALS IDA.\n\n"
         "Commands:\n"
         "  info MODEL [--json] [--timings] [--set NAME=VALUE]...\n"
         "      equation counts, states, display channels, outputs and parameters;\n"
         "      --timings: the time and work of reading and of each compiler pass, and the\n"
         "      peak memory\n"
         "  run MODEL [options]\n"
         "      compile and solve the model with IDA\n"
         "  sweep MODEL --grid NAME=FROM:TO:COUNT|NAME=V1,V2 ... [--random NAME=normal(M,SD)\n"
         "        |NAME=uniform(LO,HI) --samples N --seed S] --out DIR [--jobs N] [--slurm]\n"
         "        [--serial] [--quiet] [-- RUN OPTIONS]\n"
         "      write DIR/manifest.txt (a line per run: ID and its --set arguments) and run it\n"
         "      through GNU parallel when installed (progress bar, DIR/joblog.tsv), else one\n"
         "      run after another; --slurm writes DIR/slurm.sh (sbatch --array) instead\n"
         "  sweep --resume --out DIR [--jobs N]\n"
         "      finish an interrupted sweep: only the runs that did not finish\n"
         "  collect DIR --metric AGG(EXPR) ... [--out FILE.csv] [--plot FILE.png]\n"
         "      one CSV row per run (id, parameters, metrics) and a scatter plot; AGG is max,\n"
         "      min, mean, rms, final, initial or integral of EXPR over the run's rows\n"
         "  arrange FILE...\n"
         "      lay out every document of each model (.bgm) or library component (.bgc) with\n"
         "      Graphviz, as the modeller's Model > Arrange does, and write the file back\n\n"
         "Options of run:\n"
         "  --t-end T              end time [s] (default: the model's)\n"
         "  --output-interval H    output every H seconds\n"
         "  --max-step S           largest internal step [s] (0 = unlimited)\n"
         "  --initial-step S       first step [s] (0 = IDA's estimate)\n"
         "  --rtol R, --atol A     relative and absolute error tolerances\n"
         "  --set NAME=VALUE       override a parameter (NAME or Component.NAME), repeatable\n"
         "  --change TIME:NAME=VALUE\n"
         "                         change a live parameter during the run, repeatable: from\n"
         "                         the first output time at or after TIME [s] the solver\n"
         "                         restarts with NAME = VALUE; the CSV gets a column\n"
         "                         live.NAME with its value at every row\n"
         "  --jacobian analytic|dq-dense\n"
         "                         sparse analytic Jacobian with KLU (default) or IDA's dense\n"
         "                         difference quotients (for benchmarking)\n"
         "  --suppress-alg         no error test on algebraic unknowns (index-2 models)\n"
         "  --no-eliminate         keep trivial equations (alias removal off)\n"
         "  --no-index-reduction   leave an index-2 DAE as it is (with --suppress-alg)\n"
         "  --event-rows           also a row just before and one just after each event\n"
         "  --allow-nonfinite      run on through NaN and inf in states and rows (by default\n"
         "                         the run stops there, naming the value and the time)\n"
         "  --out FILE.csv         time, display channels and named outputs, one row per output\n"
         "  --energy               energy accounting (docs/energy.md): after the outputs, the\n"
         "                         CSV gets COMPONENT.P [W] and COMPONENT.E_stored (C, I),\n"
         "                         .E_diss (R), .E_supplied (SE, SF), .E_net and .E_through\n"
         "                         (0, 1, TF, GY) [J], and energy.stored, .supplied,\n"
         "                         .dissipated, .throughput, .residual [J]; stderr gets the\n"
         "                         final balance, naming any junction, TF or GY that does not\n"
         "                         conserve power\n"
         "  --plot FILE.png        x-t plot of the display channels (or the outputs)\n"
         "  --plot-xy X:Y[,X:Y]    plot Y against X instead (names of channels or outputs),\n"
         "                         equal scales, e.g. --plot-xy Xc:Yc,Xref:Yref for a path\n"
         "  --plot-size WxH        plot size in pixels (default 1000x600)\n"
         "  --quiet                no progress or statistics on stderr\n"
         "  --connect [NAME]       drive a bondsim3d viewer over channel NAME (default:\n"
         "                         $BONDSIM_CHANNEL or 'default'); needs an ipc block;\n"
         "                         the CSV's last column IPC.delay_frames is how many frames\n"
         "                         the reply each row holds lags it (1 at frame times)\n"
         "  --fps N                frames per simulated second (default 20)\n"
         "  --pace realtime|fast   follow the wall clock (a frame's reply is waited for, so\n"
         "                         a slow viewer makes frames late), or as fast as the viewer\n"
         "  --on-viewer-lost stop|continue\n"
         "                         what to do when the viewer disappears (default stop)\n"
         "  --connect-timeout S    how long to wait for the viewer (default 10 s)\n"
         "  --viewer-timeout S     a frame unanswered this long means the viewer is lost\n"
         "                         (default 0.75 s)\n\n"
         "Options:\n"
         "  --help      print this help and exit\n"
         "  --version   print the version and exit\n\n"
         "Exit codes: 0 success, 1 a model, solver or file error, 2 a command-line error.\n";
}

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << "bondsim-cli: no command given (see --help)\n";
    return 2;
  }
  const std::string& first = args.front();
  if (first == "--help" || first == "-h") {
    out << usageText();
    return 0;
  }
  if (first == "--version") {
    out << "bondsim-cli " << BONDSIM_VERSION << "\n";
    return 0;
  }
  if (!first.empty() && first.front() == '-') {
    err << "bondsim-cli: unknown option '" << first << "' (see --help)\n";
    return 2;
  }
  // `bondsim-cli COMMAND --help` is the help too (up to a `--`, after which a sweep's run
  // options follow)
  const bool command = first == "info" || first == "run" || first == "sweep" ||
                       first == "collect" || first == "arrange";
  for (std::size_t i = 1; command && i < args.size() && args[i] != "--"; ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      out << usageText();
      return 0;
    }
  }
  if (first == "info" || first == "run") {
    RunOptions options;
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (auto error = parseRunOptions(first, rest, options)) {
      err << "bondsim-cli: " << *error << "\n";
      return 2;
    }
    return first == "info" ? runInfo(options, out, err) : runSimulation(options, out, err);
  }
  if (first == "sweep" || first == "collect") {
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    SweepOptions sweep;
    CollectOptions collect;
    const auto error =
        first == "sweep" ? parseSweepOptions(rest, sweep) : parseCollectOptions(rest, collect);
    if (error) {
      err << "bondsim-cli: " << *error << "\n";
      return 2;
    }
    return first == "sweep" ? runSweep(sweep, out, err) : runCollect(collect, out, err);
  }
  if (first == "arrange")
    return runArrange(std::vector<std::string>(args.begin() + 1, args.end()), out, err);
  err << "bondsim-cli: unknown command '" << first << "' (see --help)\n";
  return 2;
}

}  // namespace bondsim::cli
