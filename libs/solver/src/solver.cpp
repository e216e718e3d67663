// SPDX-License-Identifier: Apache-2.0
#include "scree/solver/solver.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "neighbour_list_impl.h"
#include "scree/core/error.h"
#include "scree/solver/guards.h"
#include "scree/solver/kernels.h"
#include "scree/solver/pair_physics.h"

namespace scree::solver {
namespace {

// No particle moves by more than kStepTravel * support / 2 in one step (a time step bound in
// stableTimeStep): the wall-crossing check relies on it (solver_guards.cpp).
constexpr double kStepTravel = 0.025;
// Verlet lists: the neighbour lists hold every pair within support * (1 + kListSkin), and the
// cells have that side. They stay valid while no pair has closed by more than the skin, that
// is while twice the largest displacement since the lists were built, plus one more step's
// travel, stays within kListSkin * support; then the particles are sorted and the lists
// rebuilt. A larger skin rebuilds less often but lists more pairs that the passes reject
// (docs/performance.md has the measured trade-off).
constexpr double kListSkin = 0.1;

double now() {
  using C = std::chrono::steady_clock;
  return std::chrono::duration<double>(C::now().time_since_epoch()).count();
}

}  // namespace

Solver::Solver(const RunParameters& params, ParticleSet& particles)
    : params_(params), particles_(particles), yield_(makeYieldSurface(params.material)) {
  if (!(params_.bulk_modulus > 0)) throw Error("solver: bulk modulus not resolved (K = 0)");
  if (params_.kernel != "cubic_spline" && params_.kernel != "wendland_c2")
    throw Error("unknown kernel '" + params_.kernel +
                "'; valid names are: cubic_spline, wendland_c2");
  h_ = params_.smoothingLength();
  support_ = params_.kernelSupportRadius();
  cell_size_ = support_ * (1.0 + kListSkin);
  sound_speed_ = params_.soundSpeed();
  shear_modulus_ = params_.material.shearModulus();
  time_ = params_.start_time;
  if (params_.density_model != "summation" && params_.density_model != "continuity")
    throw Error("unknown density model '" + params_.density_model +
                "'; valid names are: summation, continuity");
  summation_ = params_.density_model == "summation";
  coulomb_ = params_.boundary_model == "coulomb";
  wall_friction_ = std::tan(params_.wall_friction_angle);
  resizeScratch();
}

void Solver::resizeScratch() {
  const std::size_t n = particles_.size();
  for (auto* v : {&hx_, &hy_, &hz_, &hvx_, &hvy_, &hvz_, &hrho_}) v->resize(n);
  for (auto& v : hs_) v.resize(n);
  for (auto* v : {&deriv_.ax, &deriv_.ay, &deriv_.az, &deriv_.drho}) v->resize(n);
  for (auto& v : deriv_.ds) v.resize(n);
  if (coulomb_)
    for (auto* v : {&deriv_.push, &deriv_.nx, &deriv_.ny, &deriv_.nz}) v->resize(n);
  for (auto& v : stress_over_rho2_) v.resize(n);
  kind_.resize(n);
}

std::size_t Solver::bytesPerParticle() const {
  std::size_t fields = 0;
  for (const auto& f : particles_.fields())
    fields += static_cast<std::size_t>(f.components) * (f.type == FieldType::Float64 ? 8 : 4);
  const std::size_t scratch =
      (7 + 6) * 8 + (coulomb_ ? 14 : 10) * 8 + 6 * 8 + 4 /*kind*/ + 4 /*order*/;
  const std::size_t permute_buffer = 8;
  const std::size_t n = std::max<std::size_t>(particles_.size(), 1);
  return fields + scratch + permute_buffer + grid_.bytesPerParticle() + neighbours_.bytes() / n;
}

Solver::State Solver::currentState() {
  auto p = [&](std::string_view f, int c) { return particles_.f64(f, c).data(); };
  State s{p(field::kPosition, 0), p(field::kPosition, 1),
          p(field::kPosition, 2), p(field::kVelocity, 0),
          p(field::kVelocity, 1), p(field::kVelocity, 2),
          p(field::kDensity, 0),  {}};
  for (int c = 0; c < 6; ++c) s.s[c] = p(field::kDeviatoricStress, c);
  return s;
}

Solver::State Solver::halfState() {
  State s{hx_.data(),  hy_.data(),  hz_.data(),   hvx_.data(),
          hvy_.data(), hvz_.data(), hrho_.data(), {}};
  for (int c = 0; c < 6; ++c) s.s[c] = hs_[c].data();
  return s;
}

void Solver::sortParticles() {
  grid_.build(particles_.f64(field::kPosition, 0), particles_.f64(field::kPosition, 1),
              particles_.f64(field::kPosition, 2), cell_size_);
  particles_.permute(grid_.sortedOrder());
  auto k = particles_.i32(field::kKind);
  std::copy(k.begin(), k.end(), kind_.begin());
  // Wall particles with no sand within a cell take no part in the step: nothing reads them.
  grid_.markCellsNear([&](std::uint32_t j) { return kind_[j] == kSand; }, cells_near_sand_);
  // Sand always; walls only where sand may reach them: the step's particles, and the ones
  // given neighbour lists.
  const auto near_sand = [&](std::uint32_t p) {
    return kind_[p] == kSand || cells_near_sand_[grid_.cellOf(p)] != 0;
  };
  active_.clear();
  for (std::uint32_t i = 0; i < kind_.size(); ++i)
    if (near_sand(i)) active_.push_back(i);
  // Walls never move, so a wall's half-step position is its position, set here once per sort
  // for every wall (a summed density of an active wall reads walls beyond the active cells);
  // the predictor writes the sand's.
  {
    const auto x = particles_.f64(field::kPosition, 0), y = particles_.f64(field::kPosition, 1),
               z = particles_.f64(field::kPosition, 2);
    std::copy(x.begin(), x.end(), hx_.begin());
    std::copy(y.begin(), y.end(), hy_.begin());
    std::copy(z.begin(), z.end(), hz_.begin());
  }
  check_all_ = true;
  ++phases_.sorts;
  drift_ = 0;
  // Walls near sand have lists (their density sums read sand). With integrated density a
  // wall's list holds sand only: the continuity sum is all a wall computes, and it reads sand
  // (walls do not move relative to each other).
  neighbours_.build(grid_, particles_.f64(field::kPosition, 0).data(),
                    particles_.f64(field::kPosition, 1).data(),
                    particles_.f64(field::kPosition, 2).data(), cell_size_, near_sand,
                    [&](std::uint32_t listed, std::uint32_t j) {
                      return summation_ || kind_[listed] == kSand || kind_[j] == kSand;
                    });
  lists_current_ = true;
}

// sigma/rho^2 of each particle with sigma = -P I + S (sand, S already on the yield surface)
// or -max(P, 0) I (walls: dynamic boundary particles carry pressure only and never pull).
void Solver::prepareStress(const State& s) {
  const double rho0 = params_.material.density;
  const double K = params_.bulk_modulus;
  const auto na = static_cast<std::int64_t>(active_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t i = active_[static_cast<std::size_t>(a)];
    const double rho = s.rho[i];
    const double inv = 1.0 / (rho * rho);
    double p = K * (rho / rho0 - 1.0);
    if (kind_[i] == kSand) {
      Sym6 dev{s.s[0][i], s.s[1][i], s.s[2][i], s.s[3][i], s.s[4][i], s.s[5][i]};
      p = std::max(p, yield_.tensionCutoffPressure());
      stress_over_rho2_[0][i] = (dev[0] - p) * inv;
      stress_over_rho2_[1][i] = (dev[1] - p) * inv;
      stress_over_rho2_[2][i] = (dev[2] - p) * inv;
      stress_over_rho2_[3][i] = dev[3] * inv;
      stress_over_rho2_[4][i] = dev[4] * inv;
      stress_over_rho2_[5][i] = dev[5] * inv;
    } else {
      p = std::max(p, 0.0);
      stress_over_rho2_[0][i] = stress_over_rho2_[1][i] = stress_over_rho2_[2][i] = -p * inv;
      stress_over_rho2_[3][i] = stress_over_rho2_[4][i] = stress_over_rho2_[5][i] = 0.0;
    }
  }
}

// Summation density (Monaghan 1992 eq. 2.7): rho_i = sum_j m_j W_ij, the particle itself
// included. Over sand and walls alike, so a wall holds its sand up by the packing alone.
// At a free surface the sum falls short of rho0; the pressure there is cut to the cone's apex
// (zero for cohesionless sand), which is the free-surface condition such a soil needs.
template <class Kernel>
void Solver::sumDensity(const Kernel& kernel, const State& s) {
  const auto na = static_cast<std::int64_t>(active_.size());
  const double* mass = particles_.f64(field::kMass).data();
  const double r2max = support_ * support_;
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t i = active_[static_cast<std::size_t>(a)];
    const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
    double rho = 0;
    forEachNeighbour(static_cast<std::uint32_t>(i), [&](std::uint32_t j) {
      const double dx = xi - s.x[j], dy = yi - s.y[j], dz = zi - s.z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < r2max) rho += mass[j] * kernel.value(std::sqrt(r2));
    });
    s.rho[i] = rho;
  }
}

template <class Kernel>
void Solver::evaluate(const Kernel& kernel, const State& s, Derivatives& d) {
  if (summation_) sumDensity(kernel, s);
  prepareStress(s);
  const auto na = static_cast<std::int64_t>(active_.size());
  const double* mass = particles_.f64(field::kMass).data();
  const double r2max = support_ * support_;
  const ArtificialViscosity viscosity{params_.viscosity_alpha, params_.viscosity_beta,
                                      params_.viscosity_epsilon, h_, sound_speed_};
  const double gx0 = params_.gravity[0], gy0 = params_.gravity[1], gz0 = params_.gravity[2];
  const auto& A = stress_over_rho2_;
  const bool no_slip = params_.boundary_model == "no_slip";
  const double* wall_nx = particles_.f64(field::kNormal, 0).data();
  const double* wall_ny = particles_.f64(field::kNormal, 1).data();
  const double* wall_nz = particles_.f64(field::kNormal, 2).data();
  std::uint64_t pairs = 0;
#pragma omp parallel for schedule(static) reduction(+ : pairs)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t i = active_[static_cast<std::size_t>(a)];
    const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
    const double vxi = s.vx[i], vyi = s.vy[i], vzi = s.vz[i];
    const double rhoi = s.rho[i];
    PairSums sum;
    PairSums wall;                     // coulomb: the walls' share of the momentum sum, kept apart
    double wnx = 0, wny = 0, wnz = 0;  // coulomb: kernel-weighted sum of the wall normals
    std::uint64_t count = 0;
    if (kind_[i] == kSand) {
      const double Ai[6] = {A[0][i], A[1][i], A[2][i], A[3][i], A[4][i], A[5][i]};
      // What a no-slip wall adds for this particle: its deviatoric stress, mirrored.
      const double inv_rho2 = no_slip ? 1.0 / (rhoi * rhoi) : 0.0;
      const double Si[6] = {s.s[0][i] * inv_rho2, s.s[1][i] * inv_rho2, s.s[2][i] * inv_rho2,
                            s.s[3][i] * inv_rho2, s.s[4][i] * inv_rho2, s.s[5][i] * inv_rho2};
      // A plain loop, not forEachNeighbour: GCC does not inline that lambda inside the
      // OpenMP region (perf showed the call per pair).
      for (const std::uint32_t j : neighbours_.of(static_cast<std::uint32_t>(i))) {
        const double dx = xi - s.x[j], dy = yi - s.y[j], dz = zi - s.z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= r2max || static_cast<std::int64_t>(j) == i) continue;
        ++count;
        const double F = kernel.gradFactor(std::sqrt(r2));
        const double gx = F * dx, gy = F * dy, gz = F * dz;
        const double dvx = vxi - s.vx[j], dvy = vyi - s.vy[j], dvz = vzi - s.vz[j];
        const double mj = mass[j], rhoj = s.rho[j];
        sum.continuity(mj, dvx, dvy, dvz, gx, gy, gz);
        const double pi = viscosity(dvx * dx + dvy * dy + dvz * dz, r2, rhoi, rhoj);
        double Aij[6] = {Ai[0] + A[0][j], Ai[1] + A[1][j], Ai[2] + A[2][j],
                         Ai[3] + A[3][j], Ai[4] + A[4][j], Ai[5] + A[5][j]};
        if (kind_[j] == kSand) {
          sum.velocityGradient(mj / rhoj, dvx, dvy, dvz, gx, gy, gz);
        } else if (no_slip) {
          // v_wall = -v_i mirrored across the wall, so v_ij = 2 v_i (wall at rest).
          sum.velocityGradient(mj / rhoj, 2.0 * dvx, 2.0 * dvy, 2.0 * dvz, gx, gy, gz);
          for (int c = 0; c < 6; ++c) Aij[c] += Si[c];
        }
        // pressure_only and coulomb walls are free-slip: they take no part in the velocity
        // gradient, else a sand particle sliding past resting wall particles would build
        // shear stress.
        if (coulomb_ && kind_[j] != kSand) {
          wall.momentum(mj, Aij, pi, gx, gy, gz);
          const double w = kernel.value(std::sqrt(r2));
          wnx += w * wall_nx[j];
          wny += w * wall_ny[j];
          wnz += w * wall_nz[j];
        } else {
          sum.momentum(mj, Aij, pi, gx, gy, gz);
        }
      }
      if (coulomb_) {
        // The walls push along their (kernel-averaged) normal only; what they would add
        // along the wall is replaced by Coulomb friction, applied in advanceVelocity.
        // Walls without stored normals (a hand-made particle set): the force's own direction.
        double norm = std::sqrt(wnx * wnx + wny * wny + wnz * wnz);
        if (!(norm > 0)) {
          wnx = wall.ax, wny = wall.ay, wnz = wall.az;
          norm = std::sqrt(wnx * wnx + wny * wny + wnz * wnz);
        }
        double push = 0;
        if (norm > 0) {
          wnx /= norm, wny /= norm, wnz /= norm;
          const double fn = wall.ax * wnx + wall.ay * wny + wall.az * wnz;
          sum.ax += fn * wnx;
          sum.ay += fn * wny;
          sum.az += fn * wnz;
          push = fn;
        }
        d.push[i] = push;
        d.nx[i] = wnx, d.ny[i] = wny, d.nz[i] = wnz;
      }
      const Sym6 dev{s.s[0][i], s.s[1][i], s.s[2][i], s.s[3][i], s.s[4][i], s.s[5][i]};
      const Sym6 rate = jaumannRate(shear_modulus_, sum.L, dev);
      for (int c = 0; c < 6; ++c) d.ds[c][i] = rate[c];
      d.ax[i] = sum.ax + gx0;
      d.ay[i] = sum.ay + gy0;
      d.az[i] = sum.az + gz0;
    } else {
      // Dynamic boundary particle: fixed, only its density evolves (Crespo et al. 2007), and
      // with summation density not even that; nothing to do far from sand.
      for (int c = 0; c < 6; ++c) d.ds[c][i] = 0.0;
      d.ax[i] = d.ay[i] = d.az[i] = 0.0;
      if (coulomb_) d.push[i] = 0.0;
      if (!summation_) {
        // Walls far from sand have empty neighbour lists (sortParticles), so this is free.
        // (Their lists hold sand only: sortParticles.)
        for (const std::uint32_t j : neighbours_.of(static_cast<std::uint32_t>(i))) {
          const double dx = xi - s.x[j], dy = yi - s.y[j], dz = zi - s.z[j];
          const double r2 = dx * dx + dy * dy + dz * dz;
          if (r2 >= r2max) continue;
          ++count;
          const double F = kernel.gradFactor(std::sqrt(r2));
          sum.continuity(mass[j], vxi - s.vx[j], vyi - s.vy[j], vzi - s.vz[j], F * dx, F * dy,
                         F * dz);
        }
      }
    }
    d.drho[i] = sum.drho;
    pairs += count;
  }
  stats_.pairs = pairs;
}

void Solver::evaluate(const State& s, Derivatives& d) {
  if (params_.kernel == "wendland_c2")
    evaluate(WendlandC2(h_), s, d);
  else
    evaluate(CubicSpline(h_), s, d);
}

void Solver::sumDensity(const State& s) {
  if (params_.kernel == "wendland_c2")
    sumDensity(WendlandC2(h_), s);
  else
    sumDensity(CubicSpline(h_), s);
}

double Solver::stableTimeStep(const State& s, const Derivatives& d) {
  const auto na = static_cast<std::int64_t>(active_.size());
  double vmax2 = 0, amax2 = 0, ke = 0;
  const double* mass = particles_.f64(field::kMass).data();
#pragma omp parallel for schedule(static) reduction(max : vmax2, amax2) reduction(+ : ke)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t i = active_[static_cast<std::size_t>(a)];
    if (kind_[i] != kSand) continue;
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
    const double a2 = d.ax[i] * d.ax[i] + d.ay[i] * d.ay[i] + d.az[i] * d.az[i];
    vmax2 = std::max(vmax2, v2);
    amax2 = std::max(amax2, a2);
    ke += 0.5 * mass[i] * v2;
  }
  const double vmax = std::sqrt(vmax2), amax = std::sqrt(amax2);
  double dt = params_.cfl * h_ / (sound_speed_ + vmax);
  if (amax > 0) dt = std::min(dt, params_.force_cfl * std::sqrt(h_ / amax));
  // No particle may travel more than kStepTravel * support / 2 within one step.
  if (vmax > 0) dt = std::min(dt, kStepTravel * support_ / (2.0 * vmax));
  stats_.max_speed = vmax;
  stats_.max_acceleration = amax;
  stats_.kinetic_energy = ke;
  return dt;
}

// The return mapping on the state of one sand particle. Where the equation of state gives a
// pressure below the cone's apex (tension beyond the strength), Bui et al. (2008) reset the
// stress; with pressure taken from density that reset must include the density, else a
// particle that was pulled apart carries a density deficit that lets it later overlap its
// neighbours before any pressure resists. So the density is lifted to the apex density.
double Solver::applyReturnMap(double rho, Sym6& dev) const {
  const double rho0 = params_.material.density, K = params_.bulk_modulus;
  const double p = K * (rho / rho0 - 1.0);
  const double effective = returnMap(yield_, p, dev);
  if (summation_) return rho;
  // Integrated density: lift it to the apex density on a tension cut (lift_on_tension, the
  // old behaviour), or else keep its memory down to the loosest packing rho0 * min_ratio, so
  // that small fluctuations below rho0 are not clipped (the clipping ratchets a spurious
  // pressure) while a grain thrown free need not be squeezed far to feel pressure again.
  if (params_.density_lift_on_tension && effective > p) return rho0 * (1.0 + effective / K);
  return std::max(rho, rho0 * params_.density_min_ratio);
}

void Solver::step() {
  double t0 = now();
  if (!lists_current_ || 2.0 * drift_ + kStepTravel * support_ > kListSkin * support_)
    sortParticles();
  double t1 = now();
  phases_.sort += t1 - t0;

  const State cur = currentState();
  const State half = halfState();
  evaluate(cur, deriv_);
  double t2 = now();
  phases_.forces += t2 - t1;

  const double dt = stableTimeStep(cur, deriv_);
  if (dt < params_.min_time_step)
    throw GuardError(GuardKind::kTimeStepCollapse, step_, time_, -1, {0, 0, 0},
                     "stable time step " + std::to_string(dt) + " s is below the floor " +
                         std::to_string(params_.min_time_step) +
                         " s (guards.min_time_step): look for particles being squeezed or "
                         "accelerated violently in the last frame");
  stats_.dt = dt;
  const auto na = static_cast<std::int64_t>(active_.size());
  const double hdt = 0.5 * dt;

  // Predictor: half-step state from the derivatives at t^n.
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t i = active_[static_cast<std::size_t>(a)];
    half.rho[i] = cur.rho[i] + hdt * deriv_.drho[i];
    if (kind_[i] == kSand) {
      half.x[i] = cur.x[i] + hdt * cur.vx[i];
      half.y[i] = cur.y[i] + hdt * cur.vy[i];
      half.z[i] = cur.z[i] + hdt * cur.vz[i];
      half.vx[i] = cur.vx[i], half.vy[i] = cur.vy[i], half.vz[i] = cur.vz[i];
      advanceVelocity(deriv_, i, hdt, half.vx[i], half.vy[i], half.vz[i]);
      Sym6 dev;
      for (int c = 0; c < 6; ++c) dev[c] = cur.s[c][i] + hdt * deriv_.ds[c][i];
      half.rho[i] = applyReturnMap(half.rho[i], dev);
      for (int c = 0; c < 6; ++c) half.s[c][i] = dev[c];
    } else {  // positions: set at the sort (sortParticles)
      half.vx[i] = half.vy[i] = half.vz[i] = 0.0;
      for (int c = 0; c < 6; ++c) half.s[c][i] = 0.0;
    }
  }
  double t3 = now();
  phases_.integrate += t3 - t2;

  evaluate(half, deriv_);
  double t4 = now();
  phases_.forces += t4 - t3;

  // Corrector: advance t^n -> t^n+1 with the half-step derivatives.
  const double* mass = particles_.f64(field::kMass).data();
  double wall_normal_force = 0, travel2 = 0;
#pragma omp parallel for schedule(static) reduction(+ : wall_normal_force) reduction(max : travel2)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t i = active_[static_cast<std::size_t>(a)];
    cur.rho[i] += dt * deriv_.drho[i];
    if (kind_[i] != kSand) continue;
    if (coulomb_) wall_normal_force += mass[i] * std::max(deriv_.push[i], 0.0);
    double vhx = cur.vx[i], vhy = cur.vy[i], vhz = cur.vz[i];
    advanceVelocity(deriv_, i, hdt, vhx, vhy, vhz);
    travel2 = std::max(travel2, dt * dt * (vhx * vhx + vhy * vhy + vhz * vhz));
    cur.x[i] += dt * vhx;
    cur.y[i] += dt * vhy;
    cur.z[i] += dt * vhz;
    advanceVelocity(deriv_, i, dt, cur.vx[i], cur.vy[i], cur.vz[i]);
    Sym6 dev;
    for (int c = 0; c < 6; ++c) dev[c] = cur.s[c][i] + dt * deriv_.ds[c][i];
    cur.rho[i] = applyReturnMap(cur.rho[i], dev);
    for (int c = 0; c < 6; ++c) cur.s[c][i] = dev[c];
  }
  stats_.wall_normal_force = wall_normal_force;
  drift_ += std::sqrt(travel2);
  time_ += dt;
  ++step_;
  double t5 = now();
  phases_.integrate += t5 - t4;
  checkGuards();
  phases_.guards += now() - t5;
}

// Coulomb wall friction as a velocity-limited impulse (the usual frictional contact of DEM):
// over dt the walls can take away at most mu_w * push * dt of the tangential velocity, and
// never reverse it, so a particle that the other forces drive along the wall by less than
// mu_w times its normal push stays stuck (static friction) and one driven harder slides with
// the kinetic friction mu_w * push opposing its slip.
void Solver::advanceVelocity(const Derivatives& d, std::int64_t i, double dt, double& vx,
                             double& vy, double& vz) const {
  vx += dt * d.ax[i];
  vy += dt * d.ay[i];
  vz += dt * d.az[i];
  if (!coulomb_ || !(d.push[i] > 0.0)) return;
  const double nx = d.nx[i], ny = d.ny[i], nz = d.nz[i];
  const double vn = vx * nx + vy * ny + vz * nz;
  const double tx = vx - vn * nx, ty = vy - vn * ny, tz = vz - vn * nz;
  const double slip = std::sqrt(tx * tx + ty * ty + tz * tz);
  const double taken = wall_friction_ * d.push[i] * dt;
  const double keep = slip > taken ? 1.0 - taken / slip : 0.0;
  vx = vn * nx + keep * tx;
  vy = vn * ny + keep * ty;
  vz = vn * nz + keep * tz;
}

void Solver::updateDerivedFields() {
  // Frames show the density of the positions they hold.
  if (summation_) {
    if (!lists_current_) sortParticles();  // idempotent: the next step's sort keeps this order
    sumDensity(currentState());
  }
  const auto rho = particles_.f64(field::kDensity);
  auto p = particles_.f64(field::kPressure);
  const auto kind = particles_.i32(field::kKind);
  const double rho0 = params_.material.density, K = params_.bulk_modulus;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double eos = K * (rho[i] / rho0 - 1.0);
    p[i] = kind[i] == kSand ? std::max(eos, yield_.tensionCutoffPressure()) : std::max(eos, 0.0);
  }
}

}  // namespace scree::solver
