// SPDX-License-Identifier: Apache-2.0
#pragma once
// Verlet neighbour lists built from the cell grid and reused by every pass of a step (summed
// density, the predictor's and corrector's force passes) and by the steps after, until the
// particles have moved too far (Solver::step). A cell scan visits some 27 (1.1 x 2h)^3 / dp^3
// candidates for some 55 neighbours.
//
// The list radius is the cell size (support x (1 + skin)): the solver rebuilds before any
// pair can have closed by more than the skin, so no pair outside the list can come inside the
// support before the next rebuild. The passes still test r < support exactly.
//
// Half lists: the caller's keep(k, j) gives each pair one owner (Solver::sortParticles), and
// a pass evaluates a pair once, adding its share to both particles (symmetric evaluation:
// half the kernel evaluations and half the entries of full lists). Writes to the other
// particle j are then what threads could collide on. colour() cuts the owners into chunks
// and gives chunk q the colour q % C (C = 2 or 3) such that the chunks of one colour write
// disjoint particles; they run at once, the colours one after the other. Every particle's
// sums then run in an order fixed by the chunks, which depend on the particles alone: the
// result does not depend on the thread count or the schedule.
#include <cstdint>
#include <span>
#include <vector>

#include "scree/solver/cell_grid.h"

namespace scree::solver {

class NeighbourList {
 public:
  // Lists, for every particle k from `from` on with wanted(k), the candidates j (k itself
  // included) with |x_k - x_j| < radius and keep(k, j). Others get an empty list. (The
  // threads share the particles from `from` on: the solver's sand, the grid's second block.)
  template <class Wanted, class Keep>
  void build(const CellGrid& grid, const double* x, const double* y, const double* z, double radius,
             std::uint32_t from, Wanted&& wanted, Keep&& keep);

  std::span<const std::uint32_t> of(std::uint32_t k) const {
    // A thread's block of particles is contiguous (schedule static), so k's entries end where
    // k + 1's begin, or at the end of the buffer for the last particle of a block.
    const auto& entries = per_thread_[owner_[k]];
    const std::uint32_t end = k + 1 < begin_.size() && owner_[k + 1] == owner_[k]
                                  ? begin_[k + 1]
                                  : static_cast<std::uint32_t>(entries.size());
    return {entries.data() + begin_[k], end - begin_[k]};
  }
  // Cuts owners (in cell order, CellGrid; those without a list write to themselves only)
  // into chunks for forEachOwnerColoured, as many as up to kMaxChunks allows. split is the
  // first particle of the grid's second block (the particle count without blocks).
  void colour(std::span<const std::uint32_t> owners, std::uint32_t split);
  // Calls f(a) for every owner index a (into the owners given to colour), chunk by chunk,
  // colour by colour. Call it from inside an OpenMP parallel region, by every thread.
  template <class F>
  void forEachOwnerColoured(F&& f) const {
    const int chunks = static_cast<int>(chunk_begin_.size()) - 1;
    for (int colour = 0; colour < colours_; ++colour) {
#pragma omp for schedule(dynamic, 1)
      for (int q = colour; q < chunks; q += colours_)
        for (std::uint32_t a = chunk_begin_[static_cast<std::size_t>(q)];
             a < chunk_begin_[static_cast<std::size_t>(q) + 1]; ++a)
          f(a);
    }
  }
  std::size_t chunkCount() const { return chunk_begin_.empty() ? 0 : chunk_begin_.size() - 1; }
  int colourCount() const { return colours_; }
  static constexpr int kMaxChunks = 48;

  std::size_t bytes() const {
    std::size_t b = begin_.capacity() * sizeof(std::uint32_t) + owner_.capacity();
    for (const auto& t : per_thread_) b += t.capacity() * sizeof(std::uint32_t);
    return b;
  }

 private:
  // Each thread's block of particles keeps its entries in that thread's own buffer (no copy
  // into one array, which would hold every entry twice).
  std::vector<std::vector<std::uint32_t>> per_thread_;
  std::vector<std::uint32_t> begin_;        // offset of particle k's entries in its thread's buffer
  std::vector<std::uint8_t> owner_;         // the thread whose buffer holds particle k's entries
  std::vector<std::size_t> last_size_;      // entries per thread at the last build
  std::uint32_t empty_below_ = ~0u;         // particles below it got empty lists (last build)
  std::vector<std::uint32_t> chunk_begin_;  // owner index where each chunk starts, then the end
  int colours_ = 1;                         // chunk q has colour q % colours_
};

}  // namespace scree::solver
