// SPDX-License-Identifier: Apache-2.0
#pragma once
// Signs that a run has gone unphysical while no guard stopped it, read off its frames: sphrun
// logs each the first time it appears, sphpost reports the worst over the run, and
// scripts/stability_map classifies runs by them.
//  - Energy gained: with walls that do not move, E = sum over sand of m (|v|^2 / 2 - g . x)
//    can only fall (friction, plasticity and viscosity dissipate, the walls do no work). It may
//    rise only by the elastic energy the sand holds at the start, of order (rho g H)^2 / 2K per
//    volume: 1/400 of m |g| H at the Mach number 0.1 the cases use (K = rho c^2, c = 10
//    (2 g H)^(1/2)). A rise of E above the first frame's of more than kEnergyGainTolerance m |g|
//    H, H the first frame's sand extent along g, is energy the time integration made. Sand
//    that left the run (an open boundary, a guard that warns) keeps its share: the energy it
//    had in the last frame that held it (by particle id).
//  - Clumping: sand pairs closer than kClumpDistance dp. Sand compressed that far would be 8
//    times denser than its lattice; the tensile instability (Swegle, Hicks & Attaway 1995) pulls
//    particles into pairs and clumps instead.
// Mirror images (field mirror_of) are left out, as every metric leaves them out.
#include <array>
#include <cstdint>
#include <unordered_map>

#include "scree/post/sand.h"

namespace scree::post {

inline constexpr double kEnergyGainTolerance = 0.01;  // of m |g| H
inline constexpr double kClumpDistance = 0.5;         // of dp

struct SandEnergy {
  double kinetic = 0;    // sum m |v|^2 / 2, J
  double potential = 0;  // sum -m g . x, J
  double total() const { return kinetic + potential; }
};
SandEnergy sandEnergy(const SandPoints& sand, const std::array<double, 3>& gravity);

// max - min of g . x / |g| over the sand, m (0 for no sand or no gravity).
double extentAlong(const SandPoints& sand, const std::array<double, 3>& gravity);

// Pairs of sand particles whose centres are closer than `distance` (> 0), each pair once.
std::int64_t closePairs(const SandPoints& sand, double distance);

struct PhysicsCheckResult {
  // The largest (E(t) - E(first frame)) / (m |g| H) over the frames, and its frame's time.
  double energy_gain = 0, energy_gain_time = 0;
  // The most pairs closer than kClumpDistance dp in one frame, and that frame's time.
  std::int64_t close_pairs = 0;
  double close_pairs_time = 0;
  bool energyGained() const { return energy_gain > kEnergyGainTolerance; }
  bool clumped() const { return close_pairs > 0; }
};

// The checks over a run's frames, in time order. The first frame is the energy's reference.
class PhysicsChecks {
 public:
  PhysicsChecks(const std::array<double, 3>& gravity, double particle_spacing);
  // What this frame adds; returns which checks it is the first frame to fail.
  struct News {
    bool energy_gained = false, clumped = false;
  };
  News addFrame(double time, const SandPoints& sand);
  const PhysicsCheckResult& result() const { return result_; }
  // This frame's figures (the last addFrame's): relative energy gain and close pairs.
  double lastEnergyGain() const { return last_gain_; }
  std::int64_t lastClosePairs() const { return last_pairs_; }

 private:
  std::array<double, 3> gravity_;
  double dp_;
  bool started_ = false;
  double energy0_ = 0, scale_ = 0;  // E and m |g| H of the first frame, J
  // Each particle's energy in the last frame (by id), and the sum over the sand that has
  // left since, J.
  std::unordered_map<std::int32_t, double> last_energy_;
  double left_energy_ = 0;
  double last_gain_ = 0;
  std::int64_t last_pairs_ = 0;
  PhysicsCheckResult result_;
};

}  // namespace scree::post
