// SPDX-License-Identifier: Apache-2.0
#pragma once
// The physics of one step for a chosen kernel and wall model: what an integrator calls
// (integrators/predictor_corrector_monaghan1989.h documents the hooks). Included by
// solver.cpp only; Solver::step visits its kernel, wall model and integrator into it.
#include <cstdint>
#include <vector>

#include "density_passes.h"
#include "scree/solver/materials.h"
#include "scree/solver/solver.h"
#include "wall_clock.h"

namespace scree::solver {

template <class Kernel, class Wall>
class StepPhysics {
 public:
  StepPhysics(Solver& solver, const Kernel& kernel, Wall& wall)
      : s_(solver),
        kernel_(kernel),
        wall_(wall),
        mass_(solver.particles_.f64(field::kMass).data()) {}

  State current() { return s_.currentState(); }
  State half() { return s_.halfState(); }
  const Derivatives& derivatives() const { return s_.fields_.deriv; }
  const std::vector<std::uint32_t>& active() const { return s_.active_; }
  bool isSand(std::uint32_t i) const { return s_.fields_.kind[i] == kSand; }
  // A sleeping sand particle (time.sleep_speed): not stepped, its state frozen.
  bool asleep(std::uint32_t i) const { return !s_.sleeping_.empty() && s_.sleeping_[i] != 0; }
  // Every particle's fields, for an integrator's own (declareFields).
  ParticleSet& particles() { return s_.particles_; }
  // density.model summation: evaluate() sums the density of the state it is given.
  bool summedDensity() const { return s_.summation_; }
  double mass(std::uint32_t i) const { return mass_[i]; }

  // The derivatives of state st: summed density (density.model summation), the stress each
  // pair needs, the pair pass (pair_pass.h) and gravity.
  void evaluate(const State& st) {
    const double t0 = wallSeconds();
    s_.refreshMirrorImages(st);
    if (s_.summation_) {
      s_.sumDensity(kernel_, st);
      s_.refreshMirrorImages(st);  // an image's density is its particle's, not its own sum
    }
    const double t1 = wallSeconds();
    s_.prepareStress(st);
    const double t2 = wallSeconds();
    pairPass(st);
    s_.phases_.stress += t2 - t1;
    s_.phases_.forces += wallSeconds() - t2 + (t1 - t0);
    ++s_.phases_.evaluations;
  }
  // The stable step from the derivatives of state st (throws GuardError on a collapse).
  double timeStep(const State& st) {
    const double dt = s_.stableTimeStep(st, s_.fields_.deriv);
    if (dt < s_.params_.min_time_step)
      throw GuardError(GuardKind::kTimeStepCollapse, s_.step_, s_.time_, -1, {0, 0, 0},
                       "stable time step " + std::to_string(dt) + " s is below the floor " +
                           std::to_string(s_.params_.min_time_step) +
                           " s (guards.min_time_step): look for particles being squeezed or "
                           "accelerated violently in the last frame");
    return dt;
  }
  // v += dt a of sand particle i, then the wall model's friction over dt.
  void kick(std::uint32_t i, double dt, double& vx, double& vy, double& vz) const {
    const Derivatives& d = s_.fields_.deriv;
    vx += dt * d.ax[i];
    vy += dt * d.ay[i];
    vz += dt * d.az[i];
    wall_.kick(i, dt, vx, vy, vz);
  }
  double normalPush(std::uint32_t i) const { return wall_.normalPush(i); }
  // The return map on a stress update; returns the density after it (Solver::applyReturnMap).
  double updateMaterial(double rho, Sym6& dev) const { return s_.applyReturnMap(rho, dev); }
  // dS/dt of sand particle i from the last evaluation, which was of state st: the Jaumann
  // rate, plus the stress diffusion where it is on.
  Sym6 stressRate(std::uint32_t i, const State& st) const {
    const auto& L = s_.fields_.deriv.velocity_gradient;
    const double Li[9] = {L[0][i], L[1][i], L[2][i], L[3][i], L[4][i],
                          L[5][i], L[6][i], L[7][i], L[8][i]};
    const Sym6 dev{st.s[0][i], st.s[1][i], st.s[2][i], st.s[3][i], st.s[4][i], st.s[5][i]};
    Sym6 rate = jaumannRate(s_.shear_modulus_, Li, dev);
    if (s_.params_.stress_diffusion > 0)
      for (int c = 0; c < 6; ++c) rate[c] += s_.fields_.deriv.stress_diffusion[c][i];
    return rate;
  }
  // After the step's last velocity update: its dt (t^n -> t^n+1), the largest distance a
  // particle moved, and the walls' normal load (StepStats::wall_normal_force).
  void finishStep(double dt, double travel, double wall_normal_force) {
    s_.stats_.dt = dt;
    s_.stats_.wall_normal_force = wall_normal_force;
    s_.drift_ += travel;
    s_.time_ += dt;
    ++s_.step_;
    s_.derivatives_current_ = true;
  }

 private:
  void pairPass(const State& st);  // pair_pass.h

  Solver& s_;
  const Kernel& kernel_;
  Wall& wall_;
  const double* mass_;
};

}  // namespace scree::solver

#include "pair_pass.h"
