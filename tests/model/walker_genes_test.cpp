#include "model/walker_genes.hpp"

#include <gtest/gtest.h>

namespace pdw {
namespace {

TEST(WalkerGenes, AGenomeCarriesSection51sElevenThenThePushWhenAsked) {
  const auto without = genome_genes(false), with = genome_genes(true);
  ASSERT_EQ(without.size(), gene_count);
  ASSERT_EQ(with.size(), gene_count + 1);
  for (std::size_t i = 0; i < gene_count; ++i) {
    EXPECT_EQ(without[i].info.name, gene_table[i].name);
    EXPECT_EQ(with[i].info.name, gene_table[i].name);
  }
  EXPECT_EQ(with.back().info.name, push_gene.name);
  EXPECT_EQ(with.back().info.hi, push_gene.hi);
}

TEST(WalkerGenes, EachGeneWritesAndReadsItsOwnPlaceInTheWalker) {
  const auto genes = genome_genes(true);
  for (std::size_t i = 0; i < genes.size(); ++i) {
    Walker w;
    const Walker before = w;
    genes[i].in(w) = 100.0 + static_cast<double>(i);
    EXPECT_EQ(genes[i].of(w), 100.0 + static_cast<double>(i));
    for (std::size_t j = 0; j < genes.size(); ++j) {
      if (j != i) {
        EXPECT_EQ(genes[j].of(w), genes[j].of(before)) << genes[i].info.name << " changed " << genes[j].info.name;
      }
    }
  }
  Walker w;
  w.options.initial_push = 0.25;
  w.genes.theta = 0.125;
  EXPECT_EQ(genes.back().of(w), 0.25);
  EXPECT_EQ(genes[10].of(w), 0.125);
  EXPECT_EQ(to_array(w.genes)[10], 0.125);
}

}  // namespace
}  // namespace pdw
