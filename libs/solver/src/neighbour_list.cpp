// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <array>

#include "scree/solver/neighbour_list.h"

namespace scree::solver {

// Chunks of about equal work (an owner weighs its entries plus one). A chunk writes to its
// owners and their list entries, which lie in an index interval: particles are sorted by
// cell, so a pair spans at most about one layer of cells in index order. Chunks of one colour
// must write disjoint intervals. The most chunks (up to kMaxChunks) and, for them, the fewest
// colours (2, else 3) that pass are kept; fewer, thicker chunks are tried when chunks are
// thinner than a pair's reach. A single chunk is always safe.
void NeighbourList::colour(std::span<const std::uint32_t> owners) {
  const std::size_t na = owners.size();
  std::uint64_t total = 0;
  for (const std::uint32_t k : owners) total += of(k).size() + 1u;
  std::array<std::uint32_t, kMaxChunks> lo, hi;  // write interval of each chunk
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
    lo.fill(~0u);
    hi.fill(0);
#pragma omp parallel for schedule(static)
    for (int c = 0; c < chunks; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      for (std::uint32_t a = chunk_begin_[cc]; a < chunk_begin_[cc + 1]; ++a) {
        const std::uint32_t k = owners[a];
        lo[cc] = std::min(lo[cc], k), hi[cc] = std::max(hi[cc], k);
        for (const std::uint32_t j : of(k))
          lo[cc] = std::min(lo[cc], j), hi[cc] = std::max(hi[cc], j);
      }
    }
    for (const int colours : {2, 3}) {
      bool disjoint = true;
      for (int c = 0; c < chunks && disjoint; ++c)
        for (int d = c + colours; d < chunks && disjoint; d += colours) {
          const auto a = static_cast<std::size_t>(c), b = static_cast<std::size_t>(d);
          if (lo[a] > hi[a] || lo[b] > hi[b]) continue;  // an empty chunk writes nothing
          disjoint = hi[a] < lo[b] || hi[b] < lo[a];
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
