#pragma once
// The largest Lyapunov exponent of a sampled series by Rosenstein, Collins & De Luca (1993), and a
// gait's local divergence exponents (Dingwell & Cusumano 2000).  The series is embedded (one column:
// delays, the delay at the first minimum of the average mutual information, the dimension where
// the false nearest neighbours of Kennel et al. (1992) fall below 1 %; several columns: the state
// itself, each scaled to unit variance; with no
// minimum, the lag where it falls below 1/e of I(0)), each point's nearest neighbour outside a Theiler window
// is found with a k-d tree (nanoflann), and y(i) = <ln |Y(j+i) - Y(j'+i)|> is followed i samples on.
// The exponent is the slope of y over its linear region, found as the longest run of local slopes
// within `linearity` of their mean that rises faster than y does on average (so neither the
// alignment at small i nor the saturation is fitted).  For a gait, lambda_S is the slope over the
// first stride and lambda_L over strides 4 to 10, per stride.

#include <cmath>
#include <string>
#include <vector>

namespace pdw::analysis {

struct LyapunovSettings {
  int dimension = 0;             // embedding dimension of one column; 0: from false nearest neighbours
  int delay = 0;                 // embedding delay [samples]; 0: first minimum of the mutual information
  int max_dimension = 10;
  int max_delay = 0;             // searched for the mutual information's minimum; 0: a quarter of the mean period
  int mutual_information_bins = 32;
  double false_neighbour_fraction = 0.01;
  int false_neighbour_queries = 4000;  // points sampled for the false-neighbour count
  int theiler_window = 0;        // [samples]; 0: the mean period (Rosenstein)
  int max_steps = 0;             // divergence followed this far [samples]; 0: 10 mean periods (12 strides for a gait)
  double linearity = 0.2;        // local slopes in the linear region within this fraction of its mean slope
};

struct LinearRegion {
  int first = 0, last = 0;       // samples (i) of the divergence curve fitted
  double slope = 0.0;            // per sample
  double intercept = 0.0;
};

struct LyapunovEstimate {
  bool ok = false;
  std::string failure;
  double sample_interval = 1.0;  // [time units]
  int points = 0;                // embedded points
  int dimension = 0, delay = 0;  // delay 0: the state was used as it is
  bool dimension_from_data = false, delay_from_data = false;
  std::vector<double> mutual_information;     // lag 0 .. max_delay (when the delay came from it)
  std::vector<double> false_neighbour_fractions;  // dimension 1 .. (when the dimension came from it)
  int theiler_window = 0;
  std::vector<double> divergence;             // y(i), i = 0 .. max_steps
  LinearRegion region;
  double exponent = NAN;         // the largest Lyapunov exponent [per time unit]
  double stride_time = NAN;      // mean stride [time units] when a gait
  double short_term = NAN;       // lambda_S [per stride], strides 0..1
  double long_term = NAN;        // lambda_L [per stride], strides 4..10
};

// Average mutual information I(lag) in bits of x(n) and x(n+lag), for lag 0 .. max_lag, from a
// bins x bins histogram.
std::vector<double> average_mutual_information(const std::vector<double>& x, int max_lag, int bins);

// Fraction of false nearest neighbours at dimensions 1 .. max_dimension of the delay embedding.
std::vector<double> false_nearest_neighbours(const std::vector<double>& x, int delay, int max_dimension,
                                             int theiler_window, int queries);

// Mean period of x in samples: the reciprocal of the mean frequency of its power spectrum.
double mean_period(const std::vector<double>& x);

// Rosenstein's y(i) for points stored row by row (`dimension` numbers each).
std::vector<double> mean_log_divergence(const std::vector<double>& points, int dimension, int theiler_window,
                                        int max_steps);

// The linear region of y; first == last when none.
LinearRegion linear_region(const std::vector<double>& y, double linearity);

// `columns` are equally spaced samples (dt apart) of one or several variables; stride_time > 0 makes
// it a gait (lambda_S, lambda_L).  Not ok, with the reason, for too short or degenerate series.
LyapunovEstimate largest_lyapunov_exponent(const std::vector<std::vector<double>>& columns, double dt,
                                           const LyapunovSettings& settings = {}, double stride_time = NAN);

}  // namespace pdw::analysis
