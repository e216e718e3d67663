// SPDX-License-Identifier: Apache-2.0
#pragma once
// Template body of NeighbourList::build (included by solver.cpp only).
#include <omp.h>

#include <algorithm>
#include <cstring>

#include "scree/solver/neighbour_list.h"

namespace scree::solver {

template <class Wanted>
void NeighbourList::build(const CellGrid& grid, const double* x, const double* y,
                          const double* z, double radius, Wanted&& wanted) {
  const auto n = static_cast<std::int64_t>(grid.particleCount());
  const double r2max = radius * radius;
  const int threads = omp_get_max_threads();
  per_thread_.resize(static_cast<std::size_t>(threads));
  count_.resize(static_cast<std::size_t>(n));
  begin_.resize(static_cast<std::size_t>(n) + 1);
  // Each thread lists a contiguous block of particles into its own buffer (static schedule);
  // the buffers are then laid end to end in thread order, which is particle order.
#pragma omp parallel num_threads(threads)
  {
    auto& mine = per_thread_[static_cast<std::size_t>(omp_get_thread_num())];
    mine.clear();
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < n; ++k) {
      const auto kk = static_cast<std::uint32_t>(k);
      std::uint32_t c = 0;
      if (wanted(kk)) {
        const double xk = x[k], yk = y[k], zk = z[k];
        grid.forEachCandidate(kk, [&](std::uint32_t j) {
          const double dx = xk - x[j], dy = yk - y[j], dz = zk - z[j];
          if (dx * dx + dy * dy + dz * dz < r2max) {
            mine.push_back(j);
            ++c;
          }
        });
      }
      count_[static_cast<std::size_t>(k)] = c;
    }
  }
  std::uint32_t at = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    begin_[static_cast<std::size_t>(k)] = at;
    at += count_[static_cast<std::size_t>(k)];
  }
  begin_[static_cast<std::size_t>(n)] = at;
  entries_.resize(at);
  std::size_t offset = 0;
  for (const auto& t : per_thread_) {
    if (!t.empty()) std::memcpy(entries_.data() + offset, t.data(), t.size() * sizeof(std::uint32_t));
    offset += t.size();
  }
}

}  // namespace scree::solver
