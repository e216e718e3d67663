// SPDX-License-Identifier: Apache-2.0
// Same bits at any thread count (the project's rule, README "sphrun"), on a scene that uses
// what the simple tests do not: walls of two ids (a wide floor and a stake), Coulomb friction,
// the guards (action warn, with a grain started inside the stake so that the wall-crossing
// guard counts one), integrated density and the active set (the floor reaches 30 dp past the
// sand, so most of it is inactive and the set changes as the sand moves). Each run starts
// from the same particles; after the steps every field of every particle, the clock, the
// guards' counts and the per-wall forces must be equal bit for bit with 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <numbers>
#include <span>
#include <stdexcept>
#include <vector>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/solver/solver.h"
#include "solver_fixture.h"

namespace scree::solver {
namespace {

using test::addParticle;
using test::baseParameters;
using test::latticeMass;

ParticleSet scene(const RunParameters& p) {
  const double dp = p.particle_spacing;
  ParticleSet set;
  addStandardFields(set);
  const double mass = latticeMass(p);
  // Sand: 8 x 6 x 6, thrown at the stake at 1 m/s.
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 8; ++i) {
        addParticle(set, p, mass, (i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp, kSand);
        set.f64(field::kVelocity, 0)[set.size() - 1] = 1.0;
      }
  // A grain inside the stake's layers (the wall-crossing guard counts it and goes on).
  addParticle(set, p, mass, 14.5 * dp, 2.5 * dp, 2.5 * dp, kSand);
  // Floor (wall 0): two layers, from 30 dp upstream to 30 dp downstream and across.
  for (int k = -2; k < 0; ++k)
    for (int j = -30; j < 36; ++j)
      for (int i = -30; i < 40; ++i) {
        addParticle(set, p, mass, (i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp, kWall);
        set.f64(field::kNormal, 2)[set.size() - 1] = 1.0;
      }
  // Stake (wall 1): 3 dp thick along x, 6 dp wide, 8 dp high, 4 dp past the sand's front;
  // normals facing the sand (-x).
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 12; i < 15; ++i) {
        addParticle(set, p, mass, (i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp, kWall);
        set.i32(field::kWallId)[set.size() - 1] = 1;
        set.f64(field::kNormal, 0)[set.size() - 1] = -1.0;
      }
  return set;
}

struct Outcome {
  ParticleSet particles;
  double time = 0;
  long steps = 0, sorts = 0;
  std::size_t chunks = 0;  // of the pair passes at the end
  GuardWarnings warnings;
  std::vector<std::array<double, 3>> wall_forces;
};

RunParameters parameters(Integrator integrator) {
  RunParameters p = baseParameters(0.01, DensityModel::continuity);
  p.integrator = integrator;
  p.gravity = {0, 0, -9.81};
  p.boundary_model = WallModel::coulomb;
  p.wall_friction_angle = 25 * std::numbers::pi / 180;
  p.viscosity_alpha = 1.0;
  p.guard_action = GuardAction::warn;
  p.wall_names = {"floor", "stake"};
  p.domain_min = {-0.5, -0.5, -0.5};
  p.domain_max = {0.5, 0.5, 0.5};
  return p;
}

void record(Solver& solver, Outcome& o) {
  solver.updateDerivedFields();
  o.time = solver.time();
  o.steps = solver.stepCount();
  o.sorts = solver.phaseSeconds().sorts;
  o.chunks = solver.pairChunks();
  o.warnings = solver.guardWarnings();
  o.wall_forces = solver.wallForceByWall();
}

Outcome run(int threads, int steps, Integrator integrator = Integrator::predictor_corrector) {
  const RunParameters p = parameters(integrator);
  Outcome o;
  o.particles = scene(p);
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  {
    Solver solver(p, o.particles);
    for (int s = 0; s < steps; ++s) solver.step();
    record(solver, o);
  }
  omp_set_num_threads(before);
  return o;
}

// Every field of every particle equal bit for bit.
void expectSameParticles(const ParticleSet& one, const ParticleSet& two) {
  ASSERT_EQ(one.size(), two.size());
  const std::size_t n = one.size();
  for (const FieldSpec& f : one.fields())
    for (int c = 0; c < f.components; ++c) {
      if (f.type == FieldType::Float64) {
        const auto a = one.f64(f.name, c), b = two.f64(f.name, c);
        EXPECT_EQ(std::memcmp(a.data(), b.data(), n * sizeof(double)), 0)
            << "field " << f.name << "[" << c << "] differs";
      } else {
        const auto a = one.i32(f.name, c), b = two.i32(f.name, c);
        EXPECT_EQ(std::memcmp(a.data(), b.data(), n * sizeof(std::int32_t)), 0)
            << "field " << f.name << "[" << c << "] differs";
      }
    }
}

void expectSameRun(const Outcome& one, const Outcome& two) {
  EXPECT_EQ(std::memcmp(&one.time, &two.time, sizeof one.time), 0);
  EXPECT_EQ(one.steps, two.steps);
  EXPECT_EQ(one.warnings.wall_crossings, two.warnings.wall_crossings);
  EXPECT_EQ(one.warnings.wall_crossing_grains, two.warnings.wall_crossing_grains);
  EXPECT_EQ(one.warnings.density, two.warnings.density);
  EXPECT_EQ(one.warnings.removed, two.warnings.removed);
  ASSERT_EQ(one.wall_forces.size(), 2u);
  ASSERT_EQ(two.wall_forces.size(), 2u);
  EXPECT_EQ(
      std::memcmp(one.wall_forces.data(), two.wall_forces.data(), sizeof(one.wall_forces[0]) * 2),
      0);
  expectSameParticles(one.particles, two.particles);
}

TEST(Threads, AWalledCoulombGuardedSceneIsBitIdenticalOnOneAndTwoThreads) {
  const int steps = 400;
  const Outcome one = run(1, steps), two = run(2, steps);
  expectSameRun(one, two);
  EXPECT_EQ(one.warnings.wall_crossing_grains, 1) << "the grain in the stake was not counted";
  // The sand reached the stake and moved far enough to be sorted again (the active set
  // rebuilt), else the comparison proves little.
  EXPECT_GE(one.sorts, 2) << "the particles were sorted only at the start";
  EXPECT_EQ(one.sorts, two.sorts);
  EXPECT_NE(one.wall_forces[1][0], 0.0) << "the sand never touched the stake";
}

// The leapfrog carries a half step in particle fields and its next dt between steps: the same
// scene, the same bits on 1 and 2 threads. (Suite Threads, label reference, as the one above:
// on a busy machine the 2-thread run takes seconds, 12 s at load 6.)
TEST(Threads, TheLeapfrogOnAWalledCoulombGuardedSceneIsBitIdenticalOnOneAndTwoThreads) {
  const int steps = 400;
  const Outcome one = run(1, steps, Integrator::leapfrog),
                two = run(2, steps, Integrator::leapfrog);
  expectSameRun(one, two);
  EXPECT_EQ(one.warnings.wall_crossing_grains, 1) << "the grain in the stake was not counted";
  EXPECT_GE(one.sorts, 2) << "the particles were sorted only at the start";
  EXPECT_EQ(one.sorts, two.sorts);
  EXPECT_NE(one.wall_forces[1][0], 0.0) << "the sand never touched the stake";
}

// Walls sort in a block of their own, ahead of the sand (CellGrid, NeighbourList::colour): a
// long sand bed sliding on a floor must still be cut into chunks that two threads share, and
// give the same bits on 1 and 2 threads. (The scene above is too small to be cut at all.)
TEST(Threads, ALongBedOnAFloorIsCutIntoChunksAndBitIdenticalOnOneAndTwoThreads) {
  RunParameters p = parameters(Integrator::leapfrog);
  p.domain_max[0] = 1.0;
  const double dp = p.particle_spacing, mass = latticeMass(p);
  ParticleSet start;
  addStandardFields(start);
  for (int k = 0; k < 4; ++k)  // sand 60 x 4 x 4, sliding along x at 0.5 m/s
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 60; ++i) {
        addParticle(start, p, mass, (i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp, kSand);
        start.f64(field::kVelocity, 0)[start.size() - 1] = 0.5;
      }
  for (int k = -2; k < 0; ++k)  // floor: two layers, 5 dp beyond the sand on every side
    for (int j = -5; j < 9; ++j)
      for (int i = -5; i < 70; ++i) {
        addParticle(start, p, mass, (i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp, kWall);
        start.f64(field::kNormal, 2)[start.size() - 1] = 1.0;
      }
  std::array<ParticleSet, 2> sets{start, start};
  std::array<std::size_t, 2> chunks{};
  const int before = omp_get_max_threads();
  for (int run = 0; run < 2; ++run) {
    omp_set_num_threads(run + 1);
    Solver solver(p, sets[static_cast<std::size_t>(run)]);
    for (int s = 0; s < 200; ++s) solver.step();
    chunks[static_cast<std::size_t>(run)] = solver.pairChunks();
  }
  omp_set_num_threads(before);
  EXPECT_GT(chunks[1], 3u) << "the pairs run as one chunk: two threads never share them";
  EXPECT_EQ(chunks[0], chunks[1]);
  expectSameParticles(sets[0], sets[1]);
}

// What a checkpoint keeps of a set: the fields marked in_checkpoint (io::writeCheckpoint), and
// the standard ones sphrun adds back on --resume (pressure as zeros).
ParticleSet checkpointed(const ParticleSet& set) {
  ParticleSet out;
  for (const FieldSpec& f : set.fields())
    if (f.in_checkpoint) out.addField(f);
  out.resize(set.size());
  for (const FieldSpec& f : set.fields()) {
    if (!f.in_checkpoint) continue;
    for (int c = 0; c < f.components; ++c) {
      if (f.type == FieldType::Float64) {
        const auto from = set.f64(f.name, c);
        std::copy(from.begin(), from.end(), out.f64(f.name, c).begin());
      } else {
        const auto from = set.i32(f.name, c);
        std::copy(from.begin(), from.end(), out.i32(f.name, c).begin());
      }
    }
  }
  addStandardFields(out);
  return out;
}

// A run resumed from a checkpoint, as sphrun --resume does it through the solver's API (the
// particles' checkpointed fields, the clock, the guard counts, the integrator's run state),
// against the same run left alone, which rebuilds its lists after the checkpoint as sphrun's
// does: every field bit-identical after 150 more steps. Resumed without the run state, the
// leapfrog starts afresh (it evaluates the rates at the whole step again), and the run
// differs: the state is what carries it across.
TEST(Leapfrog, ARunResumedFromACheckpointIsBitIdentical) {
  const RunParameters p = parameters(Integrator::leapfrog);
  const int before = 150, after = 150;
  Outcome whole;
  whole.particles = scene(p);
  ParticleSet saved;
  IntegratorState state;
  double time = 0;
  long step = 0;
  GuardWarnings warnings;
  std::vector<std::int32_t> crossed;
  {
    Solver solver(p, whole.particles);
    for (int s = 0; s < before; ++s) solver.step();
    saved = checkpointed(whole.particles);
    state = solver.integratorState();
    time = solver.time();
    step = solver.stepCount();
    warnings = solver.guardWarnings();
    crossed = solver.crossedGrainIds();
    solver.rebuildListsNextStep();
    for (int s = 0; s < after; ++s) solver.step();
    record(solver, whole);
  }
  ASSERT_EQ(state.size(), 1u);
  EXPECT_GT(state.front().second, 0.0);
  const auto resume = [&](bool with_state) {
    Outcome o;
    o.particles = saved;
    Solver solver(p, o.particles);
    solver.setClock(time, step);
    solver.restoreGuardWarnings(warnings, crossed);
    if (with_state) solver.restoreIntegratorState(state);
    for (int s = 0; s < after; ++s) solver.step();
    record(solver, o);
    return o;
  };
  expectSameRun(whole, resume(true));
  const Outcome restarted = resume(false);
  const ParticleSet& w = whole.particles;
  const std::span<const double> a = w.f64(field::kVelocity, 0),
                                b = restarted.particles.f64(field::kVelocity, 0);
  EXPECT_NE(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0)
      << "resumed without its run state the leapfrog took the same steps";
  // A run state with a set that lacks the half-step fields (a scene, not a checkpoint), or
  // given to the predictor-corrector, which carries none, is refused.
  ParticleSet fresh = scene(p);
  Solver unprimed(p, fresh);
  EXPECT_THROW(unprimed.restoreIntegratorState(state), std::invalid_argument);
  ParticleSet other = scene(p);
  Solver corrector(parameters(Integrator::predictor_corrector), other);
  EXPECT_THROW(corrector.restoreIntegratorState(state), std::invalid_argument);
}

}  // namespace
}  // namespace scree::solver
