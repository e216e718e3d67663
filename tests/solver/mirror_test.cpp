// SPDX-License-Identifier: Apache-2.0
// Symmetry planes through the solver (solver_mirror.cpp): a scene symmetric about x = 0 (and
// y = 0) run on one side of its planes, with the sand's mirror images as ghosts, takes the
// steps of the whole scene: every real particle's position, velocity, density and stress
// equal its counterpart's in the whole scene to rounding. A sheared, compressed block of sand
// on a Coulomb floor (friction, walls across the plane, an elastic-plastic stress), 40 steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>

#include "scree/core/error.h"
#include "scree/core/mirror_images.h"
#include "scree/core/particle_set.h"
#include "scree/solver/solver.h"
#include "solver_fixture.h"

namespace scree::solver {
namespace {

RunParameters blockParameters() {
  RunParameters p = test::baseParameters(0.01, DensityModel::continuity);
  p.boundary_model = WallModel::coulomb;
  p.wall_friction_angle = 20 * std::numbers::pi / 180;
  p.wall_names = {"floor"};
  p.material.model = YieldModel::mohr_coulomb;
  p.gravity = {0, 0, -9.81};
  return p;
}

// The block (8 x 8 x 6 sites about the z axis) and its floor (3 layers, 14 x 14 sites),
// with a velocity and stress field that the reflections x -> -x and y -> -y map onto
// themselves; only the particles with x > -keep_x and y > -keep_y (walls) or x, y > 0 (sand,
// where keep > 0).
ParticleSet block(const RunParameters& p, double keep_x, double keep_y) {
  const double dp = p.particle_spacing, m = test::latticeMass(p);
  ParticleSet set;
  addStandardFields(set);
  std::int32_t id = 0;
  const auto add = [&](double x, double y, double z, ParticleKind kind) {
    const bool cut_x = keep_x > 0 && (kind == kSand ? x < 0 : x < -keep_x);
    const bool cut_y = keep_y > 0 && (kind == kSand ? y < 0 : y < -keep_y);
    if (cut_x || cut_y) {
      ++id;
      return;
    }
    test::addParticle(set, p, m, x, y, z, kind);
    const std::size_t i = set.size() - 1;
    set.i32(field::kId)[i] = id++;
    if (kind != kSand) return;
    const double u = x / dp, v = y / dp, w = z / dp;
    set.f64(field::kVelocity, 0)[i] = 0.05 * u;
    set.f64(field::kVelocity, 1)[i] = -0.03 * v;
    set.f64(field::kVelocity, 2)[i] = -0.02 * (1 + 0.1 * (u * u + v * v));
    set.f64(field::kDensity)[i] = p.material.density * (1 + 2e-4 * (u * u + v * v) + 1e-3 * w);
    const double S[6] = {
        300 + 10 * u * u, -200 + 5 * v * v, -100, 20 * u * v,
        15 * v * w,       -12 * u * w};  // xy odd in x and y, yz odd in y, zx odd in x
    for (int c = 0; c < 6; ++c) set.f64(field::kDeviatoricStress, c)[i] = S[c];
  };
  for (int k = 0; k < 6; ++k)
    for (int j = -4; j < 4; ++j)
      for (int i = -4; i < 4; ++i) add((i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp, kSand);
  for (int k = 0; k < 3; ++k)
    for (int j = -7; j < 7; ++j)
      for (int i = -7; i < 7; ++i) add((i + 0.5) * dp, (j + 0.5) * dp, -(k + 0.5) * dp, kWall);
  return set;
}

void expectTheWholeScenesSteps(const std::vector<SymmetryPlane>& planes) {
  const RunParameters whole_params = blockParameters();
  RunParameters part_params = whole_params;
  part_params.symmetry_planes = planes;
  // Walls behind a plane as deep as sphprep keeps them (geometry/symmetry.h: 2.2 supports).
  const double reach = 2.2 * whole_params.kernelSupportRadius();
  bool mirror_x = false, mirror_y = false;
  for (const auto& plane : planes) (plane.axis == 0 ? mirror_x : mirror_y) = true;
  ParticleSet whole = block(whole_params, 0, 0);
  ParticleSet part = block(whole_params, mirror_x ? reach : 0, mirror_y ? reach : 0);
  Solver whole_solver(whole_params, whole), part_solver(part_params, part);
  for (int s = 0; s < 40; ++s) {
    whole_solver.step();
    part_solver.step();
  }
  std::map<std::int32_t, std::size_t> at;
  for (std::size_t i = 0; i < whole.size(); ++i) at[whole.i32(field::kId)[i]] = i;
  const auto mirror_of = part.i32(field::kMirrorOf);
  std::size_t compared = 0;
  double moved = 0, dx = 0, dv = 0, drho = 0, ds = 0;  // the largest differences
  for (std::size_t i = 0; i < part.size(); ++i) {
    if (part.i32(field::kKind)[i] != kSand || mirror_of[i] >= 0) continue;
    const std::size_t w = at.at(part.i32(field::kId)[i]);
    for (int c = 0; c < 3; ++c) {
      dx = std::max(dx,
                    std::abs(part.f64(field::kPosition, c)[i] - whole.f64(field::kPosition, c)[w]));
      dv = std::max(dv,
                    std::abs(part.f64(field::kVelocity, c)[i] - whole.f64(field::kVelocity, c)[w]));
      EXPECT_NEAR(part.f64(field::kPosition, c)[i], whole.f64(field::kPosition, c)[w], 1e-15);
      EXPECT_NEAR(part.f64(field::kVelocity, c)[i], whole.f64(field::kVelocity, c)[w], 1e-13);
    }
    EXPECT_NEAR(part.f64(field::kDensity)[i], whole.f64(field::kDensity)[w], 1e-10);
    drho = std::max(drho, std::abs(part.f64(field::kDensity)[i] - whole.f64(field::kDensity)[w]));
    for (int c = 0; c < 6; ++c) {
      ds = std::max(ds, std::abs(part.f64(field::kDeviatoricStress, c)[i] -
                                 whole.f64(field::kDeviatoricStress, c)[w]));
      EXPECT_NEAR(part.f64(field::kDeviatoricStress, c)[i],
                  whole.f64(field::kDeviatoricStress, c)[w], 1e-9);
    }
    moved = std::max(moved, std::abs(whole.f64(field::kVelocity, 2)[w] + 0.02));
    ++compared;
  }
  std::printf(
      "largest differences from the whole scene: position %.2g m, velocity %.2g m/s, "
      "density %.2g kg/m^3, stress %.2g Pa (velocity change %.3g m/s)\n",
      dx, dv, drho, ds, moved);
  EXPECT_EQ(compared, 384u / (mirror_x && mirror_y ? 4 : 2));
  EXPECT_GT(moved, 1e-3);  // the forces did change the velocities the test compares
  EXPECT_NEAR(part_solver.time(), whole_solver.time(), 1e-12);
}

TEST(SymmetryPlanes, AHalfTakesTheStepsOfTheWholeScene) {
  expectTheWholeScenesSteps({{0, 0.0, 1}});
}

TEST(SymmetryPlanes, AQuarterTakesTheStepsOfTheWholeScene) {
  expectTheWholeScenesSteps({{0, 0.0, 1}, {1, 0.0, 1}});
}

// Plane strain: a slab between two facing planes across y (a layer infinite in y) whose
// state does not depend on y. A slab 4 dp wide and one 12 dp wide are the same layer, so after
// 40 steps each particle of the narrow one equals the particle of the same lattice site in
// the wide one to rounding, and no particle moves across the slab. The block of the tests
// above, 8 x 6 sites in x and z, its fields made even in y (vy, xy and yz zero); the floor 14
// sites long and as deep behind each face as sphprep keeps it.
ParticleSet slab(const RunParameters& p, int width_sites) {
  const double dp = p.particle_spacing, m = test::latticeMass(p);
  const int reach = static_cast<int>(std::ceil(2.2 * p.kernelSupportRadius() / dp));
  ParticleSet set;
  addStandardFields(set);
  const auto add = [&](int i, int j, int k, ParticleKind kind) {
    const double x = (i + 0.5) * dp, y = (j + 0.5) * dp, z = (k + 0.5) * dp;
    test::addParticle(set, p, m, x, y, z, kind);
    const std::size_t n = set.size() - 1;
    set.i32(field::kId)[n] = ((k + 10) * 100 + (j + 50)) * 100 + (i + 50);
    if (kind != kSand) return;
    const double u = x / dp, w = z / dp;
    set.f64(field::kVelocity, 0)[n] = 0.05 * u;
    set.f64(field::kVelocity, 2)[n] = -0.02 * (1 + 0.1 * u * u);
    set.f64(field::kDensity)[n] = p.material.density * (1 + 2e-4 * u * u + 1e-3 * w);
    const double S[6] = {300 + 10 * u * u, -200, -100, 0, 0, -12 * u * w};
    for (int c = 0; c < 6; ++c) set.f64(field::kDeviatoricStress, c)[n] = S[c];
  };
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < width_sites; ++j)
      for (int i = -4; i < 4; ++i) add(i, j, k, kSand);
  for (int k = -3; k < 0; ++k)
    for (int j = -reach; j < width_sites + reach; ++j)
      for (int i = -7; i < 7; ++i) add(i, j, k, kWall);
  return set;
}

TEST(SymmetryPlanes, ASlabIsPlaneStrainWhateverItsWidth) {
  RunParameters narrow_params = blockParameters(), wide_params = narrow_params;
  const double dp = narrow_params.particle_spacing;
  narrow_params.symmetry_planes = {{1, 0.0, 1}, {1, 4 * dp, -1}};
  wide_params.symmetry_planes = {{1, 0.0, 1}, {1, 12 * dp, -1}};
  ParticleSet narrow = slab(narrow_params, 4), wide = slab(wide_params, 12);
  Solver narrow_solver(narrow_params, narrow), wide_solver(wide_params, wide);
  for (int s = 0; s < 40; ++s) {
    narrow_solver.step();
    wide_solver.step();
  }
  std::map<std::int32_t, std::size_t> at;
  for (std::size_t i = 0; i < wide.size(); ++i)
    if (wide.i32(field::kMirrorOf)[i] < 0) at[wide.i32(field::kId)[i]] = i;
  std::size_t compared = 0;
  double dx = 0, dv = 0, ds = 0, across = 0, moved = 0;
  for (std::size_t i = 0; i < narrow.size(); ++i) {
    if (narrow.i32(field::kKind)[i] != kSand || narrow.i32(field::kMirrorOf)[i] >= 0) continue;
    const std::size_t w = at.at(narrow.i32(field::kId)[i]);
    for (int c = 0; c < 3; ++c) {
      dx = std::max(
          dx, std::abs(narrow.f64(field::kPosition, c)[i] - wide.f64(field::kPosition, c)[w]));
      dv = std::max(
          dv, std::abs(narrow.f64(field::kVelocity, c)[i] - wide.f64(field::kVelocity, c)[w]));
    }
    for (int c = 0; c < 6; ++c)
      ds = std::max(ds, std::abs(narrow.f64(field::kDeviatoricStress, c)[i] -
                                 wide.f64(field::kDeviatoricStress, c)[w]));
    across = std::max(across, std::abs(narrow.f64(field::kVelocity, 1)[i]));
    moved = std::max(moved, std::abs(narrow.f64(field::kVelocity, 2)[i] + 0.02));
    ++compared;
  }
  std::printf(
      "slab 4 dp against 12 dp wide: position %.2g m, velocity %.2g m/s, stress %.2g Pa; "
      "largest speed across the slab %.2g m/s (velocity change %.3g m/s)\n",
      dx, dv, ds, across, moved);
  EXPECT_EQ(compared, 8u * 4u * 6u);
  EXPECT_LT(dx, 1e-15);
  EXPECT_LT(dv, 1e-13);
  EXPECT_LT(ds, 1e-9);
  EXPECT_LT(across, 1e-13);
  EXPECT_GT(moved, 1e-3);  // the forces did change the velocities the test compares
}

// Two planes on one axis closer than a list radius: the images across one face would need
// images across the other.
TEST(SymmetryPlanes, ASlabNarrowerThanTheListsReachIsRefused) {
  RunParameters p = blockParameters();
  const double dp = p.particle_spacing;
  p.symmetry_planes = {{1, 0.0, 1}, {1, 2 * dp, -1}};  // 2 dp < 1.1 x 2.4 dp
  ParticleSet set = slab(p, 2);
  EXPECT_THROW(Solver(p, set), Error);
}

}  // namespace
}  // namespace scree::solver
