// SPDX-License-Identifier: Apache-2.0
#include "scree/post/generic.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "report_json.h"
#include "scree/core/error.h"
#include "scree/post/charts.h"
#include "scree/post/report_page.h"
#include "scree/post/sand.h"
#include "scree/post/scene_kind.h"

namespace scree::post {
namespace {

using V3 = std::array<double, 3>;

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 minus(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

std::string num(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

}  // namespace

MotionSample motionOf(double time, const ParticleSet& particles, const V3& g, double rest_speed,
                      const std::string& where) {
  const SandPoints sand = sandPoints(particles, where);
  if (sand.size() == 0) throw Error(where + ": the frame holds no sand (kind 0) particles");
  MotionSample m;
  m.time = time;
  double moving = 0, speed_sum = 0;
  for (std::size_t i = 0; i < sand.size(); ++i) {
    const double w = sand.mass[i];
    m.mass += w;
    m.centre[0] += w * sand.x[i];
    m.centre[1] += w * sand.y[i];
    m.centre[2] += w * sand.z[i];
    const double v = sand.speed.empty() ? 0.0 : sand.speed[i];
    m.max_speed = std::max(m.max_speed, v);
    speed_sum += w * v;
    if (v > rest_speed) moving += w;
  }
  if (!(m.mass > 0)) throw Error(where + ": the sand has no mass");
  for (double& c : m.centre) c /= m.mass;
  m.mean_speed = speed_sum / m.mass;
  m.moving_fraction = moving / m.mass;
  m.speed_p99 =
      speedPercentile(sand.speed.empty() ? std::vector<double>(sand.size(), 0.0) : sand.speed,
                      sand.mass, kRestPercentile);
  // Spread normal to gravity: |r|^2 - (r.g)^2 / |g|^2 about the centre (all of |r|^2 when
  // there is no gravity).
  const double gg = dot(g, g);
  double sum = 0;
  for (std::size_t i = 0; i < sand.size(); ++i) {
    const V3 r = minus({sand.x[i], sand.y[i], sand.z[i]}, m.centre);
    const double along = gg > 0 ? dot(r, g) * dot(r, g) / gg : 0.0;
    sum += sand.mass[i] * std::max(0.0, dot(r, r) - along);
  }
  m.spread = std::sqrt(sum / m.mass);
  return m;
}

void GenericAnalysis::addFrame(double time, const RunParameters& params,
                               const ParticleSet& particles, const std::string& where) {
  if (series_.empty()) params_ = params;
  series_.push_back(motionOf(time, particles, params_.gravity, params_.rest_speed, where));
  const SandPoints sand = sandPoints(particles, where);
  if (series_.size() == 1) particles_sand_ = sand.size();
  if (!checks_) checks_.emplace(params_.gravity, params_.particle_spacing);
  checks_->addFrame(time, sand);
}

GenericResult GenericAnalysis::finish(const std::string& scene_reason) const {
  if (series_.empty()) throw Error("no frames: nothing to measure");
  GenericResult r;
  r.params = params_;
  r.case_name = params_.case_name;
  r.case_hash = params_.case_hash;
  r.scene_reason = scene_reason;
  r.frames = series_.size();
  r.particles_sand = particles_sand_;
  r.particle_spacing = params_.particle_spacing;
  r.rest_speed = params_.rest_speed;
  r.gravity = params_.gravity;
  r.series = series_;
  const MotionSample &first = series_.front(), &last = series_.back();
  r.total_mass = first.mass;
  r.removed_mass = std::max(0.0, first.mass - last.mass);
  const V3 d = minus(last.centre, first.centre);
  r.travel = std::sqrt(dot(d, d));
  const double gm = std::sqrt(dot(r.gravity, r.gravity));
  r.drop = gm > 0 ? dot(d, r.gravity) / gm : 0.0;
  for (const MotionSample& m : series_) r.max_speed = std::max(r.max_speed, m.max_speed);
  r.final_at_rest = last.max_speed < r.rest_speed;
  r.rest_hold = rest_hold_;
  std::vector<RestSample> speeds;
  for (const MotionSample& m : series_) speeds.push_back({m.time, m.speed_p99});
  const RestState rest = restOf(speeds, r.rest_speed, rest_hold_);
  r.at_rest = rest.at_rest;
  r.checks = checks_->result();
  r.stop_time = rest.reached ? rest.since - first.time : std::nan("");
  return r;
}

std::string motionCsv(const GenericResult& r) {
  using M = MetricId;
  constexpr M kColumns[] = {M::motion_time_s,
                            M::motion_sand_mass_kg,
                            M::motion_centre_x_m,
                            M::motion_centre_y_m,
                            M::motion_centre_z_m,
                            M::motion_travel_m,
                            M::motion_drop_m,
                            M::motion_spread_m,
                            M::motion_max_speed_m_s,
                            M::motion_mean_speed_m_s,
                            M::motion_moving_mass_fraction,
                            M::motion_speed_p99_m_s};
  std::string s = csvHeader(kColumns) + "\n";
  const double gm = std::sqrt(dot(r.gravity, r.gravity));
  for (const MotionSample& m : r.series) {
    const V3 d = minus(m.centre, r.series.front().centre);
    const double drop = gm > 0 ? dot(d, r.gravity) / gm : 0.0;
    for (double x : {m.time, m.mass, m.centre[0], m.centre[1], m.centre[2], std::sqrt(dot(d, d)),
                     drop, m.spread, m.max_speed, m.mean_speed})
      s += num("%.10g", x) + ",";
    s += num("%.10g", m.moving_fraction) + "," + num("%.10g", m.speed_p99) + "\n";
  }
  return s;
}

std::string genericReportJson(const GenericResult& r, const std::vector<std::string>& files) {
  using M = MetricId;
  const MotionSample &first = r.series.front(), &last = r.series.back();
  const auto text = [](M id) { return Json(metric(id).definition); };
  ReportObject j(ReportKind::generic, Place::report);
  setReportHeader(j, ReportKind::generic, r.scene_reason, r.case_name, r.case_hash);
  j.set(M::generic_reference, nullptr);
  j.set(M::particles_sand, r.particles_sand);
  j.set(M::slope_total_sand_mass_kg, r.total_mass);
  j.set(M::slope_sand_mass_removed_kg, r.removed_mass);
  j.set(M::frames, r.frames);
  j.set(M::first_frame_time_s, first.time);
  j.set(M::last_frame_time_s, last.time);
  j.set(M::particle_spacing_m, jsonNumber(r.particle_spacing));
  j.set(M::gravity_m_s2, std::sqrt(dot(r.gravity, r.gravity)));
  j.set(M::centre_of_mass_start_m, first.centre);
  j.set(M::centre_of_mass_end_m, last.centre);
  j.set(M::centre_of_mass_travel_m, r.travel);
  j.set(M::centre_of_mass_drop_m, r.drop);
  j.set(M::centre_of_mass_definition, text(M::centre_of_mass_definition));
  j.set(M::spread_start_m, first.spread);
  j.set(M::spread_end_m, last.spread);
  j.set(M::spread_definition, text(M::spread_definition));
  j.set(M::max_sand_speed_m_s, r.max_speed);
  j.set(M::final_max_sand_speed_m_s, last.max_speed);
  j.set(M::final_mean_sand_speed_m_s, last.mean_speed);
  j.set(M::final_moving_mass_fraction, last.moving_fraction);
  j.set(M::rest_speed_m_s, r.rest_speed);
  j.set(M::final_at_rest, r.final_at_rest);
  setPhysicsChecks(j, r.checks);
  j.set(M::stop_time_s, jsonNumber(r.stop_time));
  j.set(M::stop_time_definition, text(M::stop_time_definition));
  j.set(M::at_rest, r.at_rest);
  j.set(M::rest_hold_s, r.rest_hold);
  j.set(M::rest_percentile, kRestPercentile);
  j.set(M::final_speed_p99_m_s, jsonNumber(last.speed_p99));
  j.set(M::files, files);
  setInputs(j, r.params);
  return j.json().dump(2) + "\n";
}

std::string genericSummaryText(const GenericResult& r) {
  const MotionSample &first = r.series.front(), &last = r.series.back();
  std::string s = "generic report (no reference), case '" + r.case_name +
                  "': " + std::to_string(r.particles_sand) + " sand particles, " +
                  std::to_string(r.frames) + " frames, t = " + num("%.4g", first.time) + " .. " +
                  num("%.4g", last.time) + " s\n";
  s += "  centre of mass: travel " + num("%.4g", r.travel) + " m, drop " + num("%.4g", r.drop) +
       " m; spread " + num("%.4g", first.spread) + " -> " + num("%.4g", last.spread) + " m\n";
  s += "  sand mass " + num("%.5g", r.total_mass) + " kg (" + num("%.3g", r.removed_mass) +
       " kg left the domain); top speed " + num("%.3g", r.max_speed) + " m/s, last frame " +
       num("%.3g", last.max_speed) + " m/s: " +
       (r.at_rest ? "at rest from t = " + num("%.4g", r.stop_time) + " s"
                  : std::string("not at rest")) +
       "\n";
  return s;
}

WrittenReport writeGenericReport(const GenericResult& r, const std::string& outdir) {
  ReportDraft draft;
  draft.kind = ReportKind::generic;
  draft.files = {{kMotionCsv, motionCsv(r)}};
  draft.report_json = [&r](const std::vector<std::string>& files) {
    return genericReportJson(r, files);
  };
  if (!r.at_rest)
    draft.warnings.push_back("the sand was not at rest at the last frame (99th-percentile speed " +
                             num("%.3g", r.series.back().speed_p99) + " m/s, rest below " +
                             num("%.3g", r.rest_speed) + " m/s for " + num("%.3g", r.rest_hold) +
                             " s): the final position is not a deposit; run longer");
  return writeReport(draft, outdir, "", kSystemPython);
}

}  // namespace scree::post
