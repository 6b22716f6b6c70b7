#pragma once
// Which genes of a walker lie outside the ranges of section 5.1 (and the push gene's range).
// The walker-file reader turns these into errors, or warnings when out-of-range values are allowed.

#include <string>
#include <vector>

#include "model/walker.hpp"

namespace pdw {

struct GeneRangeViolation {
  std::string gene;
  double value;
  double lo, hi;
  std::string message() const;  // "gene 'theta' = 0.5 is outside its range [0, 0.3]"
};

// `theta_max` widens θ's upper bound: the paper's footnote 6 finds its 0.3 too small.
std::vector<GeneRangeViolation> gene_range_violations(const Walker& walker, double theta_max = theta_gene.hi);

}  // namespace pdw
