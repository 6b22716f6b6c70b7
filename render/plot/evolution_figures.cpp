#include "render/plot/evolution_figures.hpp"

#include <algorithm>
#include <stdexcept>

#include "render/plot/figure_builder.hpp"
#include "render/plot/gnuplot_text.hpp"

namespace pdw::plot {
namespace {

const char* const kColours[] = {"#3182bd", "#e6550d", "#31a354", "#756bb1"};
constexpr int kLabelRows = 3;

}  // namespace

std::vector<StageBoundary> stage_boundaries(const std::vector<double>& generation,
                                            const std::vector<std::string>& stage) {
  std::vector<StageBoundary> out;
  for (std::size_t k = 1; k < generation.size() && k < stage.size(); ++k) {
    if (stage[k] != stage[k - 1]) out.push_back({generation[k] - 0.5, stage[k]});
  }
  return out;
}

Figure generation_figure(const std::string& name, const GenerationData& data,
                         const FigureOptions& options) {
  if (data.generation.empty() || data.curves.empty()) {
    throw std::invalid_argument("generation figure '" + name + "': no generation or no curve");
  }
  if (!data.stage.empty() && data.stage.size() != data.generation.size()) {
    throw std::invalid_argument("generation figure '" + name + "': stage and generation differ in length");
  }
  FigureBuilder b(name, data.title, options);
  b.title(data.title);
  b.xlabel("generation");
  b.ylabel(data.ylabel);
  // One curve is named by the y label; a key only tells several apart.
  b.command(data.curves.size() > 1 ? "set key outside right top vertical box Left reverse width 2" : "unset key");
  b.command("set autoscale xfix");
  const auto boundaries = stage_boundaries(data.generation, data.stage);
  // Stage labels on three rows in turn, so that the names of stages a few generations apart do
  // not print over each other; room above the curves for as many rows as there are labels.
  const std::size_t rows = std::min<std::size_t>(boundaries.size() + 1, kLabelRows);
  b.command("set offsets graph 0.01, graph 0.01, graph " + number(static_cast<double>(5 + 6 * rows) / 100) + ", graph 0.02");
  const auto label_height = [](int tag) { return number(static_cast<double>(96 - 6 * ((tag - 1) % kLabelRows)) / 100); };
  // Generations are whole numbers: no tic between two of them.
  if (data.generation.back() - data.generation.front() <= 10) b.command("set xtics 1");
  int tag = 1;
  if (!data.stage.empty()) {
    b.command("set label " + std::to_string(tag) + " " + single_quoted("stage " + data.stage.front()) + " at " +
              number(data.generation.front()) + ", graph " + label_height(tag) + " offset 0.5,0 textcolor rgb '#636363'");
    ++tag;
  }
  for (const auto& boundary : boundaries) {
    b.command("set arrow " + std::to_string(tag) + " from " + number(boundary.at) + ", graph 0 to " +
              number(boundary.at) + ", graph 1 nohead dashtype 2 linecolor rgb '#636363'");
    b.command("set label " + std::to_string(tag) + " " + single_quoted("stage " + boundary.stage) + " at " +
              number(boundary.at) + ", graph " + label_height(tag) + " offset 0.5,0 textcolor rgb '#636363'");
    ++tag;
  }
  for (std::size_t c = 0; c < data.curves.size(); ++c) {
    const auto& curve = data.curves[c];
    if (curve.values.size() != data.generation.size()) {
      throw std::invalid_argument("generation figure '" + name + "': curve '" + curve.label +
                                  "' has a different length than generation");
    }
    const int block = b.add_block("generation " + curve.label, {data.generation, curve.values});
    b.plot("data " + index(block) + " using 1:2 with linespoints pointtype 7 pointsize 0.5 linewidth 1.5 "
           "linecolor rgb '" + kColours[c % std::size(kColours)] + "' title " + single_quoted(curve.label));
  }
  return b.finish();
}

}  // namespace pdw::plot
