// SPDX-License-Identifier: Apache-2.0
#pragma once
// Verlet neighbour lists built from the cell grid and reused by every pass of a step (summed
// density, the predictor's and corrector's force passes) and by the steps after, until the
// particles have moved too far (Solver::step). A cell scan visits some 27 (1.1 x 2h)^3 / dp^3
// candidates for some 55 neighbours; a list holds about 1.1^3 x 55.
//
// The list radius is the cell size (support x (1 + skin)): the solver rebuilds before any
// pair can have closed by more than the skin, so no pair outside the list can come inside the
// support before the next rebuild. The passes still test r < support exactly.
// Entries keep the cell scan's order, so sums run in the same order as a direct scan and the
// result does not depend on the thread count.
#include <cstdint>
#include <span>
#include <vector>

#include "scree/solver/cell_grid.h"

namespace scree::solver {

class NeighbourList {
 public:
  // Lists, for every particle k with wanted(k), the candidates j (k itself included) with
  // |x_k - x_j| < radius and keep(k, j). Others get an empty list.
  template <class Wanted, class Keep>
  void build(const CellGrid& grid, const double* x, const double* y, const double* z, double radius,
             Wanted&& wanted, Keep&& keep);

  std::span<const std::uint32_t> of(std::uint32_t k) const {
    return {per_thread_[owner_[k]].data() + begin_[k], count_[k]};
  }
  std::size_t bytes() const {
    std::size_t b =
        (begin_.capacity() + count_.capacity()) * sizeof(std::uint32_t) + owner_.capacity();
    for (const auto& t : per_thread_) b += t.capacity() * sizeof(std::uint32_t);
    return b;
  }

 private:
  // Each thread's block of particles keeps its entries in that thread's own buffer (no copy
  // into one array, which would hold every entry twice).
  std::vector<std::vector<std::uint32_t>> per_thread_;
  std::vector<std::uint32_t> begin_;  // offset of particle k's entries in its thread's buffer
  std::vector<std::uint32_t> count_;
  std::vector<std::uint8_t> owner_;     // the thread whose buffer holds particle k's entries
  std::vector<std::size_t> last_size_;  // entries per thread at the last build
};

}  // namespace scree::solver
