// SPDX-License-Identifier: Apache-2.0
#include "scree/solver/cell_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scree/core/error.h"

namespace scree::solver {

void CellGrid::build(std::span<const double> x, std::span<const double> y,
                     std::span<const double> z, double cell_size,
                     std::span<const std::uint8_t> block) {
  const std::size_t n = x.size();
  cell_size_ = cell_size;
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest(),
                  std::numeric_limits<double>::lowest()};
  for (std::size_t i = 0; i < n; ++i) {
    lo[0] = std::min(lo[0], x[i]);
    hi[0] = std::max(hi[0], x[i]);
    lo[1] = std::min(lo[1], y[i]);
    hi[1] = std::max(hi[1], y[i]);
    lo[2] = std::min(lo[2], z[i]);
    hi[2] = std::max(hi[2], z[i]);
  }
  if (n == 0) lo[0] = lo[1] = lo[2] = hi[0] = hi[1] = hi[2] = 0;
  std::uint32_t dims[3];
  for (int a = 0; a < 3; ++a) {
    origin_[a] = lo[a];
    const double cells = std::floor((hi[a] - lo[a]) / cell_size) + 1.0;
    if (!std::isfinite(cells) || cells > 1e6)
      throw Error("neighbour grid: particles spread over " + std::to_string(hi[a] - lo[a]) +
                  " m, too many cells of " + std::to_string(cell_size) + " m");
    dims[a] = static_cast<std::uint32_t>(cells);
  }
  // Index axes: the axis with the most cells varies slowest, the one with the fewest fastest.
  // A pair then spans at most one layer of cells across the slowest axis in index order, and
  // those layers are as thin as the scene allows: the symmetric pair passes cut the particles
  // into chunks no thinner than that reach (NeighbourList::colour), so thinner layers give
  // more chunks to share between threads. (Ties keep x before y before z.)
  axis_[0] = 0, axis_[1] = 1, axis_[2] = 2;  // not the last build's order: bits must not
                                             // depend on history (a resumed run)
  std::stable_sort(axis_, axis_ + 3, [&](int a, int b) { return dims[a] < dims[b]; });
  nx_ = dims[axis_[0]];
  ny_ = dims[axis_[1]];
  nz_ = dims[axis_[2]];
  const double total = static_cast<double>(nx_) * ny_ * nz_;
  if (total > 4e8)
    throw Error("neighbour grid of " + std::to_string(total) +
                " cells is too large: the particles are spread far apart");
  if (!block.empty() && block.size() != n)
    throw Error("neighbour grid: one block number per particle expected");
  blocks_ = block.empty() ? 1 : 2;
  cells_ = static_cast<std::uint32_t>(total);
  const std::size_t ncell = static_cast<std::size_t>(cells_);
  const std::size_t nbucket = ncell * blocks_;

  cell_of_.resize(n);
  const double inv = 1.0 / cell_size;
  const double* coords[3] = {x.data(), y.data(), z.data()};
  const double *u = coords[axis_[0]], *v = coords[axis_[1]], *w = coords[axis_[2]];
  for (std::size_t i = 0; i < n; ++i) {
    auto idx = [&](double c, int a, std::uint32_t d) {
      auto k = static_cast<std::uint32_t>((c - origin_[a]) * inv);
      return k < d ? k : d - 1;
    };
    cell_of_[i] = idx(u[i], axis_[0], nx_) +
                  nx_ * (idx(v[i], axis_[1], ny_) + ny_ * idx(w[i], axis_[2], nz_));
  }
  // Counting sort by (block, cell): stable, O(N + cells).
  const auto bucket = [&](std::size_t i) {
    return block.empty() ? cell_of_[i] : (block[i] != 0 ? cells_ : 0u) + cell_of_[i];
  };
  cell_start_.assign(nbucket + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[bucket(i) + 1];
  for (std::size_t c = 0; c < nbucket; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  sorted_cell_.resize(n);
  std::vector<std::uint32_t>& cursor = scratch_;
  cursor.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = cursor[bucket(i)]++;
    order_[k] = static_cast<std::uint32_t>(i);
    sorted_cell_[k] = cell_of_[i];
  }
}

std::size_t CellGrid::bytesPerParticle() const {
  return sizeof(std::uint32_t) * 3;  // cell_of_, order_, sorted_cell_
}

}  // namespace scree::solver
