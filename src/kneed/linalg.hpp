#pragma once
// Dense linear algebra for the model's small systems (at most 6 unknowns), generic in the scalar
// so the same solve gives values (double) and their derivatives (Dual).

#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>

#include "kneed/dual.hpp"

namespace pdw::kneed {

template <class T, std::size_t Max>
using SmallMatrix = std::array<std::array<T, Max>, Max>;
template <class T, std::size_t Max>
using SmallVector = std::array<T, Max>;

// Cholesky factor of the leading n×n block of a symmetric positive definite matrix, in place
// (lower triangle).  False when a pivot is not positive: singular or indefinite.
template <class T, std::size_t Max>
bool cholesky_factor(SmallMatrix<T, Max>& a, int n) {
  using std::sqrt;
  assert(n >= 0 && static_cast<std::size_t>(n) <= Max);
  for (int j = 0; j < n; ++j) {
    T d = a[j][j];
    for (int k = 0; k < j; ++k) d -= a[j][k] * a[j][k];
    if (!(value(d) > 0.0)) return false;
    a[j][j] = sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      T x = a[i][j];
      for (int k = 0; k < j; ++k) x -= a[i][k] * a[j][k];
      a[i][j] = x / a[j][j];
    }
  }
  return true;
}

// Solves L Lᵀ x = b with the factor above; b becomes x.
template <class T, std::size_t Max>
void cholesky_solve(const SmallMatrix<T, Max>& l, int n, SmallVector<T, Max>& b) {
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < i; ++k) b[i] -= l[i][k] * b[k];
    b[i] /= l[i][i];
  }
  for (int i = n - 1; i >= 0; --i) {
    for (int k = i + 1; k < n; ++k) b[i] -= l[k][i] * b[k];
    b[i] /= l[i][i];
  }
}

}  // namespace pdw::kneed
