#pragma once
// A slope that varies randomly from step to step (Byl & Tedrake 2009): each step's slope is drawn
// independently from a normal distribution N(mean, sigma^2).  Two views of it: draws for a Monte
// Carlo walk (deterministic by seed: std::mt19937_64, whose output the standard fixes, and Box-Muller,
// not std::normal_distribution, whose algorithm it does not), and a discretisation into bins with
// their probabilities for a Markov chain.

#include <cstdint>
#include <random>
#include <vector>

namespace pdw::analysis {

struct RandomSlope {
  double mean = 0.0;   // [rad], the walker's own slope
  double sigma = 0.0;  // [rad], > 0
};

// Throws std::invalid_argument naming the bad value (sigma <= 0 or either not finite).
void validate(const RandomSlope& slope);

class SlopeDraws {
 public:
  SlopeDraws(const RandomSlope& slope, std::uint64_t seed);
  double next();  // the next step's slope

 private:
  RandomSlope slope_;
  std::mt19937_64 bits_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// The distribution cut into `bins` equal bins over mean ± span·sigma, each represented by its
// centre and weighted by the normal probability of its interval; the two end bins also take the
// tails beyond ±span·sigma, so that the weights sum to 1.
struct SlopeBin {
  double slope = 0.0, probability = 0.0;
};
std::vector<SlopeBin> discretise(const RandomSlope& slope, int bins, double span);

}  // namespace pdw::analysis
