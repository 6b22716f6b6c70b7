#include "model/gene_check.hpp"

#include "core/number_text.hpp"
#include "model/walker_genes.hpp"

namespace pdw {
std::string GeneRangeViolation::message() const {
  return "gene '" + gene + "' = " + message_text(value) + " is outside its range [" + message_text(lo) + ", " +
         message_text(hi) + "]";
}

std::vector<GeneRangeViolation> gene_range_violations(const Walker& walker, double theta_max) {
  std::vector<GeneRangeViolation> out;
  for (const auto& gene : genome_genes(true)) {
    const auto& info = gene.info;
    const double hi = info.name == theta_gene.name ? theta_max : info.hi;
    const double value = gene.of(walker);
    // The negated test also catches NaN.
    if (!(value >= info.lo && value <= hi)) out.push_back({std::string(info.name), value, info.lo, hi});
  }
  return out;
}

}  // namespace pdw
