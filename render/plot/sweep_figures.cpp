#include "render/plot/sweep_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "render/plot/figure_builder.hpp"
#include "render/plot/gnuplot_text.hpp"

namespace pdw::plot {
namespace {

constexpr double gap = std::numeric_limits<double>::quiet_NaN();  // breaks a gnuplot line

// One colour per period 1, 2, 4, 8, ...; repeated after that.
const char* colour(int period) {
  static const char* const colours[] = {"#3182bd", "#e6550d", "#31a354", "#756bb1", "#d6616b", "#636363"};
  int level = 0;
  while ((1 << (level + 1)) <= period) ++level;
  return colours[level % 6];
}

double value(const std::vector<double>& step_periods, const std::vector<std::vector<double>>& states,
             std::size_t j, int coordinate) {
  if (coordinate < 0) return step_periods[j];
  const auto c = static_cast<std::size_t>(coordinate);
  return c < states[j].size() ? states[j][c] : gap;
}

// A polyline split by NaN rows wherever the run of segments is interrupted.
struct Polyline {
  std::vector<double> x, y;
  long last = -2;
  void segment(long i, double x0, double y0, double x1, double y1) {
    if (last != i) {
      if (!x.empty()) {
        x.push_back(gap);
        y.push_back(gap);
      }
      x.push_back(x0);
      y.push_back(y0);
    }
    x.push_back(x1);
    y.push_back(y1);
    last = i + 1;
  }
  void strand_end() { last = -2; }
};

std::string quantity_label(const SweepSummary& s, int coordinate) {
  if (coordinate < 0) return "step period";
  const auto c = static_cast<std::size_t>(coordinate);
  return c < s.section_coordinates.size() ? s.section_coordinates[c] : "x" + std::to_string(coordinate);
}

}  // namespace

Figure bifurcation_figure(const std::string& name, const SweepSummary& s, int coordinate, const FigureOptions& options) {
  const std::string quantity = quantity_label(s, coordinate);
  FigureBuilder b(name, "bifurcation diagram: " + quantity + " against slope", options);
  b.title("Bifurcation diagram: " + quantity + " against slope");
  b.command("set xlabel " + single_quoted("slope (rad)") + " offset 0,0.8");  // clear of the key below
  b.ylabel(coordinate < 0 ? "step period" : quantity + " just after heel strike");
  // Below the plot, several entries a row: the diagram keeps the full width.
  b.command("set key outside below center horizontal nobox Left reverse width 1 samplen 2");
  b.command("set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05");
  bool drawn = false;

  if (!s.brute_force.empty()) {
    std::vector<double> x, y;
    for (const auto& a : s.brute_force)
      for (std::size_t j = 0; j < a.step_periods.size(); ++j) {
        x.push_back(a.slope);
        y.push_back(value(a.step_periods, a.states, j, coordinate));
      }
    if (!x.empty()) {
      const int block = b.add_block("brute force: slope " + quantity, {x, y});
      const std::string label = s.kept_steps > 0 ? "free walk: last " + std::to_string(s.kept_steps) + " steps per slope"
                                                 : "free walk";
      b.plot("data " + index(block) + " using 1:2 with points pointtype 7 pointsize 0.25 linecolor rgb '#444444' title " +
             single_quoted(label));
      drawn = true;
    }
  }

  std::set<std::pair<int, bool>> titled;
  for (const auto& branch : s.branches) {
    for (const bool stable : {true, false}) {
      Polyline line;
      const std::size_t k = branch.points.empty() ? 0 : branch.points.front().step_periods.size();
      for (std::size_t j = 0; j < k; ++j) {
        for (std::size_t i = 0; i + 1 < branch.points.size(); ++i) {
          const auto& p = branch.points[i];
          const auto& q = branch.points[i + 1];
          if ((p.stable && q.stable) != stable || j >= q.step_periods.size()) continue;
          line.segment(static_cast<long>(i), p.slope, value(p.step_periods, p.states, j, coordinate), q.slope,
                       value(q.step_periods, q.states, j, coordinate));
        }
        line.strand_end();
      }
      if (line.x.empty()) continue;
      const int block = b.add_block("period-" + std::to_string(branch.period) + (stable ? " stable" : " unstable") +
                                        " orbit: slope " + quantity,
                                    {line.x, line.y});
      const bool first = titled.insert({branch.period, stable}).second;
      const std::string title = first ? "title " + single_quoted("period " + std::to_string(branch.period) +
                                                          (stable ? ", stable" : ", unstable"))
                                      : "notitle";
      b.plot("data " + index(block) + " using 1:2 with lines " + (stable ? "dashtype 1 linewidth 2" : "dashtype 2 linewidth 1.2") +
             " linecolor rgb '" + colour(branch.period) + "' " + title);
      drawn = true;
    }
  }

  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> marks;
  for (const auto& m : s.bifurcations) {
    auto& [x, y] = marks[m.kind];
    if (coordinate < 0) {
      for (double t : m.step_periods) {
        x.push_back(m.slope);
        y.push_back(t);
      }
    } else if (static_cast<std::size_t>(coordinate) < m.fixed_point.size()) {
      x.push_back(m.slope);
      y.push_back(m.fixed_point[static_cast<std::size_t>(coordinate)]);
    }
  }
  for (const auto& [kind, xy] : marks) {
    if (xy.first.empty()) continue;
    const int block = b.add_block(kind + " points: slope " + quantity, {xy.first, xy.second});
    b.plot("data " + index(block) + " using 1:2 with points pointtype 6 pointsize 1.6 linewidth 1.5 linecolor rgb '#000000' title " +
           single_quoted(kind));
    drawn = true;
  }
  if (s.fell_at) {
    b.command("set arrow 1 from " + number(*s.fell_at) + ", graph 0 to " + number(*s.fell_at) +
              ", graph 1 nohead dashtype 3 linecolor rgb '#b2182b'");
    char slope[32];
    std::snprintf(slope, sizeof slope, "%.6g", *s.fell_at);
    b.command("set label 1 " + single_quoted(std::string("free walk falls at ") + slope) + " at " + number(*s.fell_at) +
              ", graph 0.04 right offset -0.5,0 textcolor rgb '#b2182b'");
  }
  if (!drawn) throw std::invalid_argument("bifurcation figure '" + name + "': no branch and no brute-force point");
  return b.finish();
}

Figure multiplier_figure(const std::string& name, const SweepSummary& s, const FigureOptions& options) {
  FigureBuilder b(name, "Floquet multiplier moduli against slope", options);
  b.title("Floquet multipliers along the branches");
  b.xlabel("slope (rad)");
  b.ylabel("|multiplier| (free multipliers; below 1 is stable)");
  b.command("set key top left opaque box Left reverse width 1 samplen 2");
  b.command("set logscale y");
  b.command("set format y '%g'");
  double lo = INFINITY, hi = -INFINITY;
  std::set<int> titled;
  for (const auto& branch : s.branches) {
    std::size_t rank_count = 0;
    for (const auto& p : branch.points) {
      rank_count = std::max(rank_count, p.moduli.size());
      lo = std::min(lo, p.slope);
      hi = std::max(hi, p.slope);
    }
    for (std::size_t r = 0; r < rank_count; ++r) {
      std::vector<double> x, y;
      for (const auto& p : branch.points) {
        std::vector<double> m = p.moduli;
        std::sort(m.rbegin(), m.rend());
        x.push_back(p.slope);
        y.push_back(r < m.size() && m[r] > 0.0 ? m[r] : gap);
      }
      const int block = b.add_block("period-" + std::to_string(branch.period) + " branch, multiplier " +
                                        std::to_string(r + 1) + " by modulus: slope |lambda|",
                                    {x, y});
      const bool first = r == 0 && titled.insert(branch.period).second;
      b.plot("data " + index(block) + " using 1:2 with lines linewidth " + (r == 0 ? "2" : "1") + " linecolor rgb '" +
             colour(branch.period) + "' " + (first ? "title " + single_quoted("period " + std::to_string(branch.period)) : "notitle"));
    }
  }
  if (!(lo <= hi)) throw std::invalid_argument("multiplier figure '" + name + "': no branch point");
  const int unit = b.add_block("unit line: slope |lambda|", {{lo, hi}, {1.0, 1.0}});
  b.plot("data " + index(unit) + " using 1:2 with lines dashtype 2 linewidth 1 linecolor rgb '#888888' title '|multiplier| = 1'");
  return b.finish();
}

}  // namespace pdw::plot
