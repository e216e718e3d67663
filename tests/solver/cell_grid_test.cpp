// SPDX-License-Identifier: Apache-2.0
// The cell-list neighbour search against brute force (STYLE.md lesson 11, after SWIFT): every
// pair closer than the support must be among the candidates, each candidate list must hold
// every particle at most once, and the sort must be a stable permutation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "scree/solver/cell_grid.h"

namespace scree::solver {
namespace {

struct Points {
  std::vector<double> x, y, z;
  void add(double a, double b, double c) {
    x.push_back(a);
    y.push_back(b);
    z.push_back(c);
  }
  std::size_t size() const { return x.size(); }
};

// Uniform double in [0, 1) from two mt19937 draws with explicit integer arithmetic (the
// genrand_res53 recipe), so the points are the same on every standard library; the
// std::uniform_real_distribution algorithm is not specified by the standard.
double uniform(std::mt19937& g) {
  const auto a = static_cast<std::uint32_t>(g() >> 5), b = static_cast<std::uint32_t>(g() >> 6);
  return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
}

// Checks the grid against brute force for pairs with r < support; cell_size >= support.
// Returns the number of pairs checked so a test can assert it was not vacuous.
// With blocks (one 0/1 per point), also checks that block 0 comes first.
std::size_t checkAgainstBruteForce(const Points& p, double support, double cell_size,
                                   const std::vector<std::uint8_t>& block = {}) {
  CellGrid grid;
  grid.build(p.x, p.y, p.z, cell_size, block);
  if (!block.empty()) {
    const auto first = static_cast<std::size_t>(std::count(block.begin(), block.end(), 0));
    EXPECT_EQ(grid.secondBlockBegin(), first);
    for (std::size_t k = 0; k < p.size(); ++k)
      EXPECT_EQ(block[grid.sortedOrder()[k]], k < first ? 0 : 1) << "sorted particle " << k;
  }
  const auto order = grid.sortedOrder();
  const std::size_t n = p.size();
  EXPECT_EQ(order.size(), n);
  // sortedOrder is a permutation; rank[i] is the sorted position of input particle i.
  std::vector<std::uint32_t> rank(n, UINT32_MAX);
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_LT(order[k], n);
    EXPECT_EQ(rank[order[k]], UINT32_MAX) << "input " << order[k] << " appears twice";
    rank[order[k]] = static_cast<std::uint32_t>(k);
  }
  // Candidate sets in sorted indices, with a duplicate check.
  std::vector<std::vector<std::uint32_t>> cand(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    grid.forEachCandidate(k, [&](std::uint32_t j) { cand[k].push_back(j); });
    auto c = cand[k];
    std::sort(c.begin(), c.end());
    EXPECT_TRUE(std::adjacent_find(c.begin(), c.end()) == c.end())
        << "sorted particle " << k << " lists a candidate twice";
    EXPECT_TRUE(std::binary_search(c.begin(), c.end(), k)) << "self missing for " << k;
    EXPECT_TRUE(c.empty() || c.back() < n);
    cand[k] = std::move(c);
  }
  std::size_t pairs = 0, missing = 0;
  const double s2 = support * support;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      // The same arithmetic as the solver's pair test (r^2 < support^2).
      if (dx * dx + dy * dy + dz * dz >= s2) continue;
      ++pairs;
      if (!std::binary_search(cand[rank[i]].begin(), cand[rank[i]].end(), rank[j])) {
        if (++missing <= 5)
          ADD_FAILURE() << "pair (" << i << ", " << j
                        << ") at r = " << std::sqrt(dx * dx + dy * dy + dz * dz)
                        << " is not a candidate";
      }
    }
  EXPECT_EQ(missing, 0u) << "of " << pairs << " pairs within the support";
  return pairs;
}

TEST(CellGrid, FindsEveryPairOfRandomPoints) {
  std::mt19937 g(20240611);
  Points p;
  for (int i = 0; i < 2000; ++i) {
    const double a = uniform(g), b = uniform(g), c = uniform(g);
    p.add(-0.3 + 0.7 * a, 0.1 + 0.5 * b, 2.0 + 0.4 * c);  // a box of 0.7 x 0.5 x 0.4 m
  }
  const double support = 0.06;
  // About 2000 * (4/3 pi 0.06^3) / 0.14 = 13 neighbours each: a dense, non-vacuous check.
  EXPECT_GT(checkAgainstBruteForce(p, support, support), 15000u);
  // The solver's cells carry a skin (support * 1.025); larger cells must still work.
  checkAgainstBruteForce(p, support, support * 1.025);
}

TEST(CellGrid, TwoBlocksFindEveryPairAcrossThem) {
  // The solver's walls (block 0) and sand (block 1): every pair within and across the blocks
  // is still a candidate, with the blocks in that order.
  std::mt19937 g(20261225);
  Points p;
  std::vector<std::uint8_t> block;
  for (int i = 0; i < 1500; ++i) {
    const double a = uniform(g), b = uniform(g), c = uniform(g);
    p.add(0.6 * a, 0.4 * b, 0.3 * c);
    block.push_back(static_cast<std::uint8_t>(g() % 3 == 0));  // a third in block 1
  }
  EXPECT_GT(checkAgainstBruteForce(p, 0.05, 0.05 * 1.1, block), 10000u);
  // One block empty, either way.
  checkAgainstBruteForce(p, 0.05, 0.05, std::vector<std::uint8_t>(p.size(), 0));
  checkAgainstBruteForce(p, 0.05, 0.05, std::vector<std::uint8_t>(p.size(), 1));
}

TEST(CellGrid, ASortedFirstBlockStaysInPlace) {
  // Block 0 sorted once keeps its order when only block 1 moves: the walls' part of the
  // solver's later permutations is the identity.
  std::mt19937 g(5);
  Points p;
  std::vector<std::uint8_t> block;
  for (int i = 0; i < 400; ++i) {
    p.add(uniform(g), uniform(g), uniform(g));
    block.push_back(static_cast<std::uint8_t>(i % 4 == 0));
  }
  p.add(0.0, 0.0, 0.0), block.push_back(0);  // fixes the box: block 1 stays inside it
  p.add(1.0, 1.0, 1.0), block.push_back(0);
  CellGrid grid;
  grid.build(p.x, p.y, p.z, 0.1, block);
  const auto reorder = [&](auto& v) {
    auto copy = v;
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = copy[grid.sortedOrder()[k]];
  };
  reorder(p.x), reorder(p.y), reorder(p.z), reorder(block);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (block[i] != 0) p.x[i] = 0.99 * uniform(g);  // block 1 moves
  grid.build(p.x, p.y, p.z, 0.1, block);
  const std::uint32_t first = grid.secondBlockBegin();
  EXPECT_EQ(first, 302u);
  for (std::uint32_t k = 0; k < first; ++k) EXPECT_EQ(grid.sortedOrder()[k], k);
}

// Walls (block 0) on the faces of a unit box and sand (block 1) inside it, already in the
// order of a first sort, as the solver holds them.
struct SortedScene {
  Points p;
  std::vector<std::uint8_t> block;
  CellGrid grid;
  explicit SortedScene(std::uint32_t seed) {
    std::mt19937 g(seed);
    for (int i = 0; i < 600; ++i) {
      const double a = uniform(g), b = uniform(g);
      p.add(a, b, 0.0), block.push_back(0);
      p.add(a, 0.0, b), block.push_back(0);
    }
    p.add(0.0, 0.0, 0.0), block.push_back(0);  // the box's corners
    p.add(1.0, 1.0, 1.0), block.push_back(0);
    for (int i = 0; i < 300; ++i) p.add(uniform(g), uniform(g), uniform(g)), block.push_back(1);
    sortFully();
  }
  // A full build, and the particles put in its order (as the solver's permute does).
  void sortFully() {
    grid.build(p.x, p.y, p.z, 0.07, block);
    const auto order = grid.sortedOrder();
    const auto reorder = [&](auto& v) {
      auto copy = v;
      for (std::size_t k = 0; k < v.size(); ++k) v[k] = copy[order[k]];
    };
    reorder(p.x), reorder(p.y), reorder(p.z), reorder(block);
  }
};

std::vector<std::vector<std::uint32_t>> candidatesOf(const CellGrid& grid) {
  std::vector<std::vector<std::uint32_t>> out(grid.particleCount());
  for (std::uint32_t k = 0; k < out.size(); ++k)
    grid.forEachCandidate(k, [&](std::uint32_t j) { out[k].push_back(j); });
  return out;
}

TEST(CellGrid, ResortingTheSecondBlockAloneGivesTheFullBuild) {
  // The solver's sand moves, some leaves, images are added at the end: re-sorting the sand
  // alone must give the order, cells and candidates (in their order: the sums' order) of a
  // full build of the same particles.
  SortedScene s(11);
  std::mt19937 g(12);
  for (std::size_t i = 0; i < s.p.size(); ++i)
    if (s.block[i] != 0) s.p.x[i] = uniform(g), s.p.z[i] = 0.5 * s.p.z[i];
  for (int i = 0; i < 40; ++i) s.p.add(uniform(g), uniform(g), 0.9), s.block.push_back(1);
  for (int i = 0; i < 25; ++i)
    s.p.x.pop_back(), s.p.y.pop_back(), s.p.z.pop_back(), s.block.pop_back();
  ASSERT_TRUE(s.grid.rebuildSecondBlock(s.p.x, s.p.y, s.p.z));
  CellGrid full;
  full.build(s.p.x, s.p.y, s.p.z, 0.07, s.block);
  EXPECT_EQ(s.grid.secondBlockBegin(), full.secondBlockBegin());
  EXPECT_TRUE(std::ranges::equal(s.grid.sortedOrder(), full.sortedOrder()));
  for (std::uint32_t k = 0; k < s.p.size(); ++k) ASSERT_EQ(s.grid.cellOf(k), full.cellOf(k)) << k;
  EXPECT_EQ(candidatesOf(s.grid), candidatesOf(full));
  // A grain beyond the box the walls span grows the grid by a power of two of cells: 0.5 m
  // beyond is 8 cells of 0.07 m (to 1.56 m), which needs the full build; within them, a
  // re-sort of the sand is that build again; 0.6 m needs 16 cells, a full build again.
  s.p.x.back() = 1.5;
  EXPECT_FALSE(s.grid.rebuildSecondBlock(s.p.x, s.p.y, s.p.z));
  s.sortFully();
  s.p.x.back() = 1.55;
  ASSERT_TRUE(s.grid.rebuildSecondBlock(s.p.x, s.p.y, s.p.z));
  full.build(s.p.x, s.p.y, s.p.z, 0.07, s.block);
  EXPECT_TRUE(std::ranges::equal(s.grid.sortedOrder(), full.sortedOrder()));
  EXPECT_EQ(candidatesOf(s.grid), candidatesOf(full));
  s.p.x.back() = 1.6;
  EXPECT_FALSE(s.grid.rebuildSecondBlock(s.p.x, s.p.y, s.p.z));
}

TEST(CellGrid, TheFirstBlockNearTheSecondIsEveryWallWithinACellOfTheSand) {
  // Against the cells markCellsNear marks around the sand: the solver's active walls.
  SortedScene s(21);
  std::vector<std::uint8_t> near;
  s.grid.markCellsNear([&](std::uint32_t k) { return s.block[k] != 0; }, near);
  std::vector<std::uint32_t> expected;
  for (std::uint32_t k = 0; k < s.grid.secondBlockBegin(); ++k)
    if (near[s.grid.cellOf(k)] != 0) expected.push_back(k);
  std::vector<std::uint32_t> walls;
  s.grid.firstBlockNearSecond(walls);
  EXPECT_EQ(walls, expected);
  EXPECT_GT(expected.size(), 100u);                       // not vacuous: the sand fills the box
  EXPECT_LT(expected.size(), s.grid.secondBlockBegin());  // nor every wall
}

TEST(CellGrid, FindsEveryPairOnCellEdges) {
  // Points exactly on multiples of the cell size from the grid origin (the lowest point), and
  // one ulp either side, where truncation of (x - origin)/cell picks the neighbouring cell.
  const double cell = 0.1;  // not representable: the multiples round both ways
  Points p;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 3; ++j)
      for (int k = 0; k <= 2; ++k) {
        const double x = 1.0 + i * cell, y = -2.0 + j * cell, z = 0.5 + k * cell;
        p.add(x, y, z);
        p.add(std::nextafter(x, 0.0), y, std::nextafter(z, 10.0));
        p.add(x + 0.5 * cell, std::nextafter(y, 10.0), z);
        p.add(x, y + 0.999 * cell, z + 0.001 * cell);
      }
  // Support slightly above the lattice spacing so the lattice neighbours at r = cell are real
  // pairs; the cells then use the solver's skin.
  const double support = cell * (1.0 + 1e-9);
  EXPECT_GT(checkAgainstBruteForce(p, support, support * 1.025), 1000u);
  // Cells exactly the support: pairs up to the support must still be found.
  const double support2 = cell;
  EXPECT_GT(checkAgainstBruteForce(p, support2, support2), 500u);
}

TEST(CellGrid, FlatAndDegenerateSets) {
  // All points in one plane (one cell layer in z), a single point, coincident points.
  Points plane;
  std::mt19937 g(7);
  for (int i = 0; i < 500; ++i) plane.add(uniform(g), uniform(g), 0.25);
  EXPECT_GT(checkAgainstBruteForce(plane, 0.05, 0.05), 500u);

  Points one;
  one.add(3.0, -1.0, 2.0);
  checkAgainstBruteForce(one, 0.1, 0.1);

  Points same;
  for (int i = 0; i < 10; ++i) same.add(0.5, 0.5, 0.5);
  EXPECT_EQ(checkAgainstBruteForce(same, 0.1, 0.1), 90u);  // every ordered pair, r = 0

  Points none;
  CellGrid grid;
  grid.build(none.x, none.y, none.z, 0.1);
  EXPECT_TRUE(grid.sortedOrder().empty());
}

TEST(CellGrid, SortIsStableAndDependsOnlyOnInput) {
  // Two particles in one cell keep their input order; rebuilding gives the same order.
  Points p;
  p.add(0.05, 0.05, 0.05);  // cell 0
  p.add(0.95, 0.05, 0.05);  // a later cell in x
  p.add(0.01, 0.02, 0.03);  // cell 0 again, after the first
  CellGrid grid;
  grid.build(p.x, p.y, p.z, 0.1);
  const std::vector<std::uint32_t> order(grid.sortedOrder().begin(), grid.sortedOrder().end());
  EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 2, 1}));
  grid.build(p.x, p.y, p.z, 0.1);
  EXPECT_TRUE(std::equal(order.begin(), order.end(), grid.sortedOrder().begin()));
}

}  // namespace
}  // namespace scree::solver
