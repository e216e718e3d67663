// SPDX-License-Identifier: Apache-2.0
#include "scree/solver/cell_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scree/core/error.h"

namespace scree::solver {
namespace {

constexpr double kHuge = std::numeric_limits<double>::max();

void growBox(double lo[3], double hi[3], double x, double y, double z) {
  lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x);
  lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
  lo[2] = std::min(lo[2], z), hi[2] = std::max(hi[2], z);
}

void growBox(double lo[3], double hi[3], std::span<const double> x, std::span<const double> y,
             std::span<const double> z, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to; ++i) growBox(lo, hi, x[i], y[i], z[i]);
}

// Stable LSD radix sort of the pairs (key[i], value[i]) by key, in place, 11 bits a pass
// through tmp_key and tmp_value, as many passes as the largest key needs (two below 2^22
// cells). O(n): the keys are the cells of a few thousand grains.
void radixSortPairs(std::uint32_t* key, std::uint32_t* value, std::size_t n, std::uint32_t largest,
                    std::vector<std::uint32_t>& tmp_key, std::vector<std::uint32_t>& tmp_value) {
  constexpr int kBits = 11;
  constexpr std::uint32_t kDigits = 1u << kBits;
  tmp_key.resize(n);
  tmp_value.resize(n);
  std::uint32_t* from_key = key;
  std::uint32_t* from_value = value;
  std::uint32_t* to_key = tmp_key.data();
  std::uint32_t* to_value = tmp_value.data();
  for (int shift = 0; shift == 0 || (shift < 32 && (largest >> shift) != 0); shift += kBits) {
    std::uint32_t count[kDigits + 1] = {};
    for (std::size_t i = 0; i < n; ++i) ++count[((from_key[i] >> shift) & (kDigits - 1)) + 1];
    for (std::uint32_t d = 0; d < kDigits; ++d) count[d + 1] += count[d];
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t at = count[(from_key[i] >> shift) & (kDigits - 1)]++;
      to_key[at] = from_key[i];
      to_value[at] = from_value[i];
    }
    std::swap(from_key, to_key);
    std::swap(from_value, to_value);
  }
  if (from_key != key) {  // an odd number of passes: the result is in the buffers
    std::copy(from_key, from_key + n, key);
    std::copy(from_value, from_value + n, value);
  }
}

// The grid's box: block 0's (the solver's walls, which do not move), grown where block 1
// reaches beyond it by a power of two of whole cells, so that a grain falling clear of the
// walls changes the grid (and so the walls' cells: a full sort) at each doubling of its
// distance, not at every sort. A function of the positions alone, as the bits of a resumed
// run need. Without block 0, block 1's box.
void gridBox(const double lo0[3], const double hi0[3], const double lo1[3], const double hi1[3],
             double cell, double lo[3], double hi[3]) {
  const bool first_empty = lo0[0] > hi0[0], second_empty = lo1[0] > hi1[0];
  const auto cells_beyond = [&](double distance) {
    const double needed = std::ceil(distance / cell);
    double k = 1;
    while (k < needed) k *= 2;
    return k * cell;
  };
  for (int a = 0; a < 3; ++a) {
    if (first_empty || second_empty) {
      lo[a] = first_empty ? lo1[a] : lo0[a];
      hi[a] = first_empty ? hi1[a] : hi0[a];
      continue;
    }
    lo[a] = lo1[a] < lo0[a] ? lo0[a] - cells_beyond(lo0[a] - lo1[a]) : lo0[a];
    hi[a] = hi1[a] > hi0[a] ? hi0[a] + cells_beyond(hi1[a] - hi0[a]) : hi0[a];
  }
}

}  // namespace

void CellGrid::setBox(const double lo_in[3], const double hi_in[3]) {
  double lo[3] = {lo_in[0], lo_in[1], lo_in[2]}, hi[3] = {hi_in[0], hi_in[1], hi_in[2]};
  if (lo[0] > hi[0]) lo[0] = lo[1] = lo[2] = hi[0] = hi[1] = hi[2] = 0;  // no particles
  std::uint32_t dims[3];
  for (int a = 0; a < 3; ++a) {
    origin_[a] = lo[a];
    const double cells = std::floor((hi[a] - lo[a]) / cell_size_) + 1.0;
    if (!std::isfinite(cells) || cells > 1e6)
      throw Error("neighbour grid: particles spread over " + std::to_string(hi[a] - lo[a]) +
                  " m, too many cells of " + std::to_string(cell_size_) + " m");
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
  cells_ = static_cast<std::uint32_t>(total);
}

std::uint32_t CellGrid::cellAt(double u, double v, double w) const {
  const double inv = 1.0 / cell_size_;
  const auto idx = [&](double c, int a, std::uint32_t d) {
    auto k = static_cast<std::uint32_t>((c - origin_[a]) * inv);
    return k < d ? k : d - 1;
  };
  return idx(u, axis_[0], nx_) + nx_ * (idx(v, axis_[1], ny_) + ny_ * idx(w, axis_[2], nz_));
}

void CellGrid::build(std::span<const double> x, std::span<const double> y,
                     std::span<const double> z, double cell_size,
                     std::span<const std::uint8_t> block) {
  const std::size_t n = x.size();
  if (!block.empty() && block.size() != n)
    throw Error("neighbour grid: one block number per particle expected");
  cell_size_ = cell_size;
  blocks_ = block.empty() ? 1 : 2;
  // The boxes of block 0 (everything without blocks) and of block 1.
  double lo0[3] = {kHuge, kHuge, kHuge}, hi0[3] = {-kHuge, -kHuge, -kHuge};
  double lo1[3] = {kHuge, kHuge, kHuge}, hi1[3] = {-kHuge, -kHuge, -kHuge};
  std::uint32_t first = 0;
  if (block.empty()) {
    growBox(lo0, hi0, x, y, z, 0, n);
    first = static_cast<std::uint32_t>(n);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      growBox(block[i] != 0 ? lo1 : lo0, block[i] != 0 ? hi1 : hi0, x[i], y[i], z[i]);
      first += block[i] == 0;
    }
  }
  std::copy(lo0, lo0 + 3, first_lo_);
  std::copy(hi0, hi0 + 3, first_hi_);
  double lo[3], hi[3];
  gridBox(lo0, hi0, lo1, hi1, cell_size_, lo, hi);
  setBox(lo, hi);
  first_count_ = first;
  first_in_order_ = false;

  cell_of_.resize(n);
  const double* coords[3] = {x.data(), y.data(), z.data()};
  const double *u = coords[axis_[0]], *v = coords[axis_[1]], *w = coords[axis_[2]];
  for (std::size_t i = 0; i < n; ++i) cell_of_[i] = cellAt(u[i], v[i], w[i]);
  // Block 0: a counting sort by cell, stable, O(N + cells).
  const auto in_first = [&](std::size_t i) { return block.empty() || block[i] == 0; };
  cell_start_.assign(std::size_t{cells_} + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (in_first(i)) ++cell_start_[cell_of_[i] + 1];
  for (std::size_t c = 0; c < cells_; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  sorted_cell_.resize(n);
  std::vector<std::uint32_t>& cursor = scratch_;
  cursor.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!in_first(i)) continue;
    const std::uint32_t k = cursor[cell_of_[i]]++;
    order_[k] = static_cast<std::uint32_t>(i);
    sorted_cell_[k] = cell_of_[i];
  }
  used_rows_.clear();
  row_starts_.clear();
  if (blocks_ > 1) {
    row_slot_.assign(std::size_t{ny_} * nz_, kNoRow);
    // Block 1's particles and cells, gathered in input order where they will be sorted.
    std::uint32_t k = first_count_;
    for (std::size_t i = 0; i < n; ++i)
      if (!in_first(i)) order_[k] = static_cast<std::uint32_t>(i), sorted_cell_[k++] = cell_of_[i];
    sortSecondBlock();
  }
}

bool CellGrid::rebuildSecondBlock(std::span<const double> x, std::span<const double> y,
                                  std::span<const double> z) {
  if (blocks_ < 2 || x.size() < first_count_) return false;
  const std::size_t n = x.size();
  double lo1[3] = {kHuge, kHuge, kHuge}, hi1[3] = {-kHuge, -kHuge, -kHuge};
  growBox(lo1, hi1, x, y, z, first_count_, n);
  double lo[3], hi[3];
  gridBox(first_lo_, first_hi_, lo1, hi1, cell_size_, lo, hi);
  // The grid build would make from this box, compared with the one in use.
  CellGrid probe;
  probe.cell_size_ = cell_size_;
  probe.setBox(lo, hi);
  if (probe.nx_ != nx_ || probe.ny_ != ny_ || probe.nz_ != nz_ ||
      !std::equal(axis_, axis_ + 3, probe.axis_) ||
      !std::equal(origin_, origin_ + 3, probe.origin_))
    return false;
  order_.resize(n);
  sorted_cell_.resize(n);
  // Block 0 is in its sorted order already: its part of the permutation is the identity.
  if (!first_in_order_) {
    for (std::uint32_t k = 0; k < first_count_; ++k) order_[k] = k;
    first_in_order_ = true;
  }
  const double* coords[3] = {x.data(), y.data(), z.data()};
  const double *u = coords[axis_[0]], *v = coords[axis_[1]], *w = coords[axis_[2]];
  for (std::size_t i = first_count_; i < n; ++i) {
    order_[i] = static_cast<std::uint32_t>(i);
    sorted_cell_[i] = cellAt(u[i], v[i], w[i]);
  }
  for (const std::uint32_t r : used_rows_) row_slot_[r] = kNoRow;
  used_rows_.clear();
  row_starts_.clear();
  sortSecondBlock();
  return true;
}

// Block 1, its input indices and cells at positions first_count_ on of order_ and
// sorted_cell_ in input order, sorted there stably by cell; and each occupied row's nx_ + 1
// starts: starts[ix] is the first sorted particle of the row in a cell at or after ix.
void CellGrid::sortSecondBlock() {
  const std::size_t m = sorted_cell_.size() - first_count_;
  std::uint32_t* key = sorted_cell_.data() + first_count_;
  radixSortPairs(key, order_.data() + first_count_, m, cells_ - 1, scratch_, scratch2_);
  for (std::size_t k = 0; k < m;) {
    const std::uint32_t r = key[k] / nx_;
    std::size_t end = k;
    while (end < m && key[end] / nx_ == r) ++end;
    row_slot_[r] = static_cast<std::uint32_t>(used_rows_.size());
    used_rows_.push_back(r);
    std::size_t p = k;
    for (std::uint32_t ix = 0; ix <= nx_; ++ix) {
      while (p < end && key[p] - r * nx_ < ix) ++p;
      row_starts_.push_back(first_count_ + static_cast<std::uint32_t>(p));
    }
    k = end;
  }
}

// Block 0's sorted range in the cell row (ix-1..ix+1, iy+dy, iz+dz) of each occupied cell of
// block 1 runs, for one (dy, dz), through non-decreasing starts as the cell grows: nine such
// streams, merged by their starts, give the walls in increasing order, each once.
void CellGrid::firstBlockNearSecond(std::vector<std::uint32_t>& out) const {
  out.clear();
  const auto n = static_cast<std::uint32_t>(sorted_cell_.size());
  struct Stream {
    int dy, dz;
    std::uint32_t k;     // block 1's sorted particle whose cell the range is of (n: none left)
    std::uint32_t b, e;  // the range
  };
  // The range of stream s for block 1's cell at k, or the next cell's where it is empty.
  const auto seek = [&](Stream& s) {
    for (; s.k < n;) {
      const std::uint32_t c = sorted_cell_[s.k];
      const int ix = static_cast<int>(c % nx_), jy = static_cast<int>((c / nx_) % ny_) + s.dy,
                jz = static_cast<int>(c / (nx_ * ny_)) + s.dz;
      if (jy >= 0 && jy < static_cast<int>(ny_) && jz >= 0 && jz < static_cast<int>(nz_)) {
        const std::uint32_t row =
            nx_ * (static_cast<std::uint32_t>(jy) + ny_ * static_cast<std::uint32_t>(jz));
        s.b = cell_start_[row + static_cast<std::uint32_t>(std::max(ix - 1, 0))];
        s.e = cell_start_[row +
                          static_cast<std::uint32_t>(std::min(ix + 1, static_cast<int>(nx_) - 1)) +
                          1];
        if (s.b < s.e) return;
      }
      while (s.k < n && sorted_cell_[s.k] == c) ++s.k;  // the next occupied cell
    }
  };
  Stream streams[9];
  for (int q = 0; q < 9; ++q) {
    streams[q] = {q % 3 - 1, q / 3 - 1, secondBlockBegin(), 0, 0};
    seek(streams[q]);
  }
  std::uint32_t covered = 0;  // every index below it is out already
  for (;;) {
    Stream* next = nullptr;
    for (Stream& s : streams)
      if (s.k < n && (next == nullptr || s.b < next->b)) next = &s;
    if (next == nullptr) break;
    for (std::uint32_t j = std::max(next->b, covered); j < next->e; ++j) out.push_back(j);
    covered = std::max(covered, next->e);
    const std::uint32_t c = sorted_cell_[next->k];
    while (next->k < n && sorted_cell_[next->k] == c) ++next->k;
    seek(*next);
  }
}

std::size_t CellGrid::bytesPerParticle() const {
  return sizeof(std::uint32_t) * 5;  // cell_of_, order_, sorted_cell_, two sort buffers
}

}  // namespace scree::solver
