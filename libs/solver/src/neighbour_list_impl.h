// SPDX-License-Identifier: Apache-2.0
#pragma once
// Template body of NeighbourList::build (included by solver.cpp only).
#include <omp.h>

#include <algorithm>

#include "scree/solver/neighbour_list.h"

namespace scree::solver {

template <class Wanted, class Keep>
void NeighbourList::build(const CellGrid& grid, const double* x, const double* y, const double* z,
                          double radius, std::uint32_t from, Wanted&& wanted, Keep&& keep) {
  const auto n = static_cast<std::int64_t>(grid.particleCount());
  const double r2max = radius * radius;
  const int threads = std::min(omp_get_max_threads(), 255);
  per_thread_.resize(static_cast<std::size_t>(threads));
  // Below `from`: empty lists in thread 0's buffer, ending where its first particle's begin
  // (already so where the last build had the same `from`: the solver's walls).
  const std::int64_t start = std::min<std::int64_t>(from, n);
  const bool below_kept = static_cast<std::int64_t>(empty_below_) == start &&
                          static_cast<std::int64_t>(begin_.size()) >= start;
  begin_.resize(static_cast<std::size_t>(n));
  owner_.resize(static_cast<std::size_t>(n));
  if (!below_kept) {
    std::fill(begin_.begin(), begin_.begin() + start, 0u);
    std::fill(owner_.begin(), owner_.begin() + start, std::uint8_t{0});
  }
  empty_below_ = static_cast<std::uint32_t>(start);
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::uint8_t>(omp_get_thread_num());
    auto& mine = per_thread_[t];
    mine.clear();
    // Room for what this thread's block held last time and a little more, so that the
    // buffer does not grow by doubling (which leaves up to half of it unused).
    mine.reserve(last_size_.size() > t ? last_size_[t] + last_size_[t] / 16 : 0);
#pragma omp for schedule(static)
    for (std::int64_t k = start; k < n; ++k) {
      const auto kk = static_cast<std::uint32_t>(k);
      const auto first = static_cast<std::uint32_t>(mine.size());
      if (wanted(kk)) {
        const double xk = x[k], yk = y[k], zk = z[k];
        grid.forEachCandidate(kk, [&](std::uint32_t j) {
          const double dx = xk - x[j], dy = yk - y[j], dz = zk - z[j];
          if (dx * dx + dy * dy + dz * dz < r2max && keep(kk, j)) mine.push_back(j);
        });
      }
      begin_[kk] = first;
      owner_[kk] = t;
    }
    // A buffer that grew by doubling, or whose block shrank, keeps an eighth or more unused:
    // copy it into one of the right size (rare: the first build, or a big change).
    if (mine.capacity() > mine.size() + mine.size() / 8 + 1024) {
      std::vector<std::uint32_t> fitted;
      fitted.reserve(mine.size() + mine.size() / 16);
      fitted.assign(mine.begin(), mine.end());
      mine.swap(fitted);
    }
  }
  last_size_.resize(per_thread_.size());
  for (std::size_t t = 0; t < per_thread_.size(); ++t) last_size_[t] = per_thread_[t].size();
}

}  // namespace scree::solver
