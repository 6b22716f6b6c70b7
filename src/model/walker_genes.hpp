#pragma once
// The genes a genome can carry, each with its range and the place of its value in a Walker: the
// eleven mechanical genes of section 5.1 (Walker::genes) and the initial push pdw adds
// (Walker::options.initial_push).  A GA problem lists the ones it evolves, in genome order, and
// reads and writes walkers through them; no one needs to know a gene's position.

#include <vector>

#include "model/walker.hpp"

namespace pdw {

struct WalkerGene {
  GeneInfo info;
  double& (*in)(Walker&);  // where the gene's value lives
  double of(Walker walker) const { return in(walker); }
};

// The genes of a genome in its order: section 5.1's eleven, then the push when `with_push`.
std::vector<WalkerGene> genome_genes(bool with_push);

}  // namespace pdw
