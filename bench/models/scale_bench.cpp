// the compiler and solver against model size: a chain of N mass-spring-damper cells, one library
// cell (Cell.bgc) instantiated N times, 2 IDA equations a cell. For each N it runs the product
// itself, as a user would, and measures whole processes:
//   bondsim-cli info --timings chainN.bgm        compile time (every pass) and peak memory
//   bondsim-cli run chainN.bgm --out chainN.csv  the whole process: read, compile, 1 s solve, CSV
// then prints a table with the growth per decade of N, writes FOLDER/scale.csv and a log-log plot
// FOLDER/scale.png.
//   QT_QPA_PLATFORM=offscreen scale_bench [--sizes 10,100,1000,10000,50000] [--out FOLDER]
#include <bondsim/ui/plot_image.h>

#include <QGuiApplication>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "process_timing.h"

namespace {

namespace fs = std::filesystem;
using bondsim::models::bench::Process;
using bondsim::models::bench::runTimed;

const char* const kCell = R"(<?xml version="1.0" encoding="UTF-8"?>
<component-definition version="1" name="Cell">
  <description>One mass with drag on a 1-junction, a spring and a damper on a 0-junction.</description>
  <port name="left" kind="power" direction="in" side="left" offset="0.5"/>
  <port name="right" kind="power" direction="out" side="right" offset="0.5"/>
  <document>
    <parameter name="m" value="1.5" units="kg"/>
    <parameter name="k" value="40" units="N/m"/>
    <parameter name="b" value="0.4" units="N s/m"/>
    <port name="left" kind="power" direction="in" side="left" offset="0.5" x="0" y="100"/>
    <port name="right" kind="power" direction="out" side="right" offset="0.5" x="400" y="100"/>
    <component name="J" kind="1" x="100" y="100">
      <port name="a" kind="power" direction="in" side="left" offset="0.5"/>
      <port name="m" kind="power" direction="out" side="top" offset="0.5"/>
      <port name="d" kind="power" direction="out" side="bottom" offset="0.5"/>
      <port name="o" kind="power" direction="out" side="right" offset="0.5"/>
    </component>
    <component name="S" kind="0" x="250" y="100">
      <port name="a" kind="power" direction="in" side="left" offset="0.5"/>
      <port name="k" kind="power" direction="out" side="top" offset="0.5"/>
      <port name="o" kind="power" direction="out" side="right" offset="0.5"/>
    </component>
    <component name="Mass" kind="I" x="100" y="20"><property name="f" value="p/m"/></component>
    <component name="Drag" kind="R" x="100" y="180"><property name="e" value="0.05*f"/></component>
    <component name="Spring" kind="C" x="250" y="20"><property name="e" value="k*q"/></component>
    <bond from="left" to="J.a"/>
    <bond from="J.m" to="Mass.p"/>
    <bond from="J.d" to="Drag.p"/>
    <bond from="J.o" to="S.a"/>
    <bond from="S.k" to="Spring.p"/>
    <bond from="S.o" to="right"/>
  </document>
</component-definition>
)";

void writeChain(const fs::path& file, int cells) {
  std::ofstream out(file);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<bondgraph version=\"1\" name=\"chain"
      << cells << "\">\n  <library path=\".\"/>\n"
      << "  <run end=\"1\" interval=\"0.01\" max-step=\"0.01\" rtol=\"1e-06\" atol=\"1e-08\"/>\n"
      << "  <document>\n    <component name=\"F\" kind=\"SE\" x=\"0\" y=\"0\">"
      << "<property name=\"e\" value=\"sin(t)\"/></component>\n";
  for (int i = 0; i < cells; ++i) {
    out << "    <component name=\"C" << i << "\" kind=\"word\" ref=\"Cell\" x=\"" << 100 * (i + 1)
        << "\" y=\"0\"><port name=\"left\" kind=\"power\" direction=\"in\" side=\"left\" "
           "offset=\"0.5\"/><port name=\"right\" kind=\"power\" direction=\"out\" side=\"right\" "
           "offset=\"0.5\"/></component>\n";
  }
  out << "    <component name=\"W\" kind=\"R\" x=\"" << 100 * (cells + 1) << "\" y=\"0\">"
      << "<property name=\"e\" value=\"10*f\"/></component>\n"
      << "    <bond from=\"F.p\" to=\"C0.left\"/>\n";
  for (int i = 0; i + 1 < cells; ++i) {
    out << "    <bond from=\"C" << i << ".right\" to=\"C" << i + 1 << ".left\"/>\n";
  }
  out << "    <bond from=\"C" << cells - 1 << ".right\" to=\"W.p\"/>\n  </document>\n"
      << "  <output name=\"x\" expression=\"C" << cells - 1 << ".Spring.q\"/>\n</bondgraph>\n";
}

// the number that follows `key` in `text`, or NaN
double numberAfter(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + key.size(), nullptr);
}

// the number that starts the line ending in `name` (a line of `info --timings`), or NaN
double timingOf(const std::string& text, const std::string& name) {
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.size() >= name.size() && line.ends_with(name))
      return std::strtod(line.c_str(), nullptr);
  }
  return std::nan("");
}

struct Row {
  int cells = 0;
  double compile = 0, solve = 0, process = 0;
  long infoKiB = 0, runKiB = 0;
};

std::vector<int> parseSizes(const std::string& text) {
  std::vector<int> sizes;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) sizes.push_back(std::stoi(item));
  return sizes;
}

}  // namespace

int main(int argc, char** argv) {
  QGuiApplication app(argc, argv);
  std::vector<int> sizes{10, 100, 1000, 10000, 50000};
  fs::path folder = fs::temp_directory_path() / "bondsim-scale";
  std::string cli = BONDSIM_CLI;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--sizes") sizes = parseSizes(argv[i + 1]);
    if (a == "--out") folder = argv[i + 1];
    if (a == "--cli") cli = argv[i + 1];
  }
  fs::create_directories(folder);
  std::ofstream(folder / "Cell.bgc") << kCell;
  std::vector<Row> rows;
  std::printf("%8s %10s %10s %10s %10s %12s %12s\n", "cells", "equations", "compile s", "solve s",
              "process s", "info peak MiB", "run peak MiB");
  for (int cells : sizes) {
    const fs::path model = folder / ("chain" + std::to_string(cells) + ".bgm");
    writeChain(model, cells);
    const Process info = runTimed({cli, "info", model.string(), "--timings"}, folder / "info.log");
    const Process solve = runTimed(
        {cli, "run", model.string(), "--out", (folder / "chain.csv").string()}, folder / "run.log");
    if (info.status != 0 || solve.status != 0) {
      std::fprintf(stderr, "scale_bench: N = %d failed:\n%s\n%s\n", cells, info.output.c_str(),
                   solve.output.c_str());
      return 1;
    }
    Row row{cells,
            timingOf(info.output, "  total"),
            numberAfter(solve.output, "wall time "),
            solve.wallSeconds,
            info.peakKiB,
            solve.peakKiB};
    rows.push_back(row);
    std::printf("%8d %10d %10.3f %10.3f %10.3f %12.1f %12.1f\n", cells, 2 * cells, row.compile,
                row.solve, row.process, row.infoKiB / 1024.0, row.runKiB / 1024.0);
    std::fflush(stdout);
  }
  // growth per decade of N: 10 for linear, 100 for quadratic
  std::printf("\ngrowth per decade of N (10 = linear):\n%8s %10s %10s %10s %10s\n", "from",
              "compile", "solve", "process", "memory");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const Row& a = rows[i - 1];
    const Row& b = rows[i];
    const double decades = std::log10(static_cast<double>(b.cells) / a.cells);
    const auto per = [decades](double x, double y) { return std::pow(y / x, 1.0 / decades); };
    std::printf("%8d %10.2f %10.2f %10.2f %10.2f\n", a.cells, per(a.compile, b.compile),
                per(a.solve, b.solve), per(a.process, b.process),
                per(static_cast<double>(a.runKiB), static_cast<double>(b.runKiB)));
  }
  std::ofstream csv(folder / "scale.csv");
  csv << "cells,ida_equations,compile_s,solve_s,process_s,info_peak_kib,run_peak_kib\n";
  bondsim::ui::PlotData plot{"Chain of N cells: time against size (log-log)",
                             "log10 N (cells)",
                             "log10 seconds",
                             {},
                             false};
  bondsim::ui::PlotSeries compile{"compile (info --timings)", {}, {}, false},
      solveSeries{"1 s solve", {}, {}, false}, process{"whole run process", {}, {}, false};
  for (const Row& r : rows) {
    char line[160];
    std::snprintf(line, sizeof line, "%d,%d,%.6g,%.6g,%.6g,%ld,%ld\n", r.cells, 2 * r.cells,
                  r.compile, r.solve, r.process, r.infoKiB, r.runKiB);
    csv << line;
    const double x = std::log10(static_cast<double>(r.cells));
    for (auto [series, value] : {std::pair{&compile, r.compile}, std::pair{&solveSeries, r.solve},
                                 std::pair{&process, r.process}}) {
      series->x.push_back(x);
      series->y.push_back(std::log10(std::max(value, 1e-4)));
    }
  }
  plot.series = {compile, solveSeries, process};
  bondsim::ui::savePlotPng(plot, 900, 560, QString::fromStdString((folder / "scale.png").string()));
  std::printf("\nscale_bench: wrote %s and %s\n", (folder / "scale.csv").c_str(),
              (folder / "scale.png").c_str());
  return 0;
}
