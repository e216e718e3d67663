// SPDX-License-Identifier: Apache-2.0
#pragma once
// The force pass: continuity, momentum and the velocity gradient over every pair, written once
// for all kernels and wall models (included by step_physics.h).
#include <array>
#include <cmath>
#include <cstdint>

#include "scree/solver/pair_physics.h"
#include "step_physics.h"

namespace scree::solver {

// SPEC section 3 (Bui et al. 2008 eqs. 19-21 with the dynamic boundary of Crespo et al. 2007).
// Pairs are owned by their sand particle (sand-sand: the lower index) over the half lists
// (NeighbourList: owners, chunks and colours), evaluated once and added to both particles:
// continuity m v_ij . g to both, the momentum term m (A_i + A_j - Pi I) . g with opposite signs
// (the pair force is antisymmetric in i and j) and the velocity gradient -V (v_ij (x) g) with
// the other's volume. A wall takes only the continuity term, as it never moves, and the
// reaction of the momentum term in its ax (the frames' wall_force); what the sand feels of a
// wall beyond its pressure is the wall model's (walls/wall_pair.h lists the hooks).
template <class Kernel, class Wall>
void StepPhysics<Kernel, Wall>::pairPass(const State& s) {
  Solver& v = s_;
  Derivatives& d = v.fields_.deriv;
  const auto& active = v.active_;
  const auto& kind = v.fields_.kind;
  const bool summation = v.summation_;
  const auto na = static_cast<std::int64_t>(active.size());
  const double* mass = mass_;
  const double r2max = v.support_ * v.support_;
  const RunParameters& params = v.params_;
  const ArtificialViscosity viscosity{params.viscosity_alpha, params.viscosity_beta,
                                      params.viscosity_epsilon, v.h_, params.bulkWaveSpeed()};
  const double gx0 = params.gravity[0], gy0 = params.gravity[1], gz0 = params.gravity[2];
  const double* const pressure = v.fields_.pressure.data();
  const double* const inv_rho2 = v.fields_.inv_rho2.data();
  double* const L[9] = {
      d.velocity_gradient[0].data(), d.velocity_gradient[1].data(), d.velocity_gradient[2].data(),
      d.velocity_gradient[3].data(), d.velocity_gradient[4].data(), d.velocity_gradient[5].data(),
      d.velocity_gradient[6].data(), d.velocity_gradient[7].data(), d.velocity_gradient[8].data()};
  double *ax = d.ax.data(), *ay = d.ay.data(), *az = d.az.data(), *drho = d.drho.data();
  Wall& wall = wall_;
  // Density diffusion (Molteni & Colagrossi 2009), integrated density only: its coefficient
  // delta h c, c the bulk wave speed.
  const double diffusion = summation ? 0.0
                                     : params.density_diffusion * v.h_ *
                                           std::sqrt(params.bulk_modulus / params.material.density);
  // Artificial stress (Gray, Monaghan & Swift 2001; artificial_stress.h), sand pairs only:
  // walls carry no tension, and what the sand feels of a wall is the wall model's. Skipped
  // when no sand particle is in tension (the term would be zero).
  const bool artificial = v.artificial_epsilon_ > 0 && v.artificial_tensile_ > 0;
  // Stress diffusion (Feng et al. 2021; RunParameters::stress_diffusion), sand pairs: the
  // density diffusion's form on each deviatoric component, coefficient delta h c.
  const double stress_diffusion =
      params.stress_diffusion * v.h_ * std::sqrt(params.bulk_modulus / params.material.density);
  double* dS[6] = {};
  if (stress_diffusion > 0)
    for (int c = 0; c < 6; ++c) dS[c] = d.stress_diffusion[static_cast<std::size_t>(c)].data();
  // Kernel gradient correction (RunParameters::gradient_correction): M over sand pairs.
  const bool correct = params.gradient_correction;
  double* M[6] = {};
  if (correct)
    for (int c = 0; c < 6; ++c) M[c] = d.gradient_moment[static_cast<std::size_t>(c)].data();
  const double artificial_n = v.artificial_exponent_, inv_w_dp = v.artificial_inv_w_dp_;
  const std::array<double, 6>* const R = v.fields_.artificial_stress.data();
  wall.beginPass(v.particles_);
  std::uint64_t pairs = 0;
#pragma omp parallel reduction(+ : pairs)
  {
#pragma omp for schedule(static)
    for (std::int64_t a = 0; a < na; ++a) {
      const std::uint32_t i = active[static_cast<std::size_t>(a)];
      ax[i] = ay[i] = az[i] = drho[i] = 0.0;
      for (double* c : L) c[i] = 0.0;
      if (stress_diffusion > 0)
        for (double* c : dS) c[i] = 0.0;
      if (correct)
        for (double* c : M) c[i] = 0.0;
    }
    v.neighbours_.forEachOwnerColoured([&](std::uint32_t a) {
      const std::uint32_t i = active[a];
      if (kind[i] != kSand) return;  // walls own no pair
      // A local copy: the stores to the sums may alias the caller's kernel object, so reading
      // its constants through the reference reloaded them at every pair (perf).
      const Kernel kernel = kernel_;
      const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
      const double vxi = s.vx[i], vyi = s.vy[i], vzi = s.vz[i];
      const double rhoi = s.rho[i], mi = mass[i], volume_i = mi / rhoi;
      PairSums sum;
      double sum_dS[6] = {0, 0, 0, 0, 0, 0};
      double sum_M[6] = {0, 0, 0, 0, 0, 0};
      std::uint64_t count = 0;
      // sigma_i/rho_i^2 = (s - p I)/rho^2 (Bui et al. 2008 eq. 20), xx yy zz xy yz zx.
      const double si[6] = {s.s[0][i], s.s[1][i], s.s[2][i], s.s[3][i], s.s[4][i], s.s[5][i]};
      const double Ai[6] = {(si[0] - pressure[i]) * inv_rho2[i],
                            (si[1] - pressure[i]) * inv_rho2[i],
                            (si[2] - pressure[i]) * inv_rho2[i],
                            si[3] * inv_rho2[i],
                            si[4] * inv_rho2[i],
                            si[5] * inv_rho2[i]};
      std::array<double, 6> Ri{0, 0, 0, 0, 0, 0};
      if (artificial) Ri = R[i];
      const double trace_Ri = Ri[0] + Ri[1] + Ri[2];
      const WallOwner owner{i, si, inv_rho2[i]};
      typename Wall::Owner with_walls = wall.beginOwner(owner);
      for (const std::uint32_t j : v.neighbours_.of(i)) {
        const double dx = xi - s.x[j], dy = yi - s.y[j], dz = zi - s.z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= r2max) continue;
        const double r = std::sqrt(r2);
        const double F = kernel.gradFactor(r);
        const double gx = F * dx, gy = F * dy, gz = F * dz;
        const double dvx = vxi - s.vx[j], dvy = vyi - s.vy[j], dvz = vzi - s.vz[j];
        const double mj = mass[j], rhoj = s.rho[j];
        const double vdotg = continuityTerm(dvx, dvy, dvz, gx, gy, gz);
        sum.continuity(mj, vdotg);
        const double pi = viscosity(dvx * dx + dvy * dy + dvz * dz, r2, rhoi, rhoj);
        if (kind[j] == kSand) {
          double Aij[6] = {Ai[0] + (s.s[0][j] - pressure[j]) * inv_rho2[j],
                           Ai[1] + (s.s[1][j] - pressure[j]) * inv_rho2[j],
                           Ai[2] + (s.s[2][j] - pressure[j]) * inv_rho2[j],
                           Ai[3] + s.s[3][j] * inv_rho2[j],
                           Ai[4] + s.s[4][j] * inv_rho2[j],
                           Ai[5] + s.s[5][j] * inv_rho2[j]};
          // + (R_i + R_j) f^n, f = W(r)/W(dp): symmetric in i and j, so the pair force stays
          // antisymmetric. R is negative semi-definite: a zero trace means R_i = R_j = 0.
          if (artificial && trace_Ri + R[j][0] + R[j][1] + R[j][2] < 0) {
            const double fn = std::pow(kernel.value(r) * inv_w_dp, artificial_n);
            for (int c = 0; c < 6; ++c) Aij[c] += fn * (Ri[c] + R[j][c]);
          }
          count += 2;
          drho[j] += mi * vdotg;
          if (diffusion > 0) {
            // 2 (rho_j - rho_i) x_ji . grad_i W / r^2 = -2 F (rho_j - rho_i)
            const double flux = -2.0 * F * (rhoj - rhoi) * diffusion;
            sum.drho += flux * mj / rhoj;
            drho[j] -= flux * volume_i;
          }
          if (stress_diffusion > 0) {
            // 2 (S_j - S_i) x_ji . grad_i W / r^2 = -2 F (S_j - S_i), per component
            const double weight = -2.0 * F * stress_diffusion;
            for (int c = 0; c < 6; ++c) {
              const double flux = weight * (s.s[c][j] - si[c]);
              sum_dS[c] += flux * mj / rhoj;
              dS[c][j] -= flux * volume_i;
            }
          }
          const PairForce f(Aij, pi, gx, gy, gz);  // once, for both particles
          sum.momentum(mj, f);
          ax[j] -= mi * f.x, ay[j] -= mi * f.y, az[j] -= mi * f.z;
          sum.velocityGradient(mj * rhoj * inv_rho2[j], dvx, dvy, dvz, gx, gy, gz);
          if (correct) {
            // (x_j - x_i) (x) grad_i W = -F dx (x) dx, the same for j with (x_i - x_j) and
            // grad_j W = -grad_i W; each weighted by the other's volume.
            const double w = -F;
            const double dd[6] = {dx * dx, dy * dy, dz * dz, dx * dy, dy * dz, dz * dx};
            const double vj = w * mj * rhoj * inv_rho2[j], vi = w * volume_i;
            for (int c = 0; c < 6; ++c) {
              sum_M[c] += vj * dd[c];
              M[c][j] += vi * dd[c];
            }
          }
          addVelocityGradient([&](int c) -> double& { return L[c][j]; }, volume_i, dvx, dvy, dvz,
                              gx, gy, gz);
          continue;
        }
        // A wall: with integrated density it takes the continuity term (Crespo et al. 2007);
        // with summation density its density is summed, and nothing else of it changes.
        count += summation ? 1 : 2;
        if (!summation) drho[j] += mi * vdotg;
        // A wall's own sigma/rho^2 is its pressure's alone: -p/rho^2 I.
        const double Aw = -pressure[j] * inv_rho2[j];
        double Aij[6] = {Ai[0] + Aw, Ai[1] + Aw, Ai[2] + Aw, Ai[3], Ai[4], Ai[5]};
        const WallPair pair{j, mj, mj * rhoj * inv_rho2[j], r, dvx, dvy, dvz, gx, gy, gz};
        wall.wallStress(with_walls, sum, Aij, pair);
        if constexpr (Wall::kWallsInVelocityGradient)
          if (correct) {
            const double vj = -F * pair.volume_j;
            const double dd[6] = {dx * dx, dy * dy, dz * dz, dx * dy, dy * dz, dz * dx};
            for (int c = 0; c < 6; ++c) sum_M[c] += vj * dd[c];
          }
        // The pair's momentum term on i from wall j; its reaction, -m_i m_j f, is the force on
        // j (kept in the wall's ax, which nothing else uses: walls do not move), unless the
        // wall model changes what the sand feels (it writes the reactions itself).
        const PairForce f(Aij, pi, gx, gy, gz);
        if constexpr (Wall::kPairReactions) ax[j] -= mi * f.x, ay[j] -= mi * f.y, az[j] -= mi * f.z;
        wall.wallForce(with_walls, sum, f, pair, kernel);
      }
      wall.endOwner(with_walls, sum, owner);
      ax[i] += sum.ax, ay[i] += sum.ay, az[i] += sum.az, drho[i] += sum.drho;
      for (int c = 0; c < 9; ++c) L[c][i] += sum.L[c];
      if (stress_diffusion > 0)
        for (int c = 0; c < 6; ++c) dS[c][i] += sum_dS[c];
      if (correct)
        for (int c = 0; c < 6; ++c) M[c][i] += sum_M[c];
      pairs += count;
    });
    // Every pair is in: gravity.
#pragma omp for schedule(static)
    for (std::int64_t a = 0; a < na; ++a) {
      const std::uint32_t i = active[static_cast<std::size_t>(a)];
      if (kind[i] != kSand) continue;  // a wall's rates stay zero; its drho is summed
      if (correct)
        correctGradient([&](int c) -> double& { return L[c][i]; }, [&](int c) { return M[c][i]; });
      ax[i] += gx0;
      ay[i] += gy0;
      az[i] += gz0;
    }
  }
  v.stats_.pairs = pairs;
  wall.afterPass(v.wallPassContext(s), kernel_);
}

}  // namespace scree::solver
