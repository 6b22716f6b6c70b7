#include "model/walker_genes.hpp"

#include <utility>

namespace pdw {
namespace {

template <std::size_t I>
double& mechanical(Walker& w) {
  return w.genes.*gene_fields[I];
}

double& push(Walker& w) { return w.options.initial_push; }

template <std::size_t... I>
std::vector<WalkerGene> mechanical_genes(std::index_sequence<I...>) {
  return {WalkerGene{gene_table[I], &mechanical<I>}...};
}

}  // namespace

std::vector<WalkerGene> genome_genes(bool with_push) {
  auto genes = mechanical_genes(std::make_index_sequence<gene_count>{});
  if (with_push) genes.push_back({push_gene, &push});
  return genes;
}

}  // namespace pdw
