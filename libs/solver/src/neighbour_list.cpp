// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <array>

#include "scree/solver/neighbour_list.h"

namespace scree::solver {

// Chunks of about equal work (an owner weighs its entries plus one). A chunk writes to its
// owners and their list entries, which lie in an index interval of each block (below and from
// split): owners come in cell order and each block is sorted by cell, so a pair spans at most
// about one layer of cells in index order. Chunks of one colour must write disjoint intervals
// in both blocks. The most chunks (up to kMaxChunks) and, for them, the fewest
// colours (2, else 3) that pass are kept; fewer, thicker chunks are tried when chunks are
// thinner than a pair's reach. A single chunk is always safe.
void NeighbourList::colour(std::span<const std::uint32_t> owners, std::uint32_t split) {
  const std::size_t na = owners.size();
  std::uint64_t total = 0;
  for (const std::uint32_t k : owners) total += of(k).size() + 1u;
  // Write interval of each chunk in each block: [0] below split, [1] from it.
  std::array<std::array<std::uint32_t, kMaxChunks>, 2> lo, hi;
  for (const int chunks : {kMaxChunks, kMaxChunks / 2, kMaxChunks / 4, kMaxChunks / 8, 4}) {
    chunk_begin_.assign(static_cast<std::size_t>(chunks) + 1, static_cast<std::uint32_t>(na));
    chunk_begin_[0] = 0;
    std::uint64_t sum = 0;
    int q = 1;
    for (std::size_t a = 0; a < na && q < chunks; ++a) {
      while (q < chunks &&
             sum * static_cast<std::uint64_t>(chunks) >= total * static_cast<std::uint64_t>(q))
        chunk_begin_[static_cast<std::size_t>(q++)] = static_cast<std::uint32_t>(a);
      sum += of(owners[a]).size() + 1u;
    }
    for (auto& l : lo) l.fill(~0u);
    for (auto& h : hi) h.fill(0);
#pragma omp parallel for schedule(static)
    for (int c = 0; c < chunks; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      const auto write = [&](std::uint32_t k) {
        const std::size_t b = k < split ? 0 : 1;
        lo[b][cc] = std::min(lo[b][cc], k), hi[b][cc] = std::max(hi[b][cc], k);
      };
      for (std::uint32_t a = chunk_begin_[cc]; a < chunk_begin_[cc + 1]; ++a) {
        write(owners[a]);
        for (const std::uint32_t j : of(owners[a])) write(j);
      }
    }
    for (const int colours : {2, 3}) {
      bool disjoint = true;
      for (int c = 0; c < chunks && disjoint; ++c)
        for (int d = c + colours; d < chunks && disjoint; d += colours)
          for (std::size_t b = 0; b < 2 && disjoint; ++b) {
            const auto u = static_cast<std::size_t>(c), v = static_cast<std::size_t>(d);
            if (lo[b][u] > hi[b][u] || lo[b][v] > hi[b][v]) continue;  // nothing written there
            disjoint = hi[b][u] < lo[b][v] || hi[b][v] < lo[b][u];
          }
      if (disjoint) {
        colours_ = colours;
        return;
      }
    }
  }
  chunk_begin_.assign({0, static_cast<std::uint32_t>(na)});
  colours_ = 1;
}

}  // namespace scree::solver
