// SPDX-License-Identifier: Apache-2.0
#include "scree/post/column_collapse.h"

#include <algorithm>
#include <cmath>

#include "scree/core/error.h"
#include "scree/post/lube2004.h"

namespace scree::post {

double relativeError(double measured, double reference) {
  if (!(std::abs(reference) > 0)) return std::nan("");
  return (measured - reference) / reference;
}

void ColumnCollapseAnalysis::addFrame(double time, const RunParameters& params,
                                      const ParticleSet& particles, const std::string& where) {
  SandPoints sand = sandPoints(particles, where);
  if (sand.size() == 0) throw Error(where + ": the frame holds no sand (kind 0) particles");
  if (front_.empty()) {
    params_ = params;
    first_time_ = time;
    first_frame_ = where;
    particles_sand_ = sand.size();
    released_mass_ = sand.totalMass();
    first_ = sand;
    try {
      initial_ = measureInitialColumn(sand, params.particle_spacing);
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
  }
  front_.push_back({time, frontRadius(sand, initial_.axis, params_.particle_spacing)});
  speeds_.push_back({time, speedPercentile(sand.speed, sand.mass, kRestPercentile)});
  if (!checks_) checks_.emplace(params_.gravity, params_.particle_spacing);
  checks_->addFrame(time, sand);
  last_ = std::move(sand);
  last_frame_ = where;
}

ColumnCollapseResult ColumnCollapseAnalysis::finish() const {
  if (front_.empty()) throw Error("no frames: nothing to measure");
  const double dp = params_.particle_spacing;
  ColumnCollapseResult r;
  r.params = params_;
  r.case_name = params_.case_name;
  r.case_hash = params_.case_hash;
  r.first_frame = first_frame_;
  r.last_frame = last_frame_;
  r.frames = front_.size();
  r.particles_sand = particles_sand_;
  r.total_mass = released_mass_;
  r.removed_mass = std::max(0.0, released_mass_ - last_.totalMass());
  r.particle_spacing = dp;
  const auto& g = params_.gravity;
  r.gravity = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  r.rest_speed = params_.rest_speed;
  r.rest_hold = rest_hold_;
  r.initial = initial_;
  r.front = front_;
  r.snapshots = {sandSnapshot(SnapshotKind::first, first_time_, first_),
                 sandSnapshot(SnapshotKind::last, front_.back().time, last_)};
  r.speeds = speeds_;
  r.profile = radialProfile(last_, initial_.axis, initial_.floor_z, dp, dp);

  r.runout = front_.back().radius;
  // R_i / 4: the summit region of the deposit (see profile.h).
  r.deposit_height =
      depositHeight(last_, initial_.axis, initial_.floor_z, dp, 0.25 * initial_.radius);
  const RestState rest = restOf(speeds_, r.rest_speed, rest_hold_);
  r.stop_time = rest.reached ? rest.since - first_time_ : std::nan("");
  r.at_rest = rest.at_rest;
  r.checks = checks_->result();
  r.final_max_speed =
      last_.speed.empty() ? 0.0 : *std::max_element(last_.speed.begin(), last_.speed.end());

  r.runout_reference = lube2004::runout(initial_.radius, initial_.aspect_ratio);
  const lube2004::HeightReference h = lube2004::depositHeight(initial_.radius, initial_.height);
  r.deposit_height_reference = h.height;
  r.deposit_height_reference_secondary = h.secondary_source;
  r.stop_time_reference = lube2004::stopTime(initial_.height, r.gravity);
  return r;
}

}  // namespace scree::post
