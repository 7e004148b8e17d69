#include "collect_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "csv_writer.h"
#include "plot_loader.h"
#include "plot_output.h"
#include "run_metric.h"
#include "sweep_manifest.h"

namespace bondsim::cli {

namespace fs = std::filesystem;

std::optional<std::string> parseCollectOptions(const std::vector<std::string>& args,
                                               CollectOptions& out) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string* into = a == "--metric"      ? nullptr
                        : a == "--out"       ? &out.csv
                        : a == "--plot"      ? &out.plot
                        : a == "--plot-size" ? &out.plotSize
                                             : nullptr;
    if (a == "--metric" || into != nullptr) {
      if (i + 1 >= args.size()) return "option " + a + " needs a value";
      if (into == nullptr)
        out.metrics.push_back(args[++i]);
      else
        *into = args[++i];
    } else if (!a.empty() && a.front() == '-') {
      return "unknown option '" + a + "' for 'collect' (see --help)";
    } else if (out.dir.empty()) {
      out.dir = a;
    } else {
      return "unexpected argument '" + a + "': one sweep folder only";
    }
  }
  if (out.dir.empty()) return "'collect' needs a sweep folder";
  if (out.metrics.empty()) return "'collect' needs at least one --metric";
  return std::nullopt;
}

namespace {

// the scatter: metric 0 over parameter 0, a series per value of parameter 1
void savePlot(const CollectOptions& o, const std::vector<SweepRun>& runs,
              const std::vector<std::vector<double>>& metrics) {
  const auto [w, h] = plotSize(o.plotSize);
  ui::PlotData plot;
  plot.title = o.metrics.front() + " over the sweep";
  const auto& first = runs.front().sets;
  plot.xLabel = first.empty() ? "run" : first[0].first;
  plot.yLabel = o.metrics.front();
  std::map<double, size_t> seriesOf;  // value of the second parameter -> series
  for (size_t r = 0; r < runs.size(); ++r) {
    const auto& sets = runs[r].sets;
    const double group = sets.size() > 1 ? sets[1].second : 0.0;
    if (!seriesOf.count(group)) {
      seriesOf[group] = plot.series.size();
      plot.series.push_back(
          {sets.size() > 1 ? sets[1].first + " = " + formatCsvNumber(group) : o.metrics.front(),
           {},
           {},
           true});
    }
    ui::PlotSeries& s = plot.series[seriesOf[group]];
    s.x.push_back(sets.empty() ? static_cast<double>(r + 1) : sets[0].second);
    s.y.push_back(metrics[r][0]);
  }
  // a legend for at most 8 groups (Monte Carlo draws would make one per run)
  if (plot.series.size() > 8) {
    ui::PlotSeries all{o.metrics.front(), {}, {}, true};
    for (const auto& s : plot.series) {
      all.x.insert(all.x.end(), s.x.begin(), s.x.end());
      all.y.insert(all.y.end(), s.y.begin(), s.y.end());
    }
    plot.series = {all};
  }
  savePlotImage(plot, w, h, o.plot);
}

}  // namespace

int runCollect(const CollectOptions& given, std::ostream& out, std::ostream& err) {
  CollectOptions o = given;
  const fs::path dir(o.dir);
  if (o.csv.empty()) o.csv = (dir / "results.csv").string();
  if (o.plot.empty()) o.plot = (dir / "results.png").string();
  try {
    std::vector<RunMetric> metrics;
    for (const std::string& m : o.metrics) metrics.emplace_back(m);
    const auto runs = readManifest(dir / "manifest.txt");
    if (runs.empty()) throw std::runtime_error((dir / "manifest.txt").string() + ": no runs");
    std::vector<std::string> header{"id"};
    for (const auto& [name, value] : runs.front().sets) header.push_back(name);
    for (const std::string& m : o.metrics) header.push_back(m);
    std::vector<std::vector<double>> values;
    int missing = 0;
    for (const SweepRun& run : runs) {
      const fs::path file = dir / "runs" / (run.id + ".csv");
      std::vector<double> row(metrics.size(), std::nan(""));
      if (fs::exists(file)) {
        const ResultTable table = readResultTable(file.string());
        for (size_t m = 0; m < metrics.size(); ++m) row[m] = metrics[m].evaluate(table);
      } else {
        ++missing;
        err << "bondsim-cli: collect: no results for run " << run.id << " (" << file.string()
            << ")\n";
      }
      values.push_back(row);
    }
    std::ofstream csv(o.csv, std::ios::binary | std::ios::trunc);
    for (size_t k = 0; k < header.size(); ++k) csv << (k ? "," : "") << csvCell(header[k]);
    csv << "\n";
    for (size_t r = 0; r < runs.size(); ++r) {
      csv << runs[r].id;
      for (const auto& [name, value] : runs[r].sets) csv << "," << formatCsvNumber(value);
      for (double v : values[r]) csv << "," << formatCsvNumber(v);
      csv << "\n";
    }
    if (!csv.flush()) throw std::runtime_error(o.csv + ": cannot write");
    savePlot(o, runs, values);
    out << "bondsim-cli: collect: " << runs.size() - missing << " of " << runs.size()
        << " runs into " << o.csv << " and " << o.plot << "\n";
    return missing == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    err << "bondsim-cli: collect: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace bondsim::cli
