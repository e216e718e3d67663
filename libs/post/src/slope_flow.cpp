// SPDX-License-Identifier: Apache-2.0
#include "scree/post/slope_flow.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "scree/core/error.h"
#include "scree/post/front.h"

namespace scree::post {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// h is the height above post.surface where the case gives one, normal to the local surface.
std::vector<SlopePoint> sandInSlopeFrame(const SandPoints& sand, const SlopeSetup& setup) {
  std::vector<SlopePoint> out(sand.size());
  for (std::size_t i = 0; i < sand.size(); ++i) {
    const Vec3 l = setup.basis.local({sand.x[i], sand.y[i], sand.z[i]});
    const double h = heightAboveSurface(setup.surface, l[0], l[2]);
    out[i] = {l[0], l[1], h, sand.mass[i], sand.speed[i], -1};
  }
  return out;
}

double frontOf(const std::vector<SlopePoint>& sand, double dp, bool moving_only, double rest) {
  std::vector<double> s, m;
  for (const SlopePoint& p : sand)
    if (!moving_only || p.speed > rest) {
      s.push_back(p.s);
      m.push_back(p.mass);
    }
  return downslopePercentile(s, m, kFrontMassFraction) + 0.5 * dp;
}

}  // namespace

FlowSnapshot SlopeFlowAnalysis::flowSnapshot(SnapshotKind kind, double time, const SandPoints& sand,
                                             const std::vector<SlopePoint>& obstacles) const {
  FlowSnapshot out{kind, time, {}};
  out.points.reserve(sand.size() + obstacles.size());
  for (std::size_t i = 0; i < sand.size(); ++i) {
    const Vec3 l = setup_.basis.local({sand.x[i], sand.y[i], sand.z[i]});
    out.points.push_back({l[0], l[1], l[2], sand.speed[i], -1});
  }
  // An obstacle's h is its normal coordinate n already (walls are not measured from the surface).
  for (const SlopePoint& p : obstacles) out.points.push_back({p.s, p.t, p.h, 0, p.wall});
  return out;
}

std::vector<double> regionMasses(const SandPoints& sand, const std::vector<Region>& regions) {
  std::vector<double> out(regions.size(), 0.0);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const Region& g = regions[r];
    for (std::size_t i = 0; i < sand.size(); ++i)
      if (sand.x[i] >= g.min[0] && sand.x[i] < g.max[0] && sand.y[i] >= g.min[1] &&
          sand.y[i] < g.max[1] && sand.z[i] >= g.min[2] && sand.z[i] < g.max[2])
        out[r] += sand.mass[i];
  }
  return out;
}

double downslopePercentile(const std::vector<double>& s, const std::vector<double>& mass,
                           double fraction) {
  if (!(fraction > 0 && fraction <= 1))
    throw Error("mass fraction " + std::to_string(fraction) + " is outside (0, 1]");
  if (s.empty()) return kNaN;
  std::vector<std::size_t> order(s.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s[a] < s[b]; });
  const double total = std::accumulate(mass.begin(), mass.end(), 0.0);
  if (!(total > 0)) return kNaN;
  const double target = fraction * total * (1 - 1e-12);  // as massPercentileRadius
  double held = 0;
  for (std::size_t k : order) {
    held += mass[k];
    if (held >= target) return s[k];
  }
  return s[order.back()];
}

void SlopeFlowAnalysis::addFrame(double time, const RunParameters& params,
                                 const ParticleSet& particles, const std::string& where) {
  SandPoints sand = sandPoints(particles, where);
  if (sand.size() == 0) throw Error(where + ": the frame holds no sand (kind 0) particles");
  const double dp = params.particle_spacing;
  if (!(dp > 0)) throw Error(where + ": particle spacing must be positive");
  const bool first = front_.empty();
  if (first) {
    params_ = params;
    first_time_ = time;
    particles_sand_ = sand.size();
    released_mass_ = sand.totalMass();
    has_pressure_ = particles.hasField(field::kPressure);
    if (particles.hasField(field::kNormal)) normals_source_ = "frames";
    const bool normals = particles.hasField(field::kNormal) ||
                         (!scene_normals_.empty() && particles.hasField(field::kId));
    if (!normals) normals_source_.clear();
    has_wall_force_ = particles.hasField(field::kWallForce);
    has_force_fields_ = has_wall_force_ || (has_pressure_ && normals);
    for (std::size_t k = 0; k < setup_.obstacles.size(); ++k) {
      ObstacleResult o;
      o.name = setup_.obstacles[k];
      o.wall = setup_.obstacle_ids[k];
      o.loads = loadTrace(loads_, o.name);
      // The face map of the frame nearest the peak load, or of the largest frame force.
      const std::size_t peak = peakRow(o.loads.force);
      face_target_.push_back(peak < o.loads.time.size() ? o.loads.time[peak] : kNaN);
      face_best_.push_back(std::numeric_limits<double>::infinity());
      obstacles_.push_back(std::move(o));
    }
    overtopped_.resize(obstacles_.size());
    peak_target_ = kNaN;
    peak_best_ = std::numeric_limits<double>::infinity();
    double top = -1;
    for (const ObstacleResult& o : obstacles_) {
      const std::size_t k = peakRow(o.loads.force);
      if (k >= o.loads.force.size()) continue;
      const Vec3& f = o.loads.force[k];
      if (std::hypot(f[0], f[1], f[2]) > top) {
        top = std::hypot(f[0], f[1], f[2]);
        peak_target_ = o.loads.time[k];
      }
    }
    for (const Section& s : setup_.sections) sections_.push_back({s, 0, {}});
    section_gap_.assign(sections_.size(), std::numeric_limits<double>::infinity());
  }
  if (!obstacles_.empty() && !particles.hasField(field::kWallId))
    throw Error(where +
                ": the particles have no 'wall_id' field, which the obstacle metrics "
                "(post.obstacles) need");

  std::vector<SlopePoint> local = sandInSlopeFrame(sand, setup_);
  SlopeFrontSample f;
  f.time = time;
  f.front = frontOf(local, dp, false, params_.rest_speed);
  f.front_moving = frontOf(local, dp, true, params_.rest_speed);
  double moving = 0, total = 0;
  for (const SlopePoint& p : local) {
    total += p.mass;
    if (p.speed > params_.rest_speed) moving += p.mass;
  }
  f.moving_fraction = total > 0 ? moving / total : 0;
  f.speed_p99 = speedPercentile(sand.speed, sand.mass, kRestPercentile);
  front_.push_back(f);
  if (!checks_) checks_.emplace(params_.gravity, dp);
  checks_->addFrame(time, sand);

  // The obstacles' particles, and the pressure force on each.
  std::vector<SlopePoint> walls;
  std::vector<std::vector<SlopePoint>> raised(obstacles_.size());  // h above the surface
  std::vector<std::vector<FaceParticle>> face(obstacles_.size());
  std::vector<Vec3> force(obstacles_.size(), Vec3{0, 0, 0});
  std::vector<double> peak(obstacles_.size(), 0.0);
  if (!obstacles_.empty()) {
    const auto kind = particles.i32(field::kKind);
    const auto wid = particles.i32(field::kWallId);
    const auto px = particles.f64(field::kPosition, 0), py = particles.f64(field::kPosition, 1),
               pz = particles.f64(field::kPosition, 2);
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if (kind[i] != kWall) continue;
      const auto it = std::find(setup_.obstacle_ids.begin(), setup_.obstacle_ids.end(), wid[i]);
      if (it == setup_.obstacle_ids.end()) continue;
      const auto k = static_cast<std::size_t>(it - setup_.obstacle_ids.begin());
      const Vec3 l = setup_.basis.local({px[i], py[i], pz[i]});
      walls.push_back({l[0], l[1], l[2], 0, 0, wid[i]});
      const double h = heightAboveSurface(setup_.surface, l[0], l[2]);
      raised[k].push_back({l[0], l[1], h, 0, 0, wid[i]});
      if (has_wall_force_) {
        if (!particles.hasField(field::kWallForce))
          throw Error(where + ": the frame has no 'wall_force' field, which the first frame had");
        Vec3 wf{0, 0, 0};
        for (int c = 0; c < 3; ++c) wf[c] = particles.f64(field::kWallForce, c)[i];
        for (int c = 0; c < 3; ++c) force[k][c] += wf[c];
        const Vec3& d = setup_.basis.down;
        face[k].push_back({l[0], l[1], h, wf[0] * d[0] + wf[1] * d[1] + wf[2] * d[2]});
      }
      if (!has_pressure_) continue;
      const double p = particles.f64(field::kPressure)[i];
      peak[k] = std::max(peak[k], p);
      if (has_wall_force_ || !has_force_fields_ || !(p > 0)) continue;
      Vec3 n{0, 0, 0};
      if (particles.hasField(field::kNormal)) {
        for (int c = 0; c < 3; ++c) n[c] = particles.f64(field::kNormal, c)[i];
      } else {
        const auto found = scene_normals_.find(particles.i32(field::kId)[i]);
        if (found == scene_normals_.end())
          throw Error(where + ": wall particle id " + std::to_string(particles.i32(field::kId)[i]) +
                      " is not in the scene file (" + normals_source_ +
                      "): the scene does not match the frames");
        n = found->second;
      }
      for (int c = 0; c < 3; ++c) force[k][c] -= p * dp * dp * n[c];
    }
  }
  const bool timed_sections =
      std::any_of(sections_.begin(), sections_.end(),
                  [](const SectionResult& s) { return s.section.time.has_value(); });
  if (!obstacles_.empty() || timed_sections) {
    const HeightMap map = heightMap(local, walls, dp, setup_.cell);
    for (std::size_t k = 0; k < obstacles_.size(); ++k) {
      std::vector<SlopePoint> mine;
      for (const SlopePoint& w : walls)
        if (w.wall == obstacles_[k].wall) mine.push_back(w);
      ObstacleSample o;
      o.time = time;
      o.footprint = footprint(mine, dp);
      o.vacuum = vacuum(map, o.footprint);
      o.upstream = upstreamFlow(map, local, o.footprint, setup_.upstream_distance,
                                setup_.shock_factor, setup_.gravity, setup_.slope_angle);
      o.force = force[k];
      o.peak_pressure = peak[k];
      ObstacleResult& ob = obstacles_[k];
      if (first) ob.top = obstacleTop(raised[k], dp);
      o.flow_depth = flowDepthAtFace(map, o.footprint);
      o.mass_above = massAboveTop(local, o.footprint, ob.top);
      if (has_wall_force_) {
        FaceMap fm = faceMap(face[k], dp);
        o.face_pressure = fm.max_pressure;
        // Nearest the peak load's time, or (no loads.csv) the largest force so far.
        const double magnitude = std::hypot(force[k][0], force[k][1], force[k][2]);
        const double score =
            std::isnan(face_target_[k]) ? -magnitude : std::abs(time - face_target_[k]);
        if (score < face_best_[k]) {
          face_best_[k] = score;
          ob.face = std::move(fm);
          ob.face_time = time;
        }
      }
      ob.series.push_back(o);
    }
    if (particles.hasField(field::kId)) countOvertopping(particles, local);
    // The frame at the peak load, for the pictures of the flow.
    if (has_force_fields_ || !std::isnan(peak_target_)) {
      double largest = 0;
      for (const Vec3& g : force) largest = std::max(largest, std::hypot(g[0], g[1], g[2]));
      const double score = std::isnan(peak_target_) ? -largest : std::abs(time - peak_target_);
      if (score < peak_best_) {
        peak_best_ = score;
        peak_snapshot_ = flowSnapshot(SnapshotKind::peak_load, time, sand, walls);
      }
    }
    for (std::size_t k = 0; k < sections_.size(); ++k) {
      if (!sections_[k].section.time) continue;
      const double gap = std::abs(time - *sections_[k].section.time);
      if (gap < section_gap_[k]) {
        section_gap_[k] = gap;
        sections_[k].time = time;
        sections_[k].samples = crossSection(map, sections_[k].section.at);
      }
    }
  }
  const std::size_t index = front_.size() - 1;
  for (ViewRequest& v : views_) {
    const bool take = v.by_time ? !v.kept || std::abs(time - v.time) < v.gap : index == v.index;
    if (!take) continue;
    v.kept = true;
    v.gap = std::abs(time - v.time);
    v.snapshot = {time, local, walls};
  }
  last_ = std::move(sand);
  last_sand_ = std::move(local);
  last_obstacles_ = std::move(walls);
}

void SlopeFlowAnalysis::countOvertopping(const ParticleSet& particles,
                                         const std::vector<SlopePoint>& sand) {
  if (obstacles_.empty()) return;
  const auto kind = particles.i32(field::kKind);
  const auto id = particles.i32(field::kId);
  std::unordered_map<std::int32_t, SlopePoint> now;
  now.reserve(sand.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < particles.size() && n < sand.size(); ++i) {
    if (kind[i] != kSand) continue;
    const SlopePoint& p = sand[n++];
    now.emplace(id[i], p);
    const auto before = previous_sand_.find(id[i]);
    if (before == previous_sand_.end()) continue;
    for (std::size_t k = 0; k < obstacles_.size(); ++k) {
      ObstacleResult& o = obstacles_[k];
      if (overtopped_[k].contains(id[i]) ||
          !passesOver(before->second, p, o.series.back().footprint, o.top))
        continue;
      overtopped_[k].insert(id[i]);
      o.overtopped_mass += p.mass;
    }
  }
  previous_sand_ = std::move(now);
}

void SlopeFlowAnalysis::setLoads(const io::LoadSeries& loads, const std::string& source) {
  loads_ = loads;
  loads_file_ = source;
}

void SlopeFlowAnalysis::setWallNormals(const ParticleSet& scene, const std::string& source) {
  if (!scene.hasField(field::kId) || !scene.hasField(field::kNormal) ||
      !scene.hasField(field::kKind) || !scene.hasField(field::kWallId))
    throw Error(source + ": the scene has no id, kind, wall_id or normal field");
  const auto kind = scene.i32(field::kKind), wid = scene.i32(field::kWallId),
             id = scene.i32(field::kId);
  for (std::size_t i = 0; i < scene.size(); ++i)
    if (kind[i] == kWall && std::find(setup_.obstacle_ids.begin(), setup_.obstacle_ids.end(),
                                      wid[i]) != setup_.obstacle_ids.end())
      scene_normals_[id[i]] = {scene.f64(field::kNormal, 0)[i], scene.f64(field::kNormal, 1)[i],
                               scene.f64(field::kNormal, 2)[i]};
  normals_source_ = "scene file " + source;
}

void SlopeFlowAnalysis::setViews(const std::vector<double>& times, std::size_t frames_total) {
  views_.clear();
  for (double t : times) {
    ViewRequest v;
    v.by_time = true;
    v.time = t;
    views_.push_back(v);
  }
  if (!times.empty() || frames_total == 0) return;
  const std::size_t n = std::min(kDefaultViews, frames_total);
  for (std::size_t k = 0; k < n; ++k) {
    ViewRequest v;
    // Rounded to the nearest frame; n <= frames_total keeps them distinct.
    v.index = n == 1 ? frames_total - 1 : (k * (frames_total - 1) + (n - 1) / 2) / (n - 1);
    views_.push_back(v);
  }
}

SlopeFlowResult SlopeFlowAnalysis::finish() const {
  if (front_.empty()) throw Error("no frames: nothing to measure");
  const double dp = params_.particle_spacing;
  SlopeFlowResult r;
  r.params = params_;
  r.case_name = params_.case_name;
  r.case_hash = params_.case_hash;
  r.frames = front_.size();
  r.particles_sand = particles_sand_;
  r.particle_spacing = dp;
  r.rest_speed = params_.rest_speed;
  r.first_time = first_time_;
  r.setup = setup_;
  r.has_force_fields = has_force_fields_;
  r.has_pressure = has_pressure_;
  r.normals_source = has_force_fields_ && !has_wall_force_ ? normals_source_ : std::string();
  r.force_from_pairs = has_wall_force_;
  r.loads_file = loads_file_;
  r.load_interval =
      params_.load_interval >= 0 ? params_.load_interval : params_.output_interval / 100;
  r.front = front_;
  r.runout = front_.back().front;
  r.rest_hold = rest_hold_;
  std::vector<RestSample> speeds;
  for (const SlopeFrontSample& f : front_) speeds.push_back({f.time, f.speed_p99});
  const RestState rest = restOf(speeds, r.rest_speed, rest_hold_);
  r.stop_time = rest.reached ? rest.since - first_time_ : std::nan("");
  r.at_rest = rest.at_rest;
  r.checks = checks_->result();
  r.final_max_speed =
      last_.speed.empty() ? 0.0 : *std::max_element(last_.speed.begin(), last_.speed.end());
  r.total_mass = released_mass_;
  r.removed_mass = std::max(0.0, released_mass_ - last_.totalMass());

  r.deposit = heightMap(last_sand_, last_obstacles_, dp, setup_.cell);
  for (std::size_t c = 0; c < r.deposit.height.size(); ++c)
    if (r.deposit.sand[c] > 0)
      r.deposit_max_height = std::max(r.deposit_max_height, r.deposit.height[c]);
  r.sections = sections_;
  for (SectionResult& s : r.sections)
    if (!s.section.time) {
      s.time = front_.back().time;
      s.samples = crossSection(r.deposit, s.section.at);
    }

  r.region_mass = regionMasses(last_, setup_.regions);
  double a1 = kNaN, a2 = kNaN;
  for (std::size_t g = 0; g < setup_.regions.size(); ++g) {
    if (setup_.regions[g].name == "area1") a1 = r.region_mass[g];
    if (setup_.regions[g].name == "area2") a2 = r.region_mass[g];
  }
  r.efficiency_percent = r.total_mass > 0 ? (a1 + a2) / r.total_mass * 100 : kNaN;

  for (const ViewRequest& v : views_)
    if (v.kept && std::none_of(r.views.begin(), r.views.end(),
                               [&](const ViewSnapshot& w) { return w.time == v.snapshot.time; }))
      r.views.push_back(v.snapshot);
  std::sort(r.views.begin(), r.views.end(),
            [](const ViewSnapshot& a, const ViewSnapshot& b) { return a.time < b.time; });
  if (peak_snapshot_) r.snapshots.push_back(*peak_snapshot_);
  r.snapshots.push_back(
      flowSnapshot(SnapshotKind::last, front_.back().time, last_, last_obstacles_));
  r.obstacles = obstacles_;
  for (ObstacleResult& o : r.obstacles) {
    o.snapshot = o.series.size() - 1;
    if (setup_.snapshot_time) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < o.series.size(); ++i) {
        const double gap = std::abs(o.series[i].time - *setup_.snapshot_time);
        if (gap < best) {
          best = gap;
          o.snapshot = i;
        }
      }
    }
  }
  return r;
}

}  // namespace scree::post
