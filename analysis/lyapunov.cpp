#include "analysis/lyapunov.hpp"

#include <nanoflann.hpp>
#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <complex>
#include <limits>
#include <numeric>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

// Points stored row by row, as nanoflann's dataset.
struct Cloud {
  const double* data;
  std::size_t count;
  std::size_t dimension;
  std::size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(std::size_t i, std::size_t k) const { return data[i * dimension + k]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, -1, std::size_t>;

// The nearest point more than `window` samples away from the query (and not at distance 0: a
// repeated point has no direction to diverge along).
struct OutsideWindow {
  std::size_t query, window;
  double best = std::numeric_limits<double>::max();
  std::size_t index = std::numeric_limits<std::size_t>::max();
  bool addPoint(double distance, std::size_t i) {
    const std::size_t apart = i > query ? i - query : query - i;
    if (apart > window && distance > 0 && distance < best) {
      best = distance;
      index = i;
    }
    return true;
  }
  double worstDist() const { return best; }
  bool full() const { return index != std::numeric_limits<std::size_t>::max(); }
};

OutsideWindow nearest_outside(const Tree& tree, const double* point, std::size_t query, std::size_t window) {
  OutsideWindow result{query, window};
  tree.findNeighbors(result, point, nanoflann::SearchParams());
  return result;
}

std::vector<double> delay_embedding(const std::vector<double>& x, int dimension, int delay, std::size_t count) {
  std::vector<double> points(count * dimension);
  for (std::size_t n = 0; n < count; ++n)
    for (int k = 0; k < dimension; ++k) points[n * dimension + k] = x[n + static_cast<std::size_t>(k) * delay];
  return points;
}

double standard_deviation(const std::vector<double>& x) {
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - mean) * (v - mean);
  return std::sqrt(s / static_cast<double>(x.size()));
}

// Least-squares slope and intercept of y over [first, last].
std::pair<double, double> line_fit(const std::vector<double>& y, int first, int last) {
  const double n = last - first + 1;
  double si = 0, sy = 0, sii = 0, siy = 0;
  for (int i = first; i <= last; ++i) {
    si += i;
    sy += y[i];
    sii += static_cast<double>(i) * i;
    siy += i * y[i];
  }
  const double slope = (n * siy - si * sy) / (n * sii - si * si);
  return {slope, (sy - slope * si) / n};
}

int first_minimum(const std::vector<double>& ami) {
  for (std::size_t l = 1; l + 1 < ami.size(); ++l)
    if (ami[l] < ami[l - 1] && ami[l] <= ami[l + 1]) return static_cast<int>(l);
  // No minimum: the lag where it falls below 1/e of I(0).
  for (std::size_t l = 1; l < ami.size(); ++l)
    if (ami[l] < ami[0] / std::exp(1.0)) return static_cast<int>(l);
  return 0;
}

}  // namespace

std::vector<double> average_mutual_information(const std::vector<double>& x, int max_lag, int bins) {
  std::vector<double> out;
  if (x.size() < 2 || bins < 2) return out;
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const double width = (*hi - *lo) / bins;
  std::vector<int> bin(x.size());
  for (std::size_t n = 0; n < x.size(); ++n)
    bin[n] = width > 0 ? std::min(bins - 1, static_cast<int>((x[n] - *lo) / width)) : 0;
  std::vector<double> joint(static_cast<std::size_t>(bins) * bins), pa(bins), pb(bins);
  for (int lag = 0; lag <= max_lag && static_cast<std::size_t>(lag) < x.size() - 1; ++lag) {
    std::fill(joint.begin(), joint.end(), 0.0);
    std::fill(pa.begin(), pa.end(), 0.0);
    std::fill(pb.begin(), pb.end(), 0.0);
    const std::size_t count = x.size() - lag;
    for (std::size_t n = 0; n < count; ++n) {
      joint[static_cast<std::size_t>(bin[n]) * bins + bin[n + lag]] += 1.0;
      pa[bin[n]] += 1.0;
      pb[bin[n + lag]] += 1.0;
    }
    double info = 0.0;
    for (int a = 0; a < bins; ++a)
      for (int b = 0; b < bins; ++b)
        if (const double p = joint[static_cast<std::size_t>(a) * bins + b]; p > 0)
          info += p / count * std::log2(p * count / (pa[a] * pb[b]));
    out.push_back(info);
  }
  return out;
}

std::vector<double> false_nearest_neighbours(const std::vector<double>& x, int delay, int max_dimension,
                                             int theiler_window, int queries) {
  std::vector<double> out;
  const std::size_t span = static_cast<std::size_t>(max_dimension) * delay;
  if (x.size() <= span + 2 || queries < 1) return out;
  const std::size_t count = x.size() - span;
  const double sigma = standard_deviation(x);
  const std::size_t stride = std::max<std::size_t>(1, count / queries);
  for (int m = 1; m <= max_dimension; ++m) {
    const auto points = delay_embedding(x, m, delay, count);
    const Cloud cloud{points.data(), count, static_cast<std::size_t>(m)};
    const Tree tree(m, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    int tested = 0, false_ones = 0;
    for (std::size_t j = 0; j < count; j += stride) {
      const auto near = nearest_outside(tree, &points[j * m], j, theiler_window);
      if (!near.full()) continue;
      const double r = std::sqrt(near.best);
      const double extra = std::abs(x[j + static_cast<std::size_t>(m) * delay] - x[near.index + static_cast<std::size_t>(m) * delay]);
      ++tested;
      if (extra / r > 15.0 || std::sqrt(r * r + extra * extra) / sigma > 2.0) ++false_ones;
    }
    out.push_back(tested > 0 ? static_cast<double>(false_ones) / tested : 1.0);
  }
  return out;
}

double mean_period(const std::vector<double>& x) {
  if (x.size() < 4) return 0.0;
  // Rosenstein's Theiler window: the reciprocal of the mean frequency of the power spectrum.
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  std::vector<double> centred(x.size());
  std::transform(x.begin(), x.end(), centred.begin(), [mean](double v) { return v - mean; });
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, centred);
  double power = 0.0, moment = 0.0;
  for (std::size_t k = 1; k <= x.size() / 2; ++k) {
    const double p = std::norm(spectrum[k]);
    power += p;
    moment += static_cast<double>(k) * p;
  }
  if (!(power > 0)) return 0.0;
  return static_cast<double>(x.size()) * power / moment;
}

std::vector<double> mean_log_divergence(const std::vector<double>& points, int dimension, int theiler_window,
                                        int max_steps) {
  const std::size_t total = points.size() / dimension;
  std::vector<double> y;
  if (max_steps < 1 || total <= static_cast<std::size_t>(max_steps) + 2) return y;
  const std::size_t count = total - max_steps;  // points whose future is known max_steps on
  const Cloud cloud{points.data(), count, static_cast<std::size_t>(dimension)};
  const Tree tree(dimension, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  std::vector<double> sum(max_steps + 1, 0.0);
  std::vector<long> used(max_steps + 1, 0);
  for (std::size_t j = 0; j < count; ++j) {
    const auto near = nearest_outside(tree, &points[j * dimension], j, theiler_window);
    if (!near.full()) continue;
    for (int i = 0; i <= max_steps; ++i) {
      const double* a = &points[(j + i) * dimension];
      const double* b = &points[(near.index + i) * dimension];
      double d2 = 0.0;
      for (int k = 0; k < dimension; ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
      if (d2 > 0) {
        sum[i] += 0.5 * std::log(d2);
        ++used[i];
      }
    }
  }
  for (int i = 0; i <= max_steps; ++i) y.push_back(used[i] > 0 ? sum[i] / used[i] : NAN);
  return y;
}

LinearRegion linear_region(const std::vector<double>& y, double linearity) {
  LinearRegion best;
  const int size = static_cast<int>(y.size());
  if (size < 8) return best;
  const int last = size - 1;
  const int window = std::max(3, last / 50);
  std::vector<double> local;
  for (int i = 0; i + window <= last; ++i) local.push_back(line_fit(y, i, i + window).first);
  const double average = (y[last] - y[0]) / last;
  if (!(average > 0)) return best;
  int best_length = 0, best_first = 0;
  for (int a = 0; a < static_cast<int>(local.size()); ++a) {
    if (!(local[a] > average)) continue;
    double sum = 0.0, lo = local[a], hi = local[a];
    for (int b = a; b < static_cast<int>(local.size()); ++b) {
      sum += local[b];
      lo = std::min(lo, local[b]);
      hi = std::max(hi, local[b]);
      const double mean = sum / (b - a + 1);
      if (!(mean > average) || hi > (1 + linearity) * mean || lo < (1 - linearity) * mean) break;
      if (b - a + 1 > best_length) {
        best_length = b - a + 1;
        best_first = a;
      }
    }
  }
  if (best_length == 0) return best;
  best.first = best_first;
  best.last = best_first + best_length - 1 + window;
  std::tie(best.slope, best.intercept) = line_fit(y, best.first, best.last);
  return best;
}

LyapunovEstimate largest_lyapunov_exponent(const std::vector<std::vector<double>>& columns, double dt,
                                           const LyapunovSettings& s, double stride_time) {
  LyapunovEstimate e;
  e.sample_interval = dt;
  if (columns.empty() || columns.front().empty()) {
    e.failure = "no samples";
    return e;
  }
  if (!(dt > 0)) {
    e.failure = "sample interval " + significant_text(dt, 6) + ", expected > 0";
    return e;
  }
  const std::size_t n = columns.front().size();
  const double period = mean_period(columns.front());
  const double stride_samples = stride_time > 0 ? stride_time / dt : NAN;
  e.stride_time = stride_time > 0 ? stride_time : NAN;
  e.theiler_window = s.theiler_window > 0 ? s.theiler_window : std::max(1, static_cast<int>(std::lround(period)));
  std::vector<double> points;
  if (columns.size() == 1) {
    const auto& x = columns.front();
    e.delay = s.delay;
    if (e.delay <= 0) {
      const int max_lag = s.max_delay > 0 ? s.max_delay : std::max(4, static_cast<int>(period));
      e.mutual_information = average_mutual_information(x, max_lag, s.mutual_information_bins);
      e.delay = std::max(1, first_minimum(e.mutual_information));
      e.delay_from_data = true;
    }
    e.dimension = s.dimension;
    if (e.dimension <= 0) {
      e.false_neighbour_fractions =
          false_nearest_neighbours(x, e.delay, s.max_dimension, e.theiler_window, s.false_neighbour_queries);
      const auto& f = e.false_neighbour_fractions;
      if (f.empty()) {
        e.failure = std::to_string(n) + " samples are too few to embed at delay " + std::to_string(e.delay);
        return e;
      }
      e.dimension = static_cast<int>(std::min_element(f.begin(), f.end()) - f.begin()) + 1;
      for (std::size_t m = 0; m < f.size(); ++m)
        if (f[m] < s.false_neighbour_fraction) {
          e.dimension = static_cast<int>(m) + 1;
          break;
        }
      e.dimension_from_data = true;
    }
    const std::size_t span = static_cast<std::size_t>(e.dimension - 1) * e.delay;
    if (n <= span + 2) {
      e.failure = std::to_string(n) + " samples are too few for an embedding of dimension " +
                  std::to_string(e.dimension) + " at delay " + std::to_string(e.delay);
      return e;
    }
    points = delay_embedding(x, e.dimension, e.delay, n - span);
  } else {
    e.dimension = static_cast<int>(columns.size());
    points.resize(n * columns.size());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double sigma = standard_deviation(columns[c]);
      if (!(sigma > 0)) {
        e.failure = "column " + std::to_string(c) + " of the state is constant";
        return e;
      }
      for (std::size_t i = 0; i < n; ++i) points[i * columns.size() + c] = columns[c][i] / sigma;
    }
  }
  e.points = static_cast<int>(points.size() / e.dimension);
  int steps = s.max_steps;
  if (steps <= 0)
    steps = stride_samples > 0 ? static_cast<int>(std::ceil(12 * stride_samples)) : static_cast<int>(std::ceil(10 * std::max(period, 5.0)));
  steps = std::min(steps, e.points / 2);
  if (steps < 8 || e.points < 4 * e.theiler_window) {
    e.failure = std::to_string(e.points) + " embedded points are too few: the divergence is followed " +
                std::to_string(steps) + " samples (needs >= 8) with a Theiler window of " +
                std::to_string(e.theiler_window) + " samples";
    return e;
  }
  e.divergence = mean_log_divergence(points, e.dimension, e.theiler_window, steps);
  for (double v : e.divergence)
    if (!std::isfinite(v)) {
      e.failure = "no nearest neighbours outside the Theiler window of " + std::to_string(e.theiler_window) + " samples";
      return e;
    }
  e.region = linear_region(e.divergence, s.linearity);
  if (e.region.first == e.region.last) {
    e.failure = "the mean log divergence has no linear region (it does not rise, or not steadily)";
    return e;
  }
  e.exponent = e.region.slope / dt;
  if (stride_samples > 0) {
    const int one = static_cast<int>(std::lround(stride_samples));
    const int four = static_cast<int>(std::lround(4 * stride_samples));
    const int ten = static_cast<int>(std::lround(10 * stride_samples));
    if (one >= 1 && one < static_cast<int>(e.divergence.size())) e.short_term = line_fit(e.divergence, 0, one).first * stride_samples;
    if (ten < static_cast<int>(e.divergence.size()) && ten > four) e.long_term = line_fit(e.divergence, four, ten).first * stride_samples;
  }
  e.ok = true;
  return e;
}

}  // namespace pdw::analysis
