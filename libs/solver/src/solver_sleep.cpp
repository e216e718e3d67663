// SPDX-License-Identifier: Apache-2.0
// Sleeping sand (time.sleep_speed > 0): a deposit at rest in one part of a scene stops costing
// steps while another part flows. Decided at each sort, so only on the particles' own fields
// (the same bits on any thread count and after a resume):
//  - a sand particle is quiet while its speed stays below sleep_speed; quiet_since holds the
//    time of the last step it was faster (Solver::step);
//  - it falls asleep at a sort when it has been quiet for sleep_hold and no awake sand faster
//    than sleep_speed is in its cell or the 26 about it (a cell is a list radius, 1.1
//    supports); its velocity is set to zero;
//  - a sleeper wakes at a sort when awake sand faster than sleep_speed is in those cells: the
//    flow wakes the deposit a cell ahead of itself. It is then quiet from that time on.
// A sleeper is not stepped (its position, velocity, density and stress frozen), and pairs of
// two sleepers are not listed; its pairs with awake sand and with walls are, so an awake
// neighbour feels its frozen stress and a wall its load.
#include <algorithm>

#include "scree/core/particle_set.h"
#include "scree/solver/integrators/leapfrog_kdk_springel2005.h"
#include "scree/solver/solver.h"

namespace scree::solver {

void Solver::declareSleepFields() {
  if (!(params_.sleep_speed > 0)) return;
  if (!particles_.hasField(field::kAsleep))
    particles_.addField({std::string(field::kAsleep), FieldType::Int32, 1, "", true, true});
  if (!particles_.hasField(field::kQuietSince)) {
    particles_.addField({std::string(field::kQuietSince), FieldType::Float64, 1, "s", false, true});
    const auto quiet = particles_.f64(field::kQuietSince);
    std::fill(quiet.begin(), quiet.end(), time_);
  }
}

void Solver::updateSleep() {
  if (!(params_.sleep_speed > 0)) return;
  const std::size_t n = particles_.size();
  const auto asleep = particles_.i32(field::kAsleep);
  const auto quiet = particles_.f64(field::kQuietSince);
  auto vx = particles_.f64(field::kVelocity, 0), vy = particles_.f64(field::kVelocity, 1),
       vz = particles_.f64(field::kVelocity, 2);
  const auto& kind = fields_.kind;
  const double v2 = params_.sleep_speed * params_.sleep_speed;
  const auto fast = [&](std::uint32_t j) {
    return kind[j] == kSand && asleep[j] == 0 &&
           vx[j] * vx[j] + vy[j] * vy[j] + vz[j] * vz[j] >= v2;
  };
  grid_.markCellsNear(fast, cells_near_fast_);
  const bool leapfrog = particles_.hasField(LeapfrogKdk_Springel2005::kHalfVelocity);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (kind[i] != kSand || (!image_.empty() && image_[i])) continue;
    const bool near_fast = cells_near_fast_[grid_.cellOf(i)] != 0;
    if (asleep[i]) {
      if (near_fast) {
        asleep[i] = 0;
        quiet[i] = time_;
      }
      continue;
    }
    if (near_fast || time_ - quiet[i] < params_.sleep_hold) continue;
    asleep[i] = 1;
    vx[i] = vy[i] = vz[i] = 0.0;
    if (leapfrog) {  // the carried half-step state of a particle at rest
      using L = LeapfrogKdk_Springel2005;
      for (int c = 0; c < 3; ++c) particles_.f64(L::kHalfVelocity, c)[i] = 0.0;
      particles_.f64(L::kHalfDensity)[i] = particles_.f64(field::kDensity)[i];
      for (int c = 0; c < 6; ++c)
        particles_.f64(L::kHalfStress, c)[i] = particles_.f64(field::kDeviatoricStress, c)[i];
    }
  }
  // An image sleeps with its particle.
  for (std::size_t a = 0; a < images_.size(); ++a) {
    const std::uint32_t g = images_[a], i = image_source_[a];
    asleep[g] = asleep[i];
    if (asleep[g]) vx[g] = vy[g] = vz[g] = 0.0;
  }
  sleeping_.assign(asleep.begin(), asleep.end());
  sleepers_ = 0;
  for (std::size_t i = 0; i < n; ++i) sleepers_ += sleeping_[i];
}

void Solver::markActiveSandQuiet() {
  if (!(params_.sleep_speed > 0)) return;
  const auto quiet = particles_.f64(field::kQuietSince);
  const auto vx = particles_.f64(field::kVelocity, 0), vy = particles_.f64(field::kVelocity, 1),
             vz = particles_.f64(field::kVelocity, 2);
  const double v2 = params_.sleep_speed * params_.sleep_speed;
  const auto na = static_cast<std::int64_t>(active_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < na; ++a) {
    const std::uint32_t i = active_[static_cast<std::size_t>(a)];
    if (fields_.kind[i] != kSand || sleeping_[i]) continue;
    if (vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i] >= v2) quiet[i] = time_;
  }
}

}  // namespace scree::solver
