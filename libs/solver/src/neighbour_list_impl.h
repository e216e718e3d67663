// SPDX-License-Identifier: Apache-2.0
#pragma once
// Template body of NeighbourList::build (included by solver.cpp only).
#include <omp.h>

#include <algorithm>

#include "scree/solver/neighbour_list.h"

namespace scree::solver {

template <class Wanted>
void NeighbourList::build(const CellGrid& grid, const double* x, const double* y, const double* z,
                          double radius, Wanted&& wanted) {
  const auto n = static_cast<std::int64_t>(grid.particleCount());
  const double r2max = radius * radius;
  const int threads = std::min(omp_get_max_threads(), 255);
  per_thread_.resize(static_cast<std::size_t>(threads));
  begin_.resize(static_cast<std::size_t>(n));
  count_.resize(static_cast<std::size_t>(n));
  owner_.resize(static_cast<std::size_t>(n));
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::uint8_t>(omp_get_thread_num());
    auto& mine = per_thread_[t];
    mine.clear();
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < n; ++k) {
      const auto kk = static_cast<std::uint32_t>(k);
      const auto first = static_cast<std::uint32_t>(mine.size());
      if (wanted(kk)) {
        const double xk = x[k], yk = y[k], zk = z[k];
        grid.forEachCandidate(kk, [&](std::uint32_t j) {
          const double dx = xk - x[j], dy = yk - y[j], dz = zk - z[j];
          if (dx * dx + dy * dy + dz * dz < r2max) mine.push_back(j);
        });
      }
      begin_[kk] = first;
      count_[kk] = static_cast<std::uint32_t>(mine.size()) - first;
      owner_[kk] = t;
    }
  }
}

}  // namespace scree::solver
