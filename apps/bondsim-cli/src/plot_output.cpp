#include "plot_output.h"

#include <charconv>
#include <memory>
#include <stdexcept>

#include "plot_loader.h"

namespace bondsim::cli {

PlotCollector::PlotCollector(std::vector<std::string> channels, std::vector<std::string> outputs)
    : channels_(std::move(channels)), outputs_(std::move(outputs)) {
  values_.resize(channels_.empty() ? outputs_.size() : channels_.size());
  all_.resize(channels_.size() + outputs_.size());
}

void PlotCollector::add(const dae::OutputRow& row) {
  time_.push_back(row.time);
  const std::vector<double>& src = channels_.empty() ? row.outputs : row.channels;
  for (size_t i = 0; i < values_.size() && i < src.size(); ++i) values_[i].push_back(src[i]);
  for (size_t i = 0; i < row.channels.size(); ++i) all_[i].push_back(row.channels[i]);
  for (size_t i = 0; i < row.outputs.size(); ++i)
    all_[channels_.size() + i].push_back(row.outputs[i]);
}

std::pair<int, int> plotSize(const std::string& size) {
  int w = 0, h = 0;
  const size_t x = size.find('x');
  if (x == std::string::npos ||
      std::from_chars(size.data(), size.data() + x, w).ec != std::errc() ||
      std::from_chars(size.data() + x + 1, size.data() + size.size(), h).ec != std::errc()) {
    throw std::runtime_error("--plot-size expects WxH, got '" + size + "'");
  }
  return {w, h};
}

void PlotCollector::save(const std::string& file, const std::string& size,
                         const std::string& title) const {
  const auto [w, h] = plotSize(size);
  ui::PlotData plot;
  plot.title = title;
  plot.xLabel = "time [s]";
  const std::vector<std::string>& names = channels_.empty() ? outputs_ : channels_;
  for (size_t i = 0; i < values_.size(); ++i) {
    plot.series.push_back({names[i], time_, values_[i]});
  }
  savePlotImage(plot, w, h, file);
}

void PlotCollector::saveXY(const std::string& file, const std::string& size,
                           const std::string& title, const std::vector<std::string>& pairs) const {
  const auto [w, h] = plotSize(size);
  auto column = [&](const std::string& name) -> const std::vector<double>& {
    for (size_t i = 0; i < channels_.size(); ++i) {
      if (channels_[i] == name) return all_[i];
    }
    for (size_t i = 0; i < outputs_.size(); ++i) {
      if (outputs_[i] == name) return all_[channels_.size() + i];
    }
    throw std::runtime_error("--plot-xy: no channel or output named '" + name + "'");
  };
  ui::PlotData plot;
  plot.title = title;
  plot.equalAspect = true;
  for (const std::string& pair : pairs) {
    const size_t colon = pair.find(':');
    if (colon == std::string::npos) {
      throw std::runtime_error("--plot-xy expects X:Y pairs, got '" + pair + "'");
    }
    const std::string x = pair.substr(0, colon), y = pair.substr(colon + 1);
    plot.series.push_back({y + " over " + x, column(x), column(y)});
    if (plot.xLabel.empty()) plot.xLabel = x, plot.yLabel = y;
  }
  savePlotImage(plot, w, h, file);
}

}  // namespace bondsim::cli
