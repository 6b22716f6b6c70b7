#pragma once
// The walker's genes: the 11 mechanical genes of the paper's section 5.1, in its order, with
// their ranges; plus the initial push that pdw adds (evolved only when asked).  Which genes a
// genome carries, and where each lives in a Walker: model/walker_genes.hpp.

#include <array>
#include <cstddef>
#include <string_view>

namespace pdw {

struct Genes {
  double sphere_radius = 0.2363;   // R, foot sphere radius
  double sphere_density = 1.4690;
  double shank_density = 3.8367;
  double thigh_density = 8.3445;
  double shank_depth = 0.2822;     // D_s, along x (hinge axis)
  double shank_width = 0.3013;     // W_s, along y (walking direction)
  double shank_length = 0.7601;    // L_s, along z
  double thigh_depth = 0.3472;     // D_t
  double thigh_width = 0.5718;     // W_t
  double thigh_length = 0.8598;    // L_t
  double theta = 0.3000;           // back-leg angle to the slope normal at the start, rad
};
// (the defaults are the paper's Table 1)

inline constexpr std::size_t gene_count = 11;

struct GeneInfo {
  std::string_view name;  // key in walker files
  double lo;
  double hi;
};

// Names and ranges of section 5.1, in genome order.
inline constexpr std::array<GeneInfo, gene_count> gene_table{{
    {"sphere_radius", 0.1, 0.4},
    {"sphere_density", 1.0, 10.0},
    {"shank_density", 1.0, 10.0},
    {"thigh_density", 1.0, 10.0},
    {"shank_depth", 0.05, 0.4},
    {"shank_width", 0.15, 0.6},
    {"shank_length", 0.25, 1.0},
    {"thigh_depth", 0.05, 0.4},
    {"thigh_width", 0.15, 0.6},
    {"thigh_length", 0.25, 1.0},
    {"theta", 0.0, 0.3},
}};

// Where each of gene_table's genes lives in Genes, in the same order.
inline constexpr std::array<double Genes::*, gene_count> gene_fields{
    &Genes::sphere_radius, &Genes::sphere_density, &Genes::shank_density, &Genes::thigh_density,
    &Genes::shank_depth,   &Genes::shank_width,    &Genes::shank_length,  &Genes::thigh_depth,
    &Genes::thigh_width,   &Genes::thigh_length,   &Genes::theta};

// θ, the start angle: its upper bound is a setting (the paper's footnote 6 finds 0.3 too small).
inline constexpr const GeneInfo& theta_gene = gene_table[10];

// The initial push: an angular velocity about the front foot at t = 0, rad/s (ModelOptions).
inline constexpr GeneInfo push_gene{"initial_push", 0.0, 0.6};

std::array<double, gene_count> to_array(const Genes& g);
Genes genes_from_array(const std::array<double, gene_count>& a);

}  // namespace pdw
