// SPDX-License-Identifier: Apache-2.0
#pragma once
// Cell-linked list with particles sorted by cell. Cells have the side of the kernel support
// and are numbered along three index axes (ix fastest, iz slowest), which are the space axes
// ordered by their number of cells, fewest first (CellGrid::build). The three cells
// (ix-1..ix+1, iy, iz) then hold one contiguous range of sorted particles: a neighbour query
// scans 9 contiguous ranges.
//
// Blocks: given a block number per particle (0 or 1), the sort is by block first, then by
// cell, so block 0 comes first in cell order and block 1 after it, and a query scans the 9
// ranges of each block. The solver puts the walls in block 0: they never move, so after the
// first sort their order, and so their part of every later permutation, is the identity, and
// only the sand is moved (ParticleSet::permute skips an unchanged prefix). Block 0 keeps a
// start per cell of the whole grid; block 1 (a few thousand grains among a million cells)
// keeps starts only for the cell rows it occupies, so that rebuildSecondBlock, which re-sorts
// block 1 alone while block 0 stays as it was, costs what block 1 holds, not what the grid
// spans.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace scree::solver {

class CellGrid {
 public:
  // Bins the points (already in any order) and computes the sorting permutation:
  // sortedOrder()[k] is the index of the k-th particle in cell order. Stable: particles of one
  // cell keep their relative order, so the result depends only on the input.
  // block (empty, or one 0/1 per particle in input order) splits the order into two blocks.
  void build(std::span<const double> x, std::span<const double> y, std::span<const double> z,
             double cell_size, std::span<const std::uint8_t> block = {});
  // The same result as build with the same cell size and blocks, in time of the order of the
  // second block's size, where the caller knows that particles [0, secondBlockBegin()) are the
  // last build's first block, unmoved and in its sorted order, and those from there on (any
  // number, any order) are the second block. Returns false, changing nothing, where the
  // particles no longer span the grid's box (call build), or there was no build with blocks.
  bool rebuildSecondBlock(std::span<const double> x, std::span<const double> y,
                          std::span<const double> z);

  std::span<const std::uint32_t> sortedOrder() const { return order_; }

  // After the particles are permuted by sortedOrder(): calls f(j) for every candidate j
  // (within 27 cells) of sorted particle k, block 0's before block 1's in each cell row.
  template <class F>
  void forEachCandidate(std::uint32_t k, F&& f) const {
    const std::uint32_t c = sorted_cell_[k];
    const int ix = static_cast<int>(c % nx_);
    const int iy = static_cast<int>((c / nx_) % ny_);
    const int iz = static_cast<int>(c / (nx_ * ny_));
    const int x0 = ix > 0 ? ix - 1 : 0;
    const int x1 = ix + 1 < static_cast<int>(nx_) ? ix + 1 : ix;
    for (int dz = -1; dz <= 1; ++dz) {
      const int jz = iz + dz;
      if (jz < 0 || jz >= static_cast<int>(nz_)) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int jy = iy + dy;
        if (jy < 0 || jy >= static_cast<int>(ny_)) continue;
        const std::uint32_t row_index =
            static_cast<std::uint32_t>(jy) + ny_ * static_cast<std::uint32_t>(jz);
        const std::uint32_t row = nx_ * row_index;  // its first cell
        {                                           // block 0: a start per cell
          const std::uint32_t b = cell_start_[row + static_cast<std::uint32_t>(x0)];
          const std::uint32_t e = cell_start_[row + static_cast<std::uint32_t>(x1) + 1];
          for (std::uint32_t j = b; j < e; ++j) f(j);
        }
        if (blocks_ > 1) {  // block 1: starts for its occupied rows only
          const std::uint32_t slot = row_slot_[row_index];
          if (slot == kNoRow) continue;
          const std::uint32_t* starts = row_starts_.data() + std::size_t{slot} * (nx_ + 1);
          const std::uint32_t b = starts[x0], e = starts[x1 + 1];
          for (std::uint32_t j = b; j < e; ++j) f(j);
        }
      }
    }
  }

  bool built() const { return !cell_start_.empty(); }
  // The first sorted particle of block 1 (particleCount() without blocks or with none in 1).
  std::uint32_t secondBlockBegin() const {
    return blocks_ > 1 ? first_count_ : static_cast<std::uint32_t>(sorted_cell_.size());
  }
  std::size_t particleCount() const { return sorted_cell_.size(); }
  std::uint32_t cellOf(std::uint32_t k) const { return sorted_cell_[k]; }
  // near[c] = 1 for every cell c within one cell (27-cell block) of a sorted particle k with
  // flagged(k): the cells whose particles can have a flagged particle inside their support.
  template <class Pred>
  void markCellsNear(Pred&& flagged, std::vector<std::uint8_t>& near) const {
    near.assign(cellCount(), 0);
    const auto n = static_cast<std::uint32_t>(sorted_cell_.size());
    std::uint32_t last = ~0u;
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t c = sorted_cell_[k];
      if (c == last || !flagged(k)) continue;
      last = c;
      const int ix = static_cast<int>(c % nx_), iy = static_cast<int>((c / nx_) % ny_),
                iz = static_cast<int>(c / (nx_ * ny_));
      for (int jz = std::max(iz - 1, 0); jz <= std::min(iz + 1, static_cast<int>(nz_) - 1); ++jz)
        for (int jy = std::max(iy - 1, 0); jy <= std::min(iy + 1, static_cast<int>(ny_) - 1); ++jy)
          for (int jx = std::max(ix - 1, 0); jx <= std::min(ix + 1, static_cast<int>(nx_) - 1);
               ++jx)
            near[static_cast<std::uint32_t>(jx) +
                 nx_ * (static_cast<std::uint32_t>(jy) + ny_ * static_cast<std::uint32_t>(jz))] = 1;
    }
  }
  // The sorted particles of block 0 in cells within one cell of a block-1 particle, in
  // increasing order (the solver's walls that sand can reach), into out.
  void firstBlockNearSecond(std::vector<std::uint32_t>& out) const;
  std::size_t cellCount() const { return cells_; }
  // The arrays of one per particle (the sort's buffers for block 1 counted at one a particle).
  std::size_t bytesPerParticle() const;

 private:
  static constexpr std::uint32_t kNoRow = ~0u;
  // Sorts block 1 (its input indices and cells at first_count_ on in order_ and sorted_cell_)
  // by cell, and gives each row it occupies a slot of starts.
  void sortSecondBlock();
  // Grid box and dimensions from the bounding box lo..hi (origin_, axis_, nx_.., cells_).
  void setBox(const double lo[3], const double hi[3]);
  std::uint32_t cellAt(double u, double v, double w) const;

  double cell_size_ = 0;
  double origin_[3] = {0, 0, 0};
  int axis_[3] = {0, 1, 2};  // the index axes, fastest first: axis_[0] is 0 for x, 1 for y, 2 for z
  std::uint32_t nx_ = 0, ny_ = 0, nz_ = 0;  // cells along the index axes axis_[0], [1], [2]
  std::uint32_t cells_ = 0;                 // nx_ ny_ nz_
  std::uint32_t blocks_ = 1;                // 2 when built with blocks
  std::uint32_t first_count_ = 0;           // particles in block 0 (with blocks)
  bool first_in_order_ = false;  // order_ is the identity on block 0 (after a rebuildSecondBlock)
  double first_lo_[3] = {0, 0, 0}, first_hi_[3] = {0, 0, 0};  // block 0's box (with blocks)
  std::vector<std::uint32_t> cell_of_;                        // cell of each input particle
  std::vector<std::uint32_t> order_;                          // permutation to cell order
  std::vector<std::uint32_t> sorted_cell_;                    // cell of each sorted particle
  std::vector<std::uint32_t> cell_start_;  // block 0: first sorted particle of each cell, + end
  // Block 1: row_slot_[r] indexes row r's nx_ + 1 starts in row_starts_, or is kNoRow (empty);
  // used_rows_ lists the rows that have a slot.
  std::vector<std::uint32_t> row_slot_, row_starts_, used_rows_;
  std::vector<std::uint32_t> scratch_, scratch2_;  // sort buffers, kept between builds
};

}  // namespace scree::solver
