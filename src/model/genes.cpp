#include "model/genes.hpp"

namespace pdw {

std::array<double, gene_count> to_array(const Genes& g) {
  std::array<double, gene_count> a{};
  for (std::size_t i = 0; i < gene_count; ++i) a[i] = g.*gene_fields[i];
  return a;
}

Genes genes_from_array(const std::array<double, gene_count>& a) {
  Genes g;
  for (std::size_t i = 0; i < gene_count; ++i) g.*gene_fields[i] = a[i];
  return g;
}

}  // namespace pdw
