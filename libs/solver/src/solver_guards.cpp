// SPDX-License-Identifier: Apache-2.0
// The guards of Solver (issue 5): checked on the state at the end of every step. Each finds
// the first offending particle in index order, so the report does not depend on the thread
// count. With guards.action: warn, the guards that can let the run go on (left-domain,
// wall-crossing, density-runaway) log the first few events, count all of them and go on.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "scree/core/log.h"
#include "scree/solver/guards.h"
#include "scree/solver/solver.h"

namespace scree::solver {
namespace {

// The wall-crossing check runs on steps 1, 1 + N, 1 + 2N, ... A step moves no particle by more
// than 0.03 dp (predictor-corrector) or 0.05 dp (leapfrog) at h = 1.2 dp (the time step bounds
// in stableTimeStep), so in N = 8 steps a grain moves at most 0.25 or 0.4 dp, while the band
// where a crossing grain is caught is some 2 dp deep (see wallCrossings): it cannot slip
// through between two checks.
constexpr long kWallCheckEvery = 8;
// Events printed in full per guard when warning; the rest are counted (frame lines, summary).
constexpr long kWarningsPrinted = 3;

}  // namespace

// Summed density falls short of rho0 at every free surface by design, so there only an
// excess is implausible; integrated density must stay in the band both ways.
bool Solver::densityPlausible(double ratio) const {
  const double band = params_.density_band;
  return summation_ ? ratio <= 1.0 + band : std::abs(ratio - 1.0) <= band;
}

// Wall crossing. Sand particle i has crossed a wall when all three hold:
//  (a) it is behind a boundary particle j: more than 0.9 dp on j's solid side along j's
//      normal (d = x_ij . n_j < -0.9 dp) and within dp/2 of the line through j along n_j
//      (0.9 dp, not dp/2: a mesh wall's lattice staircase lets resting grains sit up to
//      0.75 dp behind the face; sand beside a convex edge is not behind it);
//  (c) it is in front of no wall particle whose normal opposes j's (the far face of a wall
//      thinner than the support, seen from the gap beside it);
//  (b) walls hold more than half of the kernel-weighted mass about it and more than half of
//      a full neighbourhood's, rho0 (not a grain that fell past a floor's rim, nor a lone
//      grain beside a wall).
// A grain past the first layer stays caught until a support radius beyond the last. Only sand
// with a wall in its list is examined, (c) and (b) only where (a) holds: under a tenth of a
// density sum. docs/validation.md ("Why the wall-crossing guard has three conditions") gives
// the cases that set each bound. Returns the crossing particles in index order.
template <class Kernel>
std::vector<std::int64_t> Solver::wallCrossings(const Kernel& kernel) const {
  const auto n = static_cast<std::int64_t>(particles_.size());
  const double* x = particles_.f64(field::kPosition, 0).data();
  const double* y = particles_.f64(field::kPosition, 1).data();
  const double* z = particles_.f64(field::kPosition, 2).data();
  const double* nx = particles_.f64(field::kNormal, 0).data();
  const double* ny = particles_.f64(field::kNormal, 1).data();
  const double* nz = particles_.f64(field::kNormal, 2).data();
  const double* mass = particles_.f64(field::kMass).data();
  const double dp = params_.particle_spacing, half = 0.5 * dp, r2max = support_ * support_;
  const double rho0 = params_.material.density;
  std::vector<std::uint8_t> crossed(static_cast<std::size_t>(n), 0);
  const auto na = static_cast<std::int64_t>(active_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t i = active_[static_cast<std::size_t>(a)];
    if (fields_.kind[i] != kSand) continue;
    // Where i is relative to wall particle j along j's normal line: -1 behind it by more
    // than 0.9 dp, +1 in front of it, 0 otherwise or off the line (more than dp/2 from it).
    auto side = [&](std::uint32_t j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
      const double d = dx * nx[j] + dy * ny[j] + dz * nz[j];
      const double lx = dx - d * nx[j], ly = dy - d * ny[j], lz = dz - d * nz[j];
      if (lx * lx + ly * ly + lz * lz >= half * half) return 0;
      return d < -0.9 * dp ? -1 : (d > 0 ? 1 : 0);
    };
    bool behind = false;
    forEachNeighbour(static_cast<std::uint32_t>(i), [&](std::uint32_t k) {
      if (behind || fields_.kind[k] == kSand || side(k) >= 0) return;
      // (c) Not in front of a facing particle: a wall thinner than the support (a 2 cm stake
      // at dp 1 cm is 2 particles thick) puts the far face's particles within reach of sand
      // in the gap beside it, "behind" them by 2.4 dp, while that sand is in front of the
      // near face, whose normal points the other way.
      bool facing = false;
      forEachNeighbour(static_cast<std::uint32_t>(i), [&](std::uint32_t j) {
        if (facing || fields_.kind[j] == kSand) return;
        const double dot = nx[j] * nx[k] + ny[j] * ny[k] + nz[j] * nz[k];
        facing = dot < -0.5 && side(j) > 0;
      });
      behind = !facing;
    });
    if (!behind) continue;
    // Over every particle in reach, not the half list (which lacks the sand of lower index);
    // rare, as (a) holds for few grains.
    double wall = 0, all = 0;
    grid_.forEachCandidate(static_cast<std::uint32_t>(i), [&](std::uint32_t j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= r2max) return;
      const double w = mass[j] * kernel.value(std::sqrt(r2));
      all += w;
      if (fields_.kind[j] != kSand) wall += w;
    });
    if (wall > 0.5 * std::max(all, rho0)) crossed[static_cast<std::size_t>(i)] = 1;
  }
  std::vector<std::int64_t> out;
  for (std::int64_t i = 0; i < n; ++i)
    if (crossed[static_cast<std::size_t>(i)]) out.push_back(i);
  return out;
}

// The wall particle that sand particle i is behind (for the message): the nearest of them.
int Solver::wallBehind(std::int64_t i) const {
  const auto x = particles_.f64(field::kPosition, 0), y = particles_.f64(field::kPosition, 1),
             z = particles_.f64(field::kPosition, 2);
  const auto wall = particles_.i32(field::kWallId);
  double best = 1e300;
  int id = -1;
  forEachNeighbour(static_cast<std::uint32_t>(i), [&](std::uint32_t j) {
    if (fields_.kind[j] == kSand) return;
    const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 < best) best = r2, id = wall[j];
  });
  return id;
}

void Solver::warnOnce(GuardKind kind, long count, const GuardError& first) {
  long& printed =
      warnings_printed_[static_cast<int>(kind) - static_cast<int>(GuardKind::kNotFinite)];
  if (printed < kWarningsPrinted)
    log::warn(std::string(first.what()) + " (guards.action: warn, so the run goes on" +
              (count > 1 ? "; " + std::to_string(count) + " particles this step)" : ")"));
  if (++printed == kWarningsPrinted)
    log::warn(std::string("further ") + guardName(kind) +
              " warnings are counted, not printed: the counts are logged with every frame and "
              "at the end");
}

void Solver::restoreGuardWarnings(const GuardWarnings& counts,
                                  std::vector<std::int32_t> crossed_ids) {
  if (counts.removed < 0 || counts.wall_crossings < 0 || counts.density < 0 ||
      counts.wall_crossing_grains != static_cast<long>(crossed_ids.size()) ||
      std::adjacent_find(crossed_ids.begin(), crossed_ids.end(),
                         [](std::int32_t a, std::int32_t b) { return a >= b; }) !=
          crossed_ids.end())
    throw std::invalid_argument("guard counts that no run can have counted");
  warnings_ = counts;
  crossed_ids_ = std::move(crossed_ids);
}

void Solver::checkGuards() {
  const auto n = static_cast<std::int64_t>(particles_.size());
  const auto x = particles_.f64(field::kPosition, 0), y = particles_.f64(field::kPosition, 1),
             z = particles_.f64(field::kPosition, 2);
  const auto vx = particles_.f64(field::kVelocity, 0), vy = particles_.f64(field::kVelocity, 1),
             vz = particles_.f64(field::kVelocity, 2);
  const auto rho = particles_.f64(field::kDensity);
  const auto ids = particles_.i32(field::kId);
  const double rho0 = params_.material.density;
  const auto& lo = params_.domain_min;
  const auto& hi = params_.domain_max;
  // First offender of each kind in index order, and how many there are.
  std::int64_t nonfinite = n, outside = n, dense = n;
  long outside_count = 0, dense_count = 0;
  const double* dev[6];
  for (int c = 0; c < 6; ++c) dev[c] = particles_.f64(field::kDeviatoricStress, c).data();
  // Only the active particles change in a step (active_); all are checked after a sort, so
  // that a scene's particles are all checked on the first step.
  const bool check_all = check_all_;
  check_all_ = false;
  const auto count = check_all ? n : static_cast<std::int64_t>(active_.size());
#pragma omp parallel for schedule(static) reduction(min : nonfinite, outside, dense) \
    reduction(+ : outside_count, dense_count)
  for (std::int64_t a = 0; a < count; ++a) {
    const std::int64_t i = check_all ? a : active_[static_cast<std::size_t>(a)];
    double sum = x[i] + y[i] + z[i] + vx[i] + vy[i] + vz[i] + rho[i];
    for (int c = 0; c < 6; ++c) sum += dev[c][i];
    if (!std::isfinite(sum)) nonfinite = std::min(nonfinite, i);
    const bool inside = x[i] >= lo[0] && x[i] <= hi[0] && y[i] >= lo[1] && y[i] <= hi[1] &&
                        z[i] >= lo[2] && z[i] <= hi[2];
    if (!inside) outside = std::min(outside, i), ++outside_count;
    if (!densityPlausible(rho[i] / rho0)) dense = std::min(dense, i), ++dense_count;
  }
  auto at = [&](std::int64_t i) { return std::array<double, 3>{x[i], y[i], z[i]}; };
  // Never with a warning: nothing sensible follows from a NaN.
  if (nonfinite < n)
    throw GuardError(GuardKind::kNotFinite, step_, time_, ids[nonfinite], at(nonfinite),
                     "NaN or inf in position, velocity, density or stress: the time step may be "
                     "too large (lower time.cfl) or the material too stiff for dp");

  const bool warn = params_.guard_action == GuardAction::warn;
  // The neighbour lists are valid for these positions (moved by less than the list skin since
  // they were built), absent before the first step and after a removal.
  if (lists_current_ && (step_ - 1) % kWallCheckEvery == 0) {
    const auto crossings =
        std::visit([&](const auto& kernel) { return wallCrossings(kernel); }, kernel_);
    if (!crossings.empty()) {
      const std::int64_t i = crossings.front();
      const int w = wallBehind(i);
      const std::string wall =
          w >= 0 && static_cast<std::size_t>(w) < params_.wall_names.size()
              ? "wall '" + params_.wall_names[static_cast<std::size_t>(w)] + "'"
              : "a wall";
      const GuardError e(GuardKind::kWallCrossing, step_, time_, ids[i], at(i),
                         "the sand particle is behind the boundary particles of " + wall +
                             ": the wall is thinner than the kernel support (raise its "
                             "layers:), its normals point the wrong way (side:), or the sand "
                             "hits it too fast for dp (lower time.cfl or dp)");
      if (!warn) throw e;
      warnings_.wall_crossings += static_cast<long>(crossings.size());
      // A grain stuck in a wall is found at every check: count it once as well.
      for (const std::int64_t c : crossings) {
        const auto at_id = std::lower_bound(crossed_ids_.begin(), crossed_ids_.end(), ids[c]);
        if (at_id == crossed_ids_.end() || *at_id != ids[c]) crossed_ids_.insert(at_id, ids[c]);
      }
      warnings_.wall_crossing_grains = static_cast<long>(crossed_ids_.size());
      warnOnce(GuardKind::kWallCrossing, static_cast<long>(crossings.size()), e);
    }
  }
  if (dense < n) {
    const GuardError e(GuardKind::kDensityRunaway, step_, time_, ids[dense], at(dense),
                       "density " + std::to_string(rho[dense]) + " kg/m^3 is outside rho0 (1 +- " +
                           std::to_string(params_.density_band) +
                           "): raise the stiffness (a smaller stiffness.mach, or stiffness.model: "
                           "elastic) or lower time.cfl");
    if (!warn) throw e;
    warnings_.density += dense_count;
    warnOnce(GuardKind::kDensityRunaway, dense_count, e);
  }
  if (outside < n && params_.domain_outflow == Outflow::remove) {
    // An open boundary, not a fault: taken out at the next sort, which rebuilds the lists
    // anyway (a removal now would force a rebuild every step while sand streams out).
    if (!outflow_logged_)
      log::info("sand leaves the domain box (first: particle " + std::to_string(ids[outside]) +
                " at t = " + std::to_string(time_) +
                " s); domain.outflow: remove takes it out of the run, counted in the log");
    outflow_logged_ = true;
    outflow_pending_ = true;
  } else if (outside < n) {
    const GuardError e(GuardKind::kLeftDomain, step_, time_, ids[outside], at(outside),
                       "the particle left the domain box; enlarge `domain` in the case file or "
                       "check for a hole in the walls");
    if (!warn) throw e;
    warnOnce(GuardKind::kLeftDomain, outside_count, e);
    removeOutside();
  }
}

// guards.action: warn, or domain.outflow: remove: sand that left the domain is removed from
// the run (its mass with it; the count is in the log), so that it cannot fall for ever and
// stretch the cell grid.
void Solver::removeOutside() {
  outflow_pending_ = false;
  derivatives_current_ = false;
  const auto n = particles_.size();
  const auto x = particles_.f64(field::kPosition, 0), y = particles_.f64(field::kPosition, 1),
             z = particles_.f64(field::kPosition, 2);
  const auto kind = particles_.i32(field::kKind);
  const auto& lo = params_.domain_min;
  const auto& hi = params_.domain_max;
  std::vector<std::uint32_t> kept;
  kept.reserve(n);
  long sand_left = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool inside = x[i] >= lo[0] && x[i] <= hi[0] && y[i] >= lo[1] && y[i] <= hi[1] &&
                        z[i] >= lo[2] && z[i] <= hi[2];
    if (inside || kind[i] != kSand) {
      kept.push_back(static_cast<std::uint32_t>(i));
      sand_left += kind[i] == kSand;
    }
  }
  warnings_.removed += static_cast<long>(n - kept.size());
  if (sand_left == 0)
    throw GuardError(GuardKind::kLeftDomain, step_, time_, -1, {0, 0, 0},
                     "every sand particle has left the domain box; enlarge `domain` in the case "
                     "file or check for a hole in the walls");
  particles_.keep(kept);
  resizeScratch();
  lists_current_ = false;
}

}  // namespace scree::solver
