// SPDX-License-Identifier: Apache-2.0
#pragma once
// Kick-drift-kick leapfrog with one force evaluation a step (time.integrator leapfrog): the
// leapfrog of SPH (Monaghan 2005, Rep. Prog. Phys. 68, 1703, on time stepping; Bui et al. 2008
// integrate soil with it), in the form of GADGET-2 (Springel 2005, MNRAS 364, 1105, on time
// integration): the kicked quantities q = (v, rho, S) advance by their rates r = (a, drho/dt,
// dS/dt, the Jaumann rate), the positions drift with the half-step velocity, and the one
// evaluation of a step takes its velocity, density and stress from a prediction:
//   q^n+1/2 = q^n + dt^n/2 r^n                    kick (then the wall friction, the return map)
//   x^n+1   = x^n + dt^n v^n+1/2                  drift
//   q~^n+1  = 2 q^n+1/2 - q^n  (= q^n + dt^n r^n)  prediction (then the return map)
//   r^n+1   = the rates at (x^n+1, q~^n+1)        the step's one evaluation
//   q^n+1   = q^n+1/2 + dt^n/2 r^n+1              kick
// Second order, exact for a constant acceleration (free fall). dt^n+1 comes from the state at
// t^n+1 and r^n+1, and the opening kick to q^n+3/2 is done at the end of the step that
// evaluated r^n+1 (the wall model's friction reads that evaluation's scratch, which the next
// step's sort would reorder). So between steps the particle fields hold x, v, rho and S at the
// whole step t^n+1 (frames see no half steps), and the integrator carries q^n+3/2 in the
// particle fields below (sorted with the particles, in checkpoints, not in frames) and dt^n+1
// in its run state (the checkpoint's integrator_state). A run's first step has nothing carried:
// it evaluates r^0 first (two evaluations). With summed density, rho is a function of the
// positions: rho^n+1 is the sum at x^n+1, and the kicked rho only sets the pressure of the
// return map at the half step. A wall's density is kicked like the sand's; a wall leaves the
// step's particles only with no sand within its support at the last evaluation, where its
// rate is zero, so its carried density equals its density (exactly) when it comes back.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/solver/materials.h"
#include "scree/solver/step_fields.h"

namespace scree::solver {

class LeapfrogKdk_Springel2005 {
 public:
  // The carried half-step state q^n+1/2 of every particle (walls: density only).
  static constexpr std::string_view kHalfVelocity = "leapfrog_half_velocity";
  static constexpr std::string_view kHalfDensity = "leapfrog_half_density";
  static constexpr std::string_view kHalfStress = "leapfrog_half_deviatoric_stress";
  static constexpr const char* kTimeStepName = "leapfrog_time_step";

  explicit LeapfrogKdk_Springel2005(const RunParameters&) {}

  // Adds the carried fields where the set lacks them (a scene; a checkpoint brings them back).
  void declareFields(ParticleSet& set) {
    carried_in_set_ = true;
    const auto add = [&](std::string_view name, int components, const char* unit) {
      if (set.hasField(name)) return;
      carried_in_set_ = false;
      set.addField({std::string(name), FieldType::Float64, components, unit, false, true});
    };
    add(kHalfVelocity, 3, "m/s");
    add(kHalfDensity, 1, "kg/m^3");
    add(kHalfStress, 6, "Pa");
  }
  // How far any particle moves in the next step (dt^n+1 |v^n+3/2|, both known since the
  // opening kick), or a negative number before the first step: the solver rebuilds the lists
  // on it (Solver::step), so the time step needs no bound on the travel for their sake.
  double nextStepTravel() const { return next_dt_ > 0 && next_travel_ >= 0 ? next_travel_ : -1.0; }
  static constexpr bool knowsNextStepTravel() { return true; }
  // dt^n+1 once a step has run (or was restored); empty before the first step.
  IntegratorState runState() const {
    if (!(next_dt_ > 0)) return {};
    return {{kTimeStepName, next_dt_}};
  }
  void restoreRunState(const IntegratorState& state) {
    next_dt_ = 0;
    for (const auto& [name, value] : state) {
      if (name != kTimeStepName || !(value > 0) || !std::isfinite(value))
        throw std::invalid_argument("leapfrog: run state '" + name +
                                    "' = " + std::to_string(value) + " is not this integrator's");
      next_dt_ = value;
    }
    if (next_dt_ > 0 && !carried_in_set_)
      throw std::invalid_argument(
          "leapfrog: a run state without the half-step fields it goes with (" +
          std::string(kHalfVelocity) + ", ...)");
  }

  template <class Physics>
  void advance(Physics& p) {
    const State cur = p.current();
    const State half = p.half();  // the evaluated state: x^n+1 and the prediction q~^n+1
    const Carried c(p.particles());
    const auto& d = p.derivatives();
    const auto& active = p.active();
    const auto na = static_cast<std::int64_t>(active.size());

    if (!(next_dt_ > 0)) {  // the first step: r^0 and the kick to q^1/2 of every particle
      const std::size_t n = p.particles().size();
      for (std::size_t i = 0; i < n; ++i) c.copyFrom(cur, i);
      p.evaluate(cur);
      next_dt_ = p.timeStep(cur);
      next_travel_ = next_dt_ * openingKick(p, cur, c);
    }
    const double dt = next_dt_, hdt = 0.5 * dt;

    // Drift to x^n+1 and predict q~^n+1.
    double travel2 = 0;
#pragma omp parallel for schedule(static) reduction(max : travel2)
    for (std::int64_t a = 0; a < na; ++a) {
      const std::uint32_t i = active[static_cast<std::size_t>(a)];
      if (p.asleep(i)) {  // a sleeper's state is frozen: its predicted state is its state
        half.x[i] = cur.x[i], half.y[i] = cur.y[i], half.z[i] = cur.z[i];
        half.vx[i] = half.vy[i] = half.vz[i] = 0.0;
        half.rho[i] = cur.rho[i];
        for (int k = 0; k < 6; ++k) half.s[k][i] = cur.s[k][i];
        continue;
      }
      half.rho[i] = 2.0 * c.rho[i] - cur.rho[i];
      if (p.isSand(i)) {
        const double vx = c.vx[i], vy = c.vy[i], vz = c.vz[i];
        travel2 = std::max(travel2, dt * dt * (vx * vx + vy * vy + vz * vz));
        cur.x[i] += dt * vx;
        cur.y[i] += dt * vy;
        cur.z[i] += dt * vz;
        half.x[i] = cur.x[i], half.y[i] = cur.y[i], half.z[i] = cur.z[i];
        half.vx[i] = 2.0 * vx - cur.vx[i];
        half.vy[i] = 2.0 * vy - cur.vy[i];
        half.vz[i] = 2.0 * vz - cur.vz[i];
        Sym6 dev;
        for (int k = 0; k < 6; ++k) dev[k] = 2.0 * c.s[k][i] - cur.s[k][i];
        half.rho[i] = p.updateMaterial(half.rho[i], dev);
        for (int k = 0; k < 6; ++k) half.s[k][i] = dev[k];
      } else {  // walls do not move: their half-step positions are set at each sort
        half.vx[i] = half.vy[i] = half.vz[i] = 0.0;
        for (int k = 0; k < 6; ++k) half.s[k][i] = 0.0;
      }
    }

    p.evaluate(half);

    // Kick q^n+1/2 -> q^n+1 with r^n+1.
    const bool summed = p.summedDensity();
    double normal_force = 0;
#pragma omp parallel for schedule(static) reduction(+ : normal_force)
    for (std::int64_t a = 0; a < na; ++a) {
      const std::uint32_t i = active[static_cast<std::size_t>(a)];
      if (p.asleep(i)) continue;
      const double rho = summed ? half.rho[i] : c.rho[i] + hdt * d.drho[i];
      if (!p.isSand(i)) {
        cur.rho[i] = rho;
        continue;
      }
      normal_force += p.mass(i) * p.normalPush(i);
      double vx = c.vx[i], vy = c.vy[i], vz = c.vz[i];
      p.kick(i, hdt, vx, vy, vz);
      cur.vx[i] = vx, cur.vy[i] = vy, cur.vz[i] = vz;
      const Sym6 rate = p.stressRate(i, half);
      Sym6 dev;
      for (int k = 0; k < 6; ++k) dev[k] = c.s[k][i] + hdt * rate[k];
      cur.rho[i] = p.updateMaterial(rho, dev);
      for (int k = 0; k < 6; ++k) cur.s[k][i] = dev[k];
    }
    p.finishStep(dt, std::sqrt(travel2), normal_force);

    // dt^n+1 and the next step's opening kick, while this evaluation's scratch is current.
    next_dt_ = p.timeStep(cur);
    next_travel_ = next_dt_ * openingKick(p, half, c);
  }

 private:
  // Pointers to the carried fields.
  struct Carried {
    explicit Carried(ParticleSet& set)
        : vx(set.f64(kHalfVelocity, 0).data()),
          vy(set.f64(kHalfVelocity, 1).data()),
          vz(set.f64(kHalfVelocity, 2).data()),
          rho(set.f64(kHalfDensity).data()) {
      for (int k = 0; k < 6; ++k) s[k] = set.f64(kHalfStress, k).data();
    }
    void copyFrom(const State& st, std::size_t i) const {
      vx[i] = st.vx[i], vy[i] = st.vy[i], vz[i] = st.vz[i], rho[i] = st.rho[i];
      for (int k = 0; k < 6; ++k) s[k][i] = st.s[k][i];
    }
    double *vx, *vy, *vz, *rho;
    double* s[6];
  };

  // q^n+1/2 = q^n + dt^n/2 r^n into the carried fields (dt^n = next_dt_), r^n being the last
  // evaluation's, which was of state `evaluated`. Returns the largest |v^n+1/2| of the sand.
  template <class Physics>
  double openingKick(Physics& p, const State& evaluated, const Carried& c) const {
    const State cur = p.current();
    const auto& d = p.derivatives();
    const auto& active = p.active();
    const auto na = static_cast<std::int64_t>(active.size());
    const double hdt = 0.5 * next_dt_;
    double speed2 = 0;
#pragma omp parallel for schedule(static) reduction(max : speed2)
    for (std::int64_t a = 0; a < na; ++a) {
      const std::uint32_t i = active[static_cast<std::size_t>(a)];
      if (p.asleep(i)) continue;  // its carried state: at rest (solver_sleep.cpp)
      const double rho = cur.rho[i] + hdt * d.drho[i];
      if (!p.isSand(i)) {
        c.rho[i] = rho;
        continue;
      }
      double vx = cur.vx[i], vy = cur.vy[i], vz = cur.vz[i];
      p.kick(i, hdt, vx, vy, vz);
      c.vx[i] = vx, c.vy[i] = vy, c.vz[i] = vz;
      speed2 = std::max(speed2, vx * vx + vy * vy + vz * vz);
      const Sym6 rate = p.stressRate(i, evaluated);
      Sym6 dev;
      for (int k = 0; k < 6; ++k) dev[k] = cur.s[k][i] + hdt * rate[k];
      c.rho[i] = p.updateMaterial(rho, dev);
      for (int k = 0; k < 6; ++k) c.s[k][i] = dev[k];
    }
    return std::sqrt(speed2);
  }

  double next_dt_ = 0;           // dt^n+1 for the next step; 0 before the first
  double next_travel_ = -1;      // dt^n+1 |v^n+3/2|, the largest (negative: not known)
  bool carried_in_set_ = false;  // the particle set came with the carried fields
};

}  // namespace scree::solver
