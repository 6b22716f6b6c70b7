#include "render/plot/trajectory_figures.hpp"

#include <cctype>
#include <stdexcept>

#include "render/plot/figure_builder.hpp"
#include "render/plot/gnuplot_text.hpp"

namespace pdw::plot {
namespace {

// Colours that stay apart for up to six curves; repeated after that.
const char* const kColours[] = {"#3182bd", "#e6550d", "#31a354", "#756bb1", "#636363", "#d6616b"};
const char* const kPale[] = {"#c6dbef", "#fdd0a2", "#c7e9c0", "#dadaeb", "#d9d9d9", "#f4c6c9"};

}  // namespace

Figure hip_height_figure(const std::string& name, const HipHeightData& data,
                         const FigureOptions& options) {
  if (data.time.empty() || data.time.size() != data.height.size() ||
      data.strike_time.size() != data.strike_height.size()) {
    throw std::invalid_argument("hip height figure '" + name + "': no samples or lengths differ");
  }
  const std::string& body = data.body;
  const std::string title = std::string(1, static_cast<char>(std::toupper(static_cast<unsigned char>(body[0])))) + body.substr(1) + " height";
  FigureBuilder b(name, body + " height against time", options);
  b.title(data.window.empty() ? title : title + ": " + data.window);
  b.xlabel("time");
  b.ylabel(body + " height above the slope");
  b.command("set key outside right top vertical box Left reverse width 2");
  b.command("set autoscale xfix");
  b.command("set offsets 0, 0, graph 0.05, graph 0.05");
  const int samples = b.add_block("t " + body + "_height", {data.time, data.height});
  b.plot("data " + index(samples) +
         " using 1:2 with lines linewidth 1.5 linecolor rgb '#3182bd' title " + single_quoted(body));
  if (!data.strike_time.empty()) {
    const int strikes = b.add_block("heel strikes: t " + body + "_height", {data.strike_time, data.strike_height});
    b.plot("data " + index(strikes) + " using 1:2 with points pointtype 9 pointsize 1.2 "
           "linecolor rgb '#e6550d' title 'heel strike (" + std::to_string(data.strike_time.size()) + ")'");
  }
  return b.finish();
}

Figure phase_portrait_figure(const std::string& name, const PhasePortraitData& data,
                             const FigureOptions& options) {
  if (data.curves.empty() || data.time.empty()) {
    throw std::invalid_argument("phase portrait '" + name + "': no curve or no sample");
  }
  FigureBuilder b(name, data.title, options);
  b.title(data.title);
  b.xlabel("angle (rad)");
  b.ylabel("angular rate (rad per time unit)");
  b.command("set key top right opaque box Left reverse width 2");
  for (std::size_t c = 0; c < data.curves.size(); ++c) {
    const PhaseCurve& curve = data.curves[c];
    if (curve.angle.size() != data.time.size() || curve.rate.size() != data.time.size()) {
      throw std::invalid_argument("phase portrait '" + name + "': curve '" + curve.label +
                                  "' has a different number of samples than time");
    }
    std::vector<double> early_a, early_r, late_a, late_r;
    for (std::size_t k = 0; k < data.time.size(); ++k) {
      const bool early = data.cycle_start_time && data.time[k] < *data.cycle_start_time;
      (early ? early_a : late_a).push_back(curve.angle[k]);
      (early ? early_r : late_r).push_back(curve.rate[k]);
    }
    // The last transient sample starts the cycle too, so the two parts join without a gap.
    if (!early_a.empty() && !late_a.empty()) {
      late_a.insert(late_a.begin(), early_a.back());
      late_r.insert(late_r.begin(), early_r.back());
    }
    const std::size_t colour = c % std::size(kColours);
    if (!early_a.empty()) {
      const int block = b.add_block(curve.label + " transient: angle rate", {early_a, early_r});
      b.plot("data " + index(block) + " using 1:2 with lines linewidth 1 linecolor rgb '" +
             kPale[colour] + "' title " + single_quoted(curve.label + ", transient"));
    }
    if (!late_a.empty()) {
      const int block = b.add_block(curve.label + (data.cycle_start_time ? " limit cycle" : "") +
                                        ": angle rate",
                                    {late_a, late_r});
      b.plot("data " + index(block) + " using 1:2 with lines linewidth 2 linecolor rgb '" +
             kColours[colour] + "' title " +
             single_quoted(data.cycle_start_time && !early_a.empty() ? curve.label + ", after the transient"
                                                              : curve.label));
    }
  }
  return b.finish();
}

}  // namespace pdw::plot
