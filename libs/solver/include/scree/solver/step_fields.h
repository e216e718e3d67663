// SPDX-License-Identifier: Apache-2.0
#pragma once
// Every per-particle array the solver keeps besides the particle set's fields, declared here
// once with what it holds. resize() and bytesPerParticle() walk this one list (a wall model's
// own scratch is its own: walls/).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace scree::solver {

// Pointers to one copy of the evolving fields: the particle set's (the state at t^n) or the
// half step's (StepFields::half_*).
struct State {
  double *x, *y, *z, *vx, *vy, *vz, *rho;
  double* s[6];  // deviatoric stress, xx yy zz xy yz zx
};

// What one force evaluation gives each active particle. The integrator reads them before the
// next evaluation overwrites them.
struct Derivatives {
  // dv/dt of sand; a wall's holds the reaction of its pairs with sand (N/kg of the wall
  // particle's mass: the frames' wall_force is mass times it).
  std::vector<double> ax, ay, az;
  std::vector<double> drho;  // d rho/dt (walls too, with integrated density)
  // L_ab = dv_a/dx_b of sand, row-major (xx xy xz yx yy yz zx zy zz); the stress rate is the
  // Jaumann rate of it and the deviatoric stress (materials.h: jaumannRate).
  std::array<std::vector<double>, 9> velocity_gradient;
  // stress.diffusion on only: the diffusion term of the deviatoric stress's rate (Feng et al.
  // 2021; pair_pass.h), xx yy zz xy yz zx, added to the Jaumann rate (StepPhysics::stressRate).
  std::array<std::vector<double>, 6> stress_diffusion;
  // stress.gradient_correction on only: M = sum_j V_j (x_j - x_i) (x) grad_i W_ij of sand over
  // its sand pairs (symmetric: xx yy zz xy yz zx), whose inverse corrects velocity_gradient.
  std::array<std::vector<double>, 6> gradient_moment;
};

// Which optional scratch arrays a run needs (StepFields::forEachArray).
struct ScratchOptions {
  bool summation = false;            // density.model summation: wall_density
  bool artificial = false;           // artificial_stress.epsilon > 0: artificial_stress
  bool stress_diffusion = false;     // stress.diffusion > 0: deriv.stress_diffusion
  bool gradient_correction = false;  // stress.gradient_correction: deriv.gradient_moment
};

// What an integrator carries from one step to the next besides the particle fields, by name
// (checkpoints keep it: io's integrator_state); empty for one that carries nothing.
using IntegratorState = std::vector<std::pair<std::string, double>>;

struct StepFields {
  // The predictor's half-step state. Walls never move: their positions are copied here at
  // each sort, their velocities and stress are zero.
  std::vector<double> half_x, half_y, half_z, half_vx, half_vy, half_vz, half_rho;
  std::array<std::vector<double>, 6> half_s;
  // One set serves both passes of a step: the predictor has used the first pass's before the
  // second pass overwrites them.
  Derivatives deriv;
  // Per active particle, from prepareStress: the pressure (cut at the tension limit) and
  // 1/rho^2. A pair forms sigma/rho^2 = (s - p I)/rho^2 from these and the deviatoric stress.
  std::vector<double> pressure, inv_rho2;
  // artificial_stress: on only: per active particle, from prepareStress, its artificial
  // stress R (artificial_stress.h; xx yy zz xy yz zx), zero for walls and untensioned sand;
  // one particle's six together, as a pair reads them together.
  std::vector<std::array<double, 6>> artificial_stress;
  // Summed density only: per active wall, m W(0) plus the sum over the other walls (fixed
  // between sorts, so summed once per sort); the passes add the sand's share.
  std::vector<double> wall_density;
  std::vector<std::uint8_t> kind;  // ParticleKind, cached after each sort

  template <class F>
  void forEachArray(const ScratchOptions& o, F&& f) {
    for (auto* v : {&half_x, &half_y, &half_z, &half_vx, &half_vy, &half_vz, &half_rho}) f(*v);
    for (auto& v : half_s) f(v);
    for (auto* v : {&deriv.ax, &deriv.ay, &deriv.az, &deriv.drho}) f(*v);
    for (auto& v : deriv.velocity_gradient) f(v);
    if (o.stress_diffusion)
      for (auto& v : deriv.stress_diffusion) f(v);
    if (o.gradient_correction)
      for (auto& v : deriv.gradient_moment) f(v);
    f(pressure);
    f(inv_rho2);
    if (o.summation) f(wall_density);
    if (o.artificial) f(artificial_stress);
    f(kind);
  }
  void resize(std::size_t n, const ScratchOptions& o) {
    forEachArray(o, [n](auto& v) { v.resize(n); });
  }
  std::size_t bytesPerParticle(const ScratchOptions& o) {
    std::size_t bytes = 0;
    forEachArray(o, [&](auto& v) { bytes += sizeof(v[0]); });
    return bytes;
  }
};

}  // namespace scree::solver
