// SPDX-License-Identifier: Apache-2.0
#pragma once
// Predictor-corrector time integration (Monaghan 1989), written as a midpoint rule: the
// derivatives at t^n give the step dt and a half-step state; the derivatives there advance
// t^n -> t^n+1. Two force evaluations a step. The state at the start of a step is all there
// is (no history), so a checkpoint of the particle fields resumes bit-identically.
// time.integrator predictor_corrector.
//
// An integrator is a type with advance(physics): one time step of the active particles,
// through the hooks of the step's physics (src/step_physics.h): evaluate() the derivatives of
// a state, timeStep() from them, kick() a velocity by dt (forces, then the wall model's
// friction), updateMaterial() after a stress update (the return map and the density rules),
// stressRate() the Jaumann rate, and finishStep() with what the step measured. What an
// integrator carries between steps it declares: per-particle fields (declareFields, added to
// the set when the solver is made; they travel with the particles and in checkpoints) and a
// run state (runState, restoreRunState: the checkpoint's integrator_state). This one carries
// nothing; integrators/leapfrog_kdk_springel2005.h carries both.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/solver/materials.h"
#include "scree/solver/step_fields.h"

namespace scree::solver {

class PredictorCorrector_Monaghan1989 {
 public:
  explicit PredictorCorrector_Monaghan1989(const RunParameters&) {}
  void declareFields(ParticleSet&) {}
  IntegratorState runState() const { return {}; }
  // Not known before the step (its time step comes from the state it starts from): the
  // solver bounds it through the time step instead (Solver::stableTimeStep).
  double nextStepTravel() const { return -1.0; }
  static constexpr bool knowsNextStepTravel() { return false; }
  void restoreRunState(const IntegratorState& state) const {
    if (!state.empty())
      throw std::invalid_argument("predictor_corrector: carries no run state, got '" +
                                  state.front().first + "'");
  }
  template <class Physics>
  void advance(Physics& p) const {
    const auto cur = p.current();
    const auto half = p.half();
    const auto& d = p.derivatives();
    const auto& active = p.active();
    const auto na = static_cast<std::int64_t>(active.size());

    p.evaluate(cur);
    const double dt = p.timeStep(cur);
    const double hdt = 0.5 * dt;

    // Predictor: the half-step state from the derivatives at t^n.
#pragma omp parallel for schedule(static)
    for (std::int64_t a = 0; a < na; ++a) {
      const std::uint32_t i = active[static_cast<std::size_t>(a)];
      if (p.asleep(i)) {  // a sleeper's state is frozen: its half-step state is its state
        half.x[i] = cur.x[i], half.y[i] = cur.y[i], half.z[i] = cur.z[i];
        half.vx[i] = half.vy[i] = half.vz[i] = 0.0;
        half.rho[i] = cur.rho[i];
        for (int c = 0; c < 6; ++c) half.s[c][i] = cur.s[c][i];
        continue;
      }
      half.rho[i] = cur.rho[i] + hdt * d.drho[i];
      if (p.isSand(i)) {
        half.x[i] = cur.x[i] + hdt * cur.vx[i];
        half.y[i] = cur.y[i] + hdt * cur.vy[i];
        half.z[i] = cur.z[i] + hdt * cur.vz[i];
        half.vx[i] = cur.vx[i], half.vy[i] = cur.vy[i], half.vz[i] = cur.vz[i];
        p.kick(i, hdt, half.vx[i], half.vy[i], half.vz[i]);
        const Sym6 rate = p.stressRate(i, cur);
        Sym6 dev;
        for (int c = 0; c < 6; ++c) dev[c] = cur.s[c][i] + hdt * rate[c];
        half.rho[i] = p.updateMaterial(half.rho[i], dev);
        for (int c = 0; c < 6; ++c) half.s[c][i] = dev[c];
      } else {  // walls do not move: their half-step positions are set at each sort
        half.vx[i] = half.vy[i] = half.vz[i] = 0.0;
        for (int c = 0; c < 6; ++c) half.s[c][i] = 0.0;
      }
    }

    p.evaluate(half);

    // Corrector: t^n -> t^n+1 with the half-step derivatives.
    double normal_force = 0, travel2 = 0;
#pragma omp parallel for schedule(static) reduction(+ : normal_force) reduction(max : travel2)
    for (std::int64_t a = 0; a < na; ++a) {
      const std::uint32_t i = active[static_cast<std::size_t>(a)];
      if (p.asleep(i)) continue;
      cur.rho[i] += dt * d.drho[i];
      if (!p.isSand(i)) continue;
      normal_force += p.mass(i) * p.normalPush(i);
      double vhx = cur.vx[i], vhy = cur.vy[i], vhz = cur.vz[i];
      p.kick(i, hdt, vhx, vhy, vhz);
      travel2 = std::max(travel2, dt * dt * (vhx * vhx + vhy * vhy + vhz * vhz));
      cur.x[i] += dt * vhx;
      cur.y[i] += dt * vhy;
      cur.z[i] += dt * vhz;
      p.kick(i, dt, cur.vx[i], cur.vy[i], cur.vz[i]);
      const Sym6 rate = p.stressRate(i, half);
      Sym6 dev;
      for (int c = 0; c < 6; ++c) dev[c] = cur.s[c][i] + dt * rate[c];
      cur.rho[i] = p.updateMaterial(cur.rho[i], dev);
      for (int c = 0; c < 6; ++c) cur.s[c][i] = dev[c];
    }
    p.finishStep(dt, std::sqrt(travel2), normal_force);
  }
};

}  // namespace scree::solver
