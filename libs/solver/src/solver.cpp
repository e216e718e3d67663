// SPDX-License-Identifier: Apache-2.0
#include "scree/solver/solver.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "neighbour_list_impl.h"
#include "scree/core/error.h"
#include "scree/solver/artificial_stress.h"
#include "scree/solver/guards.h"
#include "step_physics.h"
#include "wall_clock.h"

namespace scree::solver {
namespace {

// How far a particle may move in one step (time step bounds in stableTimeStep). Where the
// integrator does not know the next step's travel before it (the predictor-corrector), no
// particle moves by more than kStepTravel * support / 2, which the lists' rebuild rule adds for
// the coming step (Solver::step). Where it does (the leapfrog: dt |v^n+1/2| is set by the
// step before), the rule takes that travel, and the bound, kKnownStepTravel * support, only
// keeps one step within the smallest skin (0.05: two particles closing by 0.04 support, with
// room for the step's change of speed) and 8 steps within 0.4 dp of the wall-crossing check's
// 2 dp band (solver_guards.cpp).
constexpr double kStepTravel = 0.025;
constexpr double kKnownStepTravel = 0.02;

}  // namespace

Solver::Solver(const RunParameters& params, ParticleSet& particles)
    : params_(params),
      particles_(particles),
      yield_(makeYieldSurface(params.material)),
      kernel_(makeKernel(params.kernel, params.smoothingLength())),
      wall_(makeWallModel(params)),
      integrator_(makeIntegrator(params)) {
  if (!(params_.bulk_modulus > 0)) throw Error("solver: bulk modulus not resolved (K = 0)");
  h_ = params_.smoothingLength();
  support_ = params_.kernelSupportRadius();
  cell_size_ = params_.neighbourListRadius();  // the support times (1 + skin)
  sound_speed_ = params_.soundSpeed();
  shear_modulus_ = params_.shear_modulus;
  time_ = params_.start_time;
  summation_ = params_.density_model == DensityModel::summation;
  if (params_.artificial_stress_epsilon > 0) {
    const double dp = params_.particle_spacing;
    std::visit(
        [&](const auto& kernel) {
          artificial_inv_w_dp_ = 1.0 / kernel.value(dp);
          artificial_exponent_ = params_.artificial_stress_exponent > 0
                                     ? params_.artificial_stress_exponent
                                     : artificialStressExponent(kernel, dp);
        },
        kernel_);
    if (!(artificial_inv_w_dp_ > 0) || !std::isfinite(artificial_inv_w_dp_))
      throw Error(
          "artificial_stress: the kernel is zero at one spacing dp: raise kernel.h_over_dp");
    artificial_epsilon_ = params_.artificial_stress_epsilon;
  }
  if (!params_.symmetry_planes.empty()) declareMirrorImages();
  if (params_.sleep_speed > 0 && summation_)
    throw Error(
        "solver: time.sleep_speed needs density.model continuity (a summed density would "
        "need the sleepers' pairs with each other)");
  declareSleepFields();
  // The integrator's own per-particle fields (kept where a checkpoint brought them back).
  std::visit([&](auto& integrator) { integrator.declareFields(particles_); }, integrator_);
  resizeScratch();
}

IntegratorState Solver::integratorState() const {
  return std::visit([](const auto& integrator) { return integrator.runState(); }, integrator_);
}

void Solver::restoreIntegratorState(const IntegratorState& state) {
  std::visit([&](auto& integrator) { integrator.restoreRunState(state); }, integrator_);
}

void Solver::resizeScratch() {
  const std::size_t n = particles_.size();
  fields_.resize(n, scratchOptions());
  std::visit([n](auto& wall) { wall.resize(n); }, wall_);
}

std::size_t Solver::bytesPerParticle() const {
  std::size_t fields = 0;
  for (const auto& f : particles_.fields())
    fields += static_cast<std::size_t>(f.components) * (f.type == FieldType::Float64 ? 8 : 4);
  const std::size_t scratch =
      const_cast<StepFields&>(fields_).bytesPerParticle(scratchOptions()) +
      std::visit([](const auto& w) { return w.bytesPerParticle(); }, wall_) +
      sizeof(std::uint32_t) /*active*/;
  const std::size_t n = std::max<std::size_t>(particles_.size(), 1);
  const std::size_t permute_bits = (n + 63) / 64 * 8;  // ParticleSet::permute's scratch
  return fields + scratch + grid_.bytesPerParticle() +
         (neighbours_.bytes() + permute_bits + n / 2) / n;
}

State Solver::currentState() {
  auto p = [&](std::string_view f, int c) { return particles_.f64(f, c).data(); };
  State s{p(field::kPosition, 0), p(field::kPosition, 1),
          p(field::kPosition, 2), p(field::kVelocity, 0),
          p(field::kVelocity, 1), p(field::kVelocity, 2),
          p(field::kDensity, 0),  {}};
  for (int c = 0; c < 6; ++c) s.s[c] = p(field::kDeviatoricStress, c);
  return s;
}

State Solver::halfState() {
  StepFields& f = fields_;
  State s{f.half_x.data(),  f.half_y.data(),  f.half_z.data(),   f.half_vx.data(),
          f.half_vy.data(), f.half_vz.data(), f.half_rho.data(), {}};
  for (int c = 0; c < 6; ++c) s.s[c] = f.half_s[c].data();
  return s;
}

WallPassContext Solver::wallPassContext(const State& s) const {
  return {active_,
          fields_.kind.data(),
          neighbours_,
          s.x,
          s.y,
          s.z,
          particles_.f64(field::kMass).data(),
          particles_.i32(field::kWallId).data(),
          support_ * support_,
          params_.symmetry_planes.empty() ? nullptr : image_.data(),
          wall_images_.empty() ? nullptr : wall_images_.data(),
          wall_images_.size() / 2};
}

void Solver::writeWallReactions() {
  if (!derivatives_current_) return;
  const State now = currentState();
  Derivatives& d = fields_.deriv;
  std::visit(
      [&](const auto& kernel, const auto& wall) {
        wall.wallReactions(wallPassContext(now), kernel, d.ax.data(), d.ay.data(), d.az.data());
      },
      kernel_, wall_);
}

void Solver::sortParticles() {
  derivatives_current_ = false;
  if (!params_.symmetry_planes.empty()) makeMirrorImages();
  // Walls in the grid's first block, sand in the second (CellGrid): walls never move, so
  // after the first sort only the sand is permuted, and the grid re-sorts the sand alone
  // while the walls keep their cells (rebuildSecondBlock: all particles within the box).
  // Nothing in a sort then walks every wall.
  const auto x = particles_.f64(field::kPosition, 0), y = particles_.f64(field::kPosition, 1),
             z = particles_.f64(field::kPosition, 2);
  const bool walls_only_kept = walls_settled_ && grid_.rebuildSecondBlock(x, y, z);
  if (!walls_only_kept) {
    const auto k = particles_.i32(field::kKind);
    sort_block_.resize(k.size());
    std::transform(k.begin(), k.end(), sort_block_.begin(),
                   [](std::int32_t value) { return std::uint8_t{value == kSand}; });
    grid_.build(x, y, z, cell_size_, sort_block_);
  }
  particles_.permute(grid_.sortedOrder());
  const std::uint32_t sand_begin = grid_.secondBlockBegin();
  const std::size_t first_changed = walls_only_kept ? sand_begin : 0;
  {
    const auto k = particles_.i32(field::kKind);
    std::transform(k.begin() + static_cast<std::ptrdiff_t>(first_changed), k.end(),
                   fields_.kind.begin() + static_cast<std::ptrdiff_t>(first_changed),
                   [](std::int32_t value) { return static_cast<std::uint8_t>(value); });
  }
  const auto& kind = fields_.kind;
  walls_settled_ = true;
  // Sand always; walls only where sand may reach them (wall particles with no sand within a
  // cell take no part in the step: nothing reads them): the step's particles, and the ones
  // given neighbour lists. In cell order, walls and sand merged (a wall before the sand of
  // its cell), as NeighbourList::colour cuts them into chunks of neighbouring cells.
  grid_.firstBlockNearSecond(active_walls_);
  active_.clear();
  {
    const auto n = static_cast<std::uint32_t>(kind.size());
    std::size_t w = 0;
    std::uint32_t p = sand_begin;
    const std::size_t nw = active_walls_.size();
    while (w < nw || p < n) {
      if (p >= n || (w < nw && grid_.cellOf(active_walls_[w]) <= grid_.cellOf(p)))
        active_.push_back(active_walls_[w++]);
      else
        active_.push_back(p++);
    }
  }
  // Walls never move, so a wall's half-step position is its position, set at a sort that
  // moved the walls (a summed density of an active wall reads walls beyond the active cells);
  // the predictor writes the sand's.
  std::copy(x.begin() + static_cast<std::ptrdiff_t>(first_changed), x.end(),
            fields_.half_x.begin() + static_cast<std::ptrdiff_t>(first_changed));
  std::copy(y.begin() + static_cast<std::ptrdiff_t>(first_changed), y.end(),
            fields_.half_y.begin() + static_cast<std::ptrdiff_t>(first_changed));
  std::copy(z.begin() + static_cast<std::ptrdiff_t>(first_changed), z.end(),
            fields_.half_z.begin() + static_cast<std::ptrdiff_t>(first_changed));
  ++phases_.sorts;
  drift_ = 0;
  // The images' particles, then who sleeps (solver_sleep.cpp: an image sleeps with its
  // particle), before the lists that leave out pairs of two sleepers.
  if (!params_.symmetry_planes.empty()) findImageSources(walls_only_kept);
  updateSleep();
  const bool sleep = !sleeping_.empty();
  // Half lists: each pair is listed once, by its owner (solver_passes.cpp evaluates it once
  // for both). Sand owns its pairs with walls, and with sand of a higher index (not with a
  // sand particle when both sleep); walls list nothing. What a wall sums from other walls
  // never changes (walls do not move): with summed density it is summed here, once per sort
  // (sumWallDensities), and the passes add the sand's share; with integrated density a wall's
  // continuity term comes from the sand's pairs.
  neighbours_.build(
      grid_, particles_.f64(field::kPosition, 0).data(), particles_.f64(field::kPosition, 1).data(),
      particles_.f64(field::kPosition, 2).data(), cell_size_, sand_begin,
      [&](std::uint32_t p) { return kind[p] == kSand; },
      [&](std::uint32_t owner, std::uint32_t j) {
        return j != owner &&
               (kind[j] != kSand || (j > owner && !(sleep && sleeping_[owner] && sleeping_[j])));
      });
  neighbours_.colour(active_, sand_begin);
  if (summation_) std::visit([&](const auto& kernel) { sumWallDensities(kernel); }, kernel_);
  lists_current_ = true;
}

// The equation of state P = K (rho/rho0 - 1), cut at the yield surface's tension limit for
// sand; a wall carries pressure only (the dynamic boundary of Crespo et al. 2007), never tension.
double Solver::pressureOf(double rho, bool sand) const {
  const double p = params_.bulk_modulus * (rho / params_.material.density - 1.0);
  return sand ? std::max(p, yield_.tensionCutoffPressure()) : std::max(p, 0.0);
}

// What a pair needs of each active particle's sigma/rho^2 (sigma = -P I + S for sand, S already
// on the yield surface; -max(P, 0) I for walls, which never pull): P and 1/rho^2; with
// artificial_stress on, also R of that sigma (zero for walls, which carry no tension).
void Solver::prepareStress(const State& s) {
  const auto na = static_cast<std::int64_t>(active_.size());
  const double epsilon = artificial_epsilon_;
  std::int64_t tensile = 0;
#pragma omp parallel for schedule(static) reduction(+ : tensile)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t i = active_[static_cast<std::size_t>(a)];
    const double rho = s.rho[i];
    const bool sand = fields_.kind[i] == kSand;
    const double p = pressureOf(rho, sand), inv_rho2 = 1.0 / (rho * rho);
    fields_.pressure[i] = p;
    fields_.inv_rho2[i] = inv_rho2;
    if (epsilon > 0) {
      Sym6 R{0, 0, 0, 0, 0, 0};
      if (sand) {
        const Sym6 sigma{s.s[0][i] - p, s.s[1][i] - p, s.s[2][i] - p,
                         s.s[3][i],     s.s[4][i],     s.s[5][i]};
        R = artificialStress(sigma, inv_rho2, epsilon);
        if (R[0] + R[1] + R[2] < 0) ++tensile;
      }
      fields_.artificial_stress[static_cast<std::size_t>(i)] = R;
    }
  }
  artificial_tensile_ = tensile;
}

double Solver::stableTimeStep(const State& s, const Derivatives& d) {
  const auto na = static_cast<std::int64_t>(active_.size());
  double vmax2 = 0, amax2 = 0, ke = 0;
  const double* mass = particles_.f64(field::kMass).data();
#pragma omp parallel for schedule(static) reduction(max : vmax2, amax2) reduction(+ : ke)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t i = active_[static_cast<std::size_t>(a)];
    if (fields_.kind[i] != kSand || (!image_.empty() && image_[i])) continue;
    if (!sleeping_.empty() && sleeping_[i]) continue;  // frozen: its sums are partial
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
    const double a2 = d.ax[i] * d.ax[i] + d.ay[i] * d.ay[i] + d.az[i] * d.az[i];
    vmax2 = std::max(vmax2, v2);
    amax2 = std::max(amax2, a2);
    ke += 0.5 * mass[i] * v2;
  }
  const double vmax = std::sqrt(vmax2), amax = std::sqrt(amax2);
  double dt = params_.cfl * h_ / (sound_speed_ + vmax);
  if (amax > 0) dt = std::min(dt, params_.force_cfl * std::sqrt(h_ / amax));
  // The travel of one step (kStepTravel above).
  const bool travel_known = std::visit(
      [](const auto& integrator) { return integrator.knowsNextStepTravel(); }, integrator_);
  const double step_travel = (travel_known ? kKnownStepTravel : 0.5 * kStepTravel) * support_;
  if (vmax > 0) dt = std::min(dt, step_travel / vmax);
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
  const double t0 = wallSeconds();
  // Rebuild before a pair can close by more than the skin: what the particles have moved
  // since the last rebuild, and the coming step's travel (the integrator's, where it knows it).
  const double next_travel =
      std::visit([](const auto& integrator) { return integrator.nextStepTravel(); }, integrator_);
  const double closing = next_travel >= 0 ? 2.0 * next_travel : kStepTravel * support_;
  if (!lists_current_ || 2.0 * drift_ + closing > params_.list_skin * support_) {
    if (outflow_pending_) removeOutside();
    sortParticles();
  }
  const double t1 = wallSeconds();
  phases_.sort += t1 - t0;
  // The integrator's wall time less the force evaluations it called (timed by StepPhysics).
  const double evaluations0 = phases_.forces + phases_.stress;
  std::visit(
      [&](const auto& kernel, auto& wall, auto& integrator) {
        StepPhysics physics(*this, kernel, wall);
        integrator.advance(physics);
      },
      kernel_, wall_, integrator_);
  if (!images_.empty()) refreshMirrorImages(currentState());  // frames see exact images
  markActiveSandQuiet();
  const double t2 = wallSeconds();
  phases_.integrate += t2 - t1 - (phases_.forces + phases_.stress - evaluations0);
  checkGuards();
  phases_.guards += wallSeconds() - t2;
}

std::vector<std::array<double, 3>> Solver::wallForceByWall() {
  std::vector<std::array<double, 3>> out(params_.wall_names.size(), {0.0, 0.0, 0.0});
  if (!derivatives_current_) return out;
  // A wall model that writes the reactions itself may sum them by wall at less cost.
  const State now = currentState();
  const bool summed = std::visit(
      [&](const auto& kernel, const auto& wall) {
        if constexpr (requires { wall.forceByWall(wallPassContext(now), kernel, out); }) {
          wall.forceByWall(wallPassContext(now), kernel, out);
          return true;
        } else {
          return false;
        }
      },
      kernel_, wall_);
  if (summed) return out;
  writeWallReactions();
  const auto mass = particles_.f64(field::kMass);
  const auto wall = particles_.i32(field::kWallId);
  const Derivatives& d = fields_.deriv;
  for (const std::uint32_t i : active_) {
    if (fields_.kind[i] == kSand) continue;
    const auto w = static_cast<std::size_t>(wall[i]);
    if (w >= out.size()) out.resize(w + 1, {0.0, 0.0, 0.0});
    out[w][0] += mass[i] * d.ax[i];
    out[w][1] += mass[i] * d.ay[i];
    out[w][2] += mass[i] * d.az[i];
  }
  return out;
}

void Solver::updateDerivedFields() {
  if (particles_.hasField(field::kWallForce)) {
    // Before the sort below, which would leave the derivatives in the old order.
    const auto fx = particles_.f64(field::kWallForce, 0), fy = particles_.f64(field::kWallForce, 1),
               fz = particles_.f64(field::kWallForce, 2);
    std::fill(fx.begin(), fx.end(), 0.0);
    std::fill(fy.begin(), fy.end(), 0.0);
    std::fill(fz.begin(), fz.end(), 0.0);
    const auto mass = particles_.f64(field::kMass);
    writeWallReactions();
    if (derivatives_current_)
      for (const std::uint32_t i : active_)
        if (fields_.kind[i] != kSand) {
          fx[i] = mass[i] * fields_.deriv.ax[i];
          fy[i] = mass[i] * fields_.deriv.ay[i];
          fz[i] = mass[i] * fields_.deriv.az[i];
        }
  }
  // Frames show the density of the positions they hold.
  if (summation_) {
    if (!lists_current_) sortParticles();  // idempotent: the next step's sort keeps this order
    const State now = currentState();
    std::visit([&](const auto& kernel) { sumDensity(kernel, now); }, kernel_);
  }
  const auto rho = particles_.f64(field::kDensity);
  auto p = particles_.f64(field::kPressure);
  const auto kind = particles_.i32(field::kKind);
  for (std::size_t i = 0; i < particles_.size(); ++i) p[i] = pressureOf(rho[i], kind[i] == kSand);
}

}  // namespace scree::solver
