#include "render/plot/return_map_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "render/plot/figure_builder.hpp"
#include "render/plot/gnuplot_text.hpp"

namespace pdw::plot {
namespace {

std::string with_unit(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " (" + unit + ")";
}

}  // namespace

std::pair<double, double> return_map_range(const ReturnMapData& data) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const auto take = [&](double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  for (double v : data.current) take(v);
  for (double v : data.next) take(v);
  for (const auto& [a, b] : data.marks) {
    take(a);
    take(b);
  }
  if (!(lo <= hi)) return {-1.0, 1.0};  // no finite value: any range draws nothing
  const double pad = hi > lo ? 0.05 * (hi - lo) : 1e-3 * std::max(1.0, std::abs(lo));
  return {lo - pad, hi + pad};
}

Figure return_map_figure(const std::string& name, const ReturnMapData& data,
                         const FigureOptions& options) {
  if (data.current.size() != data.next.size() || data.current.size() != data.transient.size()) {
    throw std::invalid_argument("return map '" + name + "': x(n), x(n+1) and transient differ in length");
  }
  if (data.current.empty() && data.marks.empty()) {
    throw std::invalid_argument("return map '" + name + "': no points");
  }
  FigureBuilder b(name, "return map x(n+1) against x(n) of " + data.quantity, options);
  b.title("Return map: " + data.quantity);
  b.xlabel(with_unit(data.quantity + " at step n", data.unit));
  b.ylabel(with_unit(data.quantity + " at step n+1", data.unit));
  const auto [lo, hi] = return_map_range(data);
  b.command("set size square");
  b.command("set xrange [" + number(lo) + ":" + number(hi) + "]");
  b.command("set yrange [" + number(lo) + ":" + number(hi) + "]");
  b.command("set key top left opaque box Left reverse width 2");

  const int identity = b.add_block("identity line: x(n) x(n+1)", {{lo, hi}, {lo, hi}});
  b.plot("data " + index(identity) +
         " using 1:2 with lines dashtype 2 linewidth 1 linecolor rgb '#888888' title 'x(n+1) = x(n)'");

  std::vector<double> tc, tn, cc, cn;
  for (std::size_t k = 0; k < data.current.size(); ++k) {
    (data.transient[k] ? tc : cc).push_back(data.current[k]);
    (data.transient[k] ? tn : cn).push_back(data.next[k]);
  }
  if (!tc.empty()) {
    const int block = b.add_block("transient steps: x(n) x(n+1)", {tc, tn});
    b.plot("data " + index(block) +
           " using 1:2 with points pointtype 6 pointsize 1.2 linecolor rgb '#e6550d' title "
           "'transient (" + std::to_string(tc.size()) + ")'");
  }
  if (!cc.empty()) {
    const int block = b.add_block("converged steps: x(n) x(n+1)", {cc, cn});
    b.plot("data " + index(block) +
           " using 1:2 with points pointtype 7 pointsize 0.8 linecolor rgb '#3182bd' title "
           "'after the transient (" + std::to_string(cc.size()) + ")'");
  }
  if (!data.marks.empty()) {
    std::vector<double> mx, my;
    for (const auto& [a, b2] : data.marks) {
      mx.push_back(a);
      my.push_back(b2);
    }
    const int block = b.add_block(data.marks_label + ": x(n) x(n+1)", {mx, my});
    b.plot("data " + index(block) +
           " using 1:2 with points pointtype 12 pointsize 3 linewidth 2 linecolor rgb '#000000' title " +
           single_quoted(data.marks_label));
  }
  return b.finish();
}

}  // namespace pdw::plot
