// SPDX-License-Identifier: Apache-2.0
#include "scree/post/slope_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "report_json.h"
#include "scree/post/front.h"
#include "scree/post/report_page.h"

namespace scree::post {
namespace {

std::string num(double x) {
  if (!std::isfinite(x)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

Json jnum(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }
Json jvec(const Vec3& v) { return Json::array({v[0], v[1], v[2]}); }

// x / scale, or NaN when no scale was asked for.
double over(double x, double scale) { return scale > 0 ? x / scale : std::nan(""); }

struct Scales {
  double length = 0, speed = 0, time = 0;  // 0: not asked for
};
Scales scales(const SlopeFlowResult& r) {
  Scales s;
  const double d = r.setup.scale_length, g = r.setup.gravity;
  if (d > 0) {
    s.length = d;
    if (g > 0) {
      s.speed = std::sqrt(g * d);
      s.time = std::sqrt(d / g);
    }
  }
  return s;
}

// The outline of a world box seen on the slope plane: the convex hull of its eight corners'
// (s, t), counter-clockwise (Andrew's monotone chain).
std::vector<std::array<double, 2>> outline(const Region& g, const SlopeBasis& b) {
  std::vector<std::array<double, 2>> p;
  for (int c = 0; c < 8; ++c) {
    const Vec3 w{c & 1 ? g.max[0] : g.min[0], c & 2 ? g.max[1] : g.min[1],
                 c & 4 ? g.max[2] : g.min[2]};
    const Vec3 l = b.local(w);
    p.push_back({l[0], l[1]});
  }
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  const auto turn = [](const auto& o, const auto& a, const auto& c) {
    return (a[0] - o[0]) * (c[1] - o[1]) - (a[1] - o[1]) * (c[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 1e-15) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lo = k + 1; i-- > 0;) {
    while (k >= lo && turn(h[k - 2], h[k - 1], p[i]) <= 1e-15) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double magnitude(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
double along(const Vec3& v, const Vec3& u) { return v[0] * u[0] + v[1] * u[1] + v[2] * u[2]; }

// The peaks of one obstacle over the run: the force from loads.csv where the run wrote it,
// else from the frames; the face pressure, flow depth and sand above the top from the frames.
struct ObstaclePeaks {
  double force = NAN, force_time = NAN, downslope = NAN;
  std::string source;  // "loads.csv", "frames" or "" (no force)
  double area = NAN, face_pressure = NAN, face_pressure_time = NAN;
  double flow_depth = 0, flow_depth_time = NAN, mass_above = 0;
};
ObstaclePeaks obstaclePeaks(const SlopeFlowResult& r, const ObstacleResult& ob) {
  ObstaclePeaks p;
  const Vec3& down = r.setup.basis.down;
  const auto peakOf = [&](const std::vector<double>& time, const std::vector<Vec3>& force) {
    const std::size_t k = peakRow(force);
    if (k >= force.size()) return;
    p.force = magnitude(force[k]);
    p.force_time = time[k];
    p.downslope = -INFINITY;
    for (const Vec3& f : force) p.downslope = std::max(p.downslope, along(f, down));
  };
  if (!ob.loads.time.empty()) {
    peakOf(ob.loads.time, ob.loads.force);
    p.source = "loads.csv";
  } else if (r.has_force_fields) {
    std::vector<double> time;
    std::vector<Vec3> force;
    for (const ObstacleSample& x : ob.series) {
      time.push_back(x.time);
      force.push_back(x.force);
    }
    peakOf(time, force);
    p.source = "frames";
  }
  if (r.force_from_pairs) {
    if (ob.face.area > 0) p.area = ob.face.area;
    for (const ObstacleSample& x : ob.series)
      if (!(x.face_pressure <= p.face_pressure)) {  // the first frame, or a higher one
        p.face_pressure = x.face_pressure;
        p.face_pressure_time = x.time;
      }
  }
  for (const ObstacleSample& x : ob.series) {
    if (std::isnan(p.flow_depth_time) || x.flow_depth > p.flow_depth) {
      p.flow_depth = x.flow_depth;
      p.flow_depth_time = x.time;
    }
    p.mass_above = std::max(p.mass_above, x.mass_above);
  }
  return p;
}

}  // namespace

std::string sectionFileName(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) c = '_';
  return "section_" + s + ".csv";
}

std::string slopeFrontCsv(const SlopeFlowResult& r) {
  const Scales k = scales(r);
  using M = MetricId;
  constexpr M kColumns[] = {M::front_time_s, M::front_m, M::front_moving_m,
                            M::front_moving_mass_fraction, M::front_speed_p99_m_s};
  constexpr M kScaled[] = {M::front_time_s,        M::front_m,
                           M::front_moving_m,      M::front_moving_mass_fraction,
                           M::front_speed_p99_m_s, M::front_time_scaled,
                           M::front_scaled};
  std::string s = (k.length > 0 ? csvHeader(kScaled) : csvHeader(kColumns)) + "\n";
  for (const SlopeFrontSample& f : r.front) {
    s += num(f.time) + "," + num(f.front) + "," + num(f.front_moving) + "," +
         num(f.moving_fraction) + "," + num(f.speed_p99);
    if (k.length > 0)
      s += "," + num(over(f.time - r.first_time, k.time)) + "," + num(over(f.front, k.length));
    s += "\n";
  }
  return s;
}

std::string heightMapCsv(const SlopeFlowResult& r) {
  const HeightMap& m = r.deposit;
  using M = MetricId;
  constexpr M kColumns[] = {M::map_s_m,
                            M::map_t_m,
                            M::map_x_m,
                            M::map_y_m,
                            M::map_z_m,
                            M::map_height_m,
                            M::map_sand_particles,
                            M::map_obstacle};
  std::string s = csvHeader(kColumns) + "\n";
  for (std::size_t i = 0; i < m.ni; ++i)
    for (std::size_t j = 0; j < m.nj; ++j) {
      const std::size_t c = m.at(i, j);
      const Vec3 w = r.setup.basis.world(m.sCentre(i), m.tCentre(j),
                                         surfaceLevel(r.setup.surface, m.sCentre(i)));
      std::string wall;
      for (const ObstacleResult& o : r.obstacles)
        if (o.wall == m.wall[c]) wall = o.name;
      s += num(m.sCentre(i)) + "," + num(m.tCentre(j)) + "," + num(w[0]) + "," + num(w[1]) + "," +
           num(w[2]) + "," + num(m.height[c]) + "," + std::to_string(m.sand[c]) + "," + wall + "\n";
    }
  return s;
}

std::string sectionCsv(const SlopeFlowResult& r, const SectionResult& sec) {
  const Scales k = scales(r);
  using M = MetricId;
  constexpr M kColumns[] = {M::section_t_m, M::section_height_m};
  constexpr M kScaled[] = {M::section_t_m, M::section_height_m, M::section_t_scaled,
                           M::section_height_scaled};
  std::string s = (k.length > 0 ? csvHeader(kScaled) : csvHeader(kColumns)) + "\n";
  for (const SectionSample& x : sec.samples) {
    s += num(x.t) + "," + num(x.height);
    if (k.length > 0) s += "," + num(x.t / k.length) + "," + num(x.height / k.length);
    s += "\n";
  }
  return s;
}

std::string obstaclesCsv(const SlopeFlowResult& r) {
  using M = MetricId;
  constexpr M kColumns[] = {M::obstacles_time_s,
                            M::obstacles_obstacle,
                            M::obstacles_vacuum_area_m2,
                            M::obstacles_vacuum_length_m,
                            M::obstacles_vacuum_regions,
                            M::obstacles_standoff_m,
                            M::obstacles_upstream_depth_m,
                            M::obstacles_upstream_speed_m_s,
                            M::obstacles_froude_number,
                            M::obstacles_force_x_N,
                            M::obstacles_force_y_N,
                            M::obstacles_force_z_N,
                            M::obstacles_force_downslope_N,
                            M::obstacles_force_normal_N,
                            M::obstacles_peak_pressure_Pa,
                            M::obstacles_vacuum_open,
                            M::obstacles_flow_depth_m,
                            M::obstacles_mass_above_top_kg,
                            M::obstacles_face_pressure_Pa};
  std::string s = csvHeader(kColumns) + "\n";
  const SlopeBasis& b = r.setup.basis;
  for (std::size_t f = 0; f < r.frames; ++f)
    for (const ObstacleResult& o : r.obstacles) {
      if (f >= o.series.size()) continue;
      const ObstacleSample& x = o.series[f];
      const double nan = std::nan("");
      const bool force = r.has_force_fields;
      s += num(x.time) + "," + o.name + "," + num(x.vacuum.area) + "," + num(x.vacuum.length) +
           "," + std::to_string(x.vacuum.regions) + "," +
           num(x.upstream.shock ? x.upstream.standoff : nan) + "," + num(x.upstream.depth) + "," +
           num(x.upstream.speed) + "," + num(x.upstream.depth > 0 ? x.upstream.froude : nan);
      for (int c = 0; c < 3; ++c) s += "," + num(force ? x.force[c] : nan);
      s += "," + num(force ? along(x.force, b.down) : nan) + "," +
           num(force ? along(x.force, b.normal) : nan) + "," +
           num(r.has_pressure ? x.peak_pressure : nan) + "," + (x.vacuum.open ? "1" : "0") + "," +
           num(x.flow_depth) + "," + num(x.mass_above) + "," +
           num(r.force_from_pairs ? x.face_pressure : nan) + "\n";
    }
  return s;
}

std::string obstacleLoadsCsv(const SlopeFlowResult& r) {
  using M = MetricId;
  constexpr M kColumns[] = {
      M::loads_time_s,         M::loads_obstacle,          M::loads_force_x_N,
      M::loads_force_y_N,      M::loads_force_z_N,         M::loads_force_downslope_N,
      M::loads_force_normal_N, M::loads_force_magnitude_N, M::loads_mean_face_pressure_Pa};
  std::string s = csvHeader(kColumns) + "\n";
  const SlopeBasis& b = r.setup.basis;
  std::size_t rows = 0;
  for (const ObstacleResult& o : r.obstacles) rows = std::max(rows, o.loads.time.size());
  for (std::size_t k = 0; k < rows; ++k)
    for (const ObstacleResult& o : r.obstacles) {
      if (k >= o.loads.time.size()) continue;
      const Vec3& f = o.loads.force[k];
      s += num(o.loads.time[k]) + "," + o.name + "," + num(f[0]) + "," + num(f[1]) + "," +
           num(f[2]) + "," + num(along(f, b.down)) + "," + num(along(f, b.normal)) + "," +
           num(magnitude(f)) + "," +
           num(o.face.area > 0 && r.force_from_pairs ? along(f, b.down) / o.face.area : NAN) + "\n";
    }
  return s;
}

std::string facePressureCsv(const SlopeFlowResult& r) {
  using M = MetricId;
  constexpr M kColumns[] = {M::face_obstacle, M::face_time_s, M::face_t_m, M::face_h_m,
                            M::face_pressure_Pa};
  std::string s = csvHeader(kColumns) + "\n";
  for (const ObstacleResult& o : r.obstacles)
    for (const FaceCell& c : o.face.cells)
      s += o.name + "," + num(o.face_time) + "," + num(c.t) + "," + num(c.h) + "," +
           num(c.pressure) + "\n";
  return s;
}

std::string slopeSnapshotsCsv(const SlopeFlowResult& r) {
  using M = MetricId;
  constexpr M kColumns[] = {M::snapshot_snapshot, M::snapshot_time_s, M::snapshot_s_m,
                            M::snapshot_t_m,      M::snapshot_n_m,    M::snapshot_speed_m_s,
                            M::snapshot_particle};
  std::string s = csvHeader(kColumns) + "\n";
  char buf[160];
  for (const FlowSnapshot& f : r.snapshots)
    for (const FlowPoint& p : f.points) {
      std::string name = "sand";
      for (const ObstacleResult& o : r.obstacles)
        if (p.wall >= 0 && o.wall == p.wall) name = o.name;
      std::snprintf(buf, sizeof buf, "%s,%.10g,%.6g,%.6g,%.6g,%.6g,",
                    std::string(snapshotName(f.kind)).c_str(), f.time, p.x, p.y, p.z, p.speed);
      s += buf + name + "\n";
    }
  return s;
}

std::string viewsCsv(const SlopeFlowResult& r) {
  using M = MetricId;
  constexpr M kColumns[] = {M::views_time_s, M::views_s_m,       M::views_t_m,
                            M::views_h_m,    M::views_speed_m_s, M::views_particle};
  std::string s = csvHeader(kColumns) + "\n";
  char buf[160];
  for (const ViewSnapshot& v : r.views) {
    // 6 digits: a picture's worth (micrometres), and a file a third the size.
    for (const SlopePoint& p : v.sand) {
      std::snprintf(buf, sizeof buf, "%.10g,%.6g,%.6g,%.6g,%.6g,sand\n", v.time, p.s, p.t, p.h,
                    p.speed);
      s += buf;
    }
    for (const SlopePoint& p : v.obstacles) {
      std::string name;
      for (const ObstacleResult& o : r.obstacles)
        if (o.wall == p.wall) name = o.name;
      std::snprintf(buf, sizeof buf, "%.10g,%.6g,%.6g,%.6g,0,", v.time, p.s, p.t, p.h);
      s += buf + name + "\n";
    }
  }
  return s;
}

std::string slopeReportJson(const SlopeFlowResult& r, const std::vector<std::string>& files) {
  using M = MetricId;
  const Scales k = scales(r);
  const SlopeSetup& st = r.setup;
  const double nan = std::nan("");
  const auto text = [](M id) { return Json(metric(id).definition); };
  ReportObject j(ReportKind::slope_flow, Place::report);
  setReportHeader(j, ReportKind::slope_flow, r.scene_reason, r.case_name, r.case_hash);
  j.set(M::particles_sand, r.particles_sand);
  j.set(M::frames, r.frames);
  j.set(M::first_frame_time_s, jnum(r.front.front().time));
  j.set(M::last_frame_time_s, jnum(r.front.back().time));
  j.set(M::particle_spacing_m, jnum(r.particle_spacing));
  j.set(M::gravity_m_s2, jnum(st.gravity));
  j.set(M::origin_m, jvec(st.basis.origin));
  j.set(M::flow_direction, jvec(st.basis.down));
  j.set(M::flow_direction_source, st.flow_direction_source);
  j.set(M::slope_normal, jvec(st.basis.normal));
  j.set(M::slope_normal_source, st.slope_normal_source);
  j.set(M::across_direction, jvec(st.basis.across));
  j.set(M::slope_angle_deg, jnum(st.slope_angle * 180 / 3.14159265358979323846));
  j.set(M::slope_total_sand_mass_kg, jnum(r.total_mass));
  j.set(M::slope_sand_mass_removed_kg, jnum(r.removed_mass));
  j.set(M::slope_front_definition, text(M::slope_front_definition));
  j.set(M::front_mass_fraction, kFrontMassFraction);
  j.set(M::moving_front_definition, text(M::moving_front_definition));
  j.set(M::runout_m, jnum(r.runout));
  j.set(M::stop_time_s, jnum(r.stop_time));
  j.set(M::stop_time_definition, text(M::stop_time_definition));
  j.set(M::at_rest, r.at_rest);
  j.set(M::final_max_sand_speed_m_s, jnum(r.final_max_speed));
  j.set(M::rest_speed_m_s, jnum(r.rest_speed));
  j.set(M::rest_hold_s, jnum(r.rest_hold));
  j.set(M::rest_percentile, kRestPercentile);
  j.set(M::final_speed_p99_m_s, jnum(r.front.back().speed_p99));
  j.set(M::final_at_rest, r.final_max_speed < r.rest_speed);
  setPhysicsChecks(j, r.checks);
  j.set(M::height_map_definition, text(M::height_map_definition));
  j.set(M::height_grid_m, jnum(st.cell));
  Json surface = Json::array();
  for (const auto& p : st.surface) surface.push_back({p[0], p[1]});
  j.set(M::surface_sh_m, surface);
  j.set(M::deposit_max_height_m, jnum(r.deposit_max_height));
  j.set(M::section_definition, text(M::section_definition));
  for (const SectionResult& s : r.sections) {
    double top = 0;
    for (const SectionSample& x : s.samples) top = std::max(top, x.height);
    ReportObject& o = j.add(M::sections);
    o.set(M::section_name, s.section.name);
    o.set(M::section_at_m, s.section.at);
    o.set(M::section_time_s, s.time);
    o.set(M::section_max_height_m, top);
    o.set(M::section_file, sectionFileName(s.section.name));
  }
  j.set(M::region_definition, text(M::region_definition));
  std::vector<std::pair<std::string, Json>> region_masses;
  for (std::size_t g = 0; g < st.regions.size(); ++g) {
    Json outline_st = Json::array();
    for (const auto& p : outline(st.regions[g], st.basis)) outline_st.push_back({p[0], p[1]});
    ReportObject& o = j.add(M::regions);
    o.set(M::region_name, st.regions[g].name);
    o.set(M::region_min_m, jvec(st.regions[g].min));
    o.set(M::region_max_m, jvec(st.regions[g].max));
    o.set(M::region_item_mass_kg, r.region_mass[g]);
    o.set(M::region_mass_percent,
          jnum(r.total_mass > 0 ? 100 * r.region_mass[g] / r.total_mass : nan));
    o.set(M::region_outline_st_m, outline_st);
    const bool follows = !st.regions[g].follows.empty();
    o.set(M::region_follows, follows ? Json(st.regions[g].follows) : Json(nullptr));
    o.set(M::region_shift_m, jvec(st.regions[g].shift));
    region_masses.emplace_back(st.regions[g].name, r.region_mass[g]);
  }
  j.setPerName(M::region_mass_kg, std::move(region_masses));
  j.set(M::efficiency_percent, jnum(r.efficiency_percent));
  j.set(M::vacuum_definition, text(M::vacuum_definition));
  j.set(M::standoff_definition, text(M::standoff_definition));
  j.set(M::upstream_definition, text(M::upstream_definition));
  j.set(M::force_source, r.force_from_pairs   ? Json("pair_reactions")
                         : r.has_force_fields ? Json("pressure_estimate")
                                              : Json(nullptr));
  j.set(
      M::force_definition,
      r.force_from_pairs ? std::string(kPairForceDefinition)
      : r.has_force_fields
          ? std::string(kForceDefinition) + "; normals from the " + r.normals_source
          : std::string("not computed: the frames store no wall normals (or no pressure) and no "
                        "scene file (sphpost --scene-file, default FRAMES/../scene.h5) gave them"));
  j.set(M::load_series, r.loads_file.empty() ? Json(nullptr) : Json(r.loads_file));
  j.set(M::load_interval_s, r.loads_file.empty() ? Json(nullptr) : jnum(r.load_interval));
  j.set(M::face_pressure_definition, text(M::face_pressure_definition));
  j.set(M::overtopping_definition, text(M::overtopping_definition));
  for (const ObstacleResult& ob : r.obstacles) {
    const ObstacleSample& x = ob.series[ob.snapshot];
    double peak_pressure = 0;
    for (const ObstacleSample& y : ob.series)
      peak_pressure = std::max(peak_pressure, y.peak_pressure);
    const bool f = r.has_force_fields;
    const ObstaclePeaks pk = obstaclePeaks(r, ob);
    const double standoff = x.upstream.shock ? x.upstream.standoff : nan;
    const double depth = x.upstream.depth > 0 ? x.upstream.depth : nan;
    ReportObject& o = j.add(M::obstacles);
    o.set(M::obstacle_name, ob.name);
    o.set(M::obstacle_wall_id, ob.wall);
    o.set(M::obstacle_snapshot_time_s, x.time);
    o.set(M::obstacle_front_face_s_m, jnum(x.footprint.found ? x.footprint.s_front : nan));
    o.set(M::obstacle_rear_face_s_m, jnum(x.footprint.found ? x.footprint.s_rear : nan));
    o.set(M::obstacle_width_m, jnum(x.footprint.found ? x.footprint.width() : nan));
    o.set(M::obstacle_vacuum_area_m2, x.vacuum.area);
    o.set(M::obstacle_vacuum_length_m, x.vacuum.length);
    o.set(M::obstacle_vacuum_regions, x.vacuum.regions);
    o.set(M::obstacle_vacuum_open, x.vacuum.open);
    o.set(M::obstacle_shock_factor, st.shock_factor);
    o.set(M::obstacle_standoff_m, jnum(standoff));
    o.set(M::obstacle_upstream_window_s_m,
          Json::array({x.upstream.window_start, x.upstream.window_end}));
    o.set(M::obstacle_upstream_depth_m, jnum(depth));
    o.set(M::obstacle_upstream_speed_m_s, jnum(x.upstream.speed));
    o.set(M::obstacle_froude_number, jnum(x.upstream.depth > 0 ? x.upstream.froude : nan));
    o.set(M::obstacle_force_N, f ? jvec(x.force) : Json(nullptr));
    o.set(M::obstacle_force_downslope_N, f ? jnum(along(x.force, st.basis.down)) : Json(nullptr));
    o.set(M::obstacle_force_normal_N, f ? jnum(along(x.force, st.basis.normal)) : Json(nullptr));
    o.set(M::obstacle_peak_force_N, jnum(pk.force));
    o.set(M::obstacle_peak_pressure_Pa, r.has_pressure ? jnum(peak_pressure) : Json(nullptr));
    o.set(M::obstacle_peak_force_time_s, jnum(pk.force_time));
    o.set(M::obstacle_peak_force_source, pk.source.empty() ? Json(nullptr) : Json(pk.source));
    o.set(M::obstacle_peak_force_downslope_N, jnum(pk.downslope));
    o.set(M::obstacle_frontal_area_m2, jnum(pk.area));
    o.set(M::obstacle_peak_mean_pressure_Pa, jnum(pk.downslope / pk.area));
    o.set(M::obstacle_peak_face_pressure_Pa, jnum(pk.face_pressure));
    o.set(M::obstacle_peak_face_pressure_time_s, jnum(pk.face_pressure_time));
    o.set(M::obstacle_face_pressure_time_s, jnum(r.force_from_pairs ? ob.face_time : nan));
    o.set(M::obstacle_height_m, ob.top);
    o.set(M::obstacle_flow_depth_m, x.flow_depth);
    o.set(M::obstacle_peak_flow_depth_m, pk.flow_depth);
    o.set(M::obstacle_peak_flow_depth_time_s, pk.flow_depth_time);
    o.set(M::obstacle_mass_above_top_kg, x.mass_above);
    o.set(M::obstacle_peak_mass_above_top_kg, pk.mass_above);
    o.set(M::obstacle_overtopped_mass_kg, ob.overtopped_mass);
    o.set(M::obstacle_overtopped_percent,
          jnum(r.total_mass > 0 ? 100 * ob.overtopped_mass / r.total_mass : nan));
    o.set(M::obstacle_vacuum_area_scaled, jnum(over(x.vacuum.area, k.length * k.length)));
    o.set(M::obstacle_vacuum_length_scaled, jnum(over(x.vacuum.length, k.length)));
    o.set(M::obstacle_standoff_scaled, jnum(over(standoff, k.length)));
    o.set(M::obstacle_upstream_depth_scaled, jnum(over(depth, k.length)));
    o.set(M::obstacle_upstream_speed_scaled, jnum(over(x.upstream.speed, k.speed)));
  }
  j.set(M::scale_length_m, jnum(k.length > 0 ? k.length : nan));
  j.set(M::scale_speed_m_s, jnum(k.speed > 0 ? k.speed : nan));
  j.set(M::scale_time_s, jnum(k.time > 0 ? k.time : nan));
  j.set(M::runout_scaled, jnum(over(r.runout, k.length)));
  j.set(M::stop_time_scaled, jnum(over(r.stop_time, k.time)));
  j.set(M::deposit_max_height_scaled, jnum(over(r.deposit_max_height, k.length)));
  j.set(M::files, files);
  setInputs(j, r.params);
  return j.json().dump(2) + "\n";
}

std::string slopeSummaryText(const SlopeFlowResult& r) {
  char buf[256];
  std::string s = "slope flow, case '" + r.case_name + "': " + std::to_string(r.particles_sand) +
                  " sand particles, " + std::to_string(r.frames) + " frames\n";
  std::snprintf(buf, sizeof buf, "  %-22s %.4f\n  %-22s %.3f%s\n  %-22s %.4f\n",
                key(MetricId::runout_m).c_str(), r.runout, key(MetricId::stop_time_s).c_str(),
                r.stop_time, r.at_rest ? "" : " (not at rest)",
                key(MetricId::deposit_max_height_m).c_str(), r.deposit_max_height);
  s += buf;
  for (std::size_t g = 0; g < r.region_mass.size(); ++g) {
    std::snprintf(buf, sizeof buf, "  %-22s %.4f\n",
                  metric(MetricId::region_mass_kg).keyFor(r.setup.regions[g].name).c_str(),
                  r.region_mass[g]);
    s += buf;
  }
  if (std::isfinite(r.efficiency_percent)) {
    std::snprintf(buf, sizeof buf, "  %-22s %.1f\n", key(MetricId::efficiency_percent).c_str(),
                  r.efficiency_percent);
    s += buf;
  }
  for (const ObstacleResult& o : r.obstacles) {
    const ObstacleSample& x = o.series[o.snapshot];
    std::snprintf(buf, sizeof buf,
                  "  obstacle %s at t = %.4g s: vacuum %.4g m^2, %.4g m long; stand-off %s; "
                  "Fr %.3g\n",
                  o.name.c_str(), x.time, x.vacuum.area, x.vacuum.length,
                  x.upstream.shock ? (num(x.upstream.standoff) + " m").c_str() : "none",
                  x.upstream.froude);
    s += buf;
  }
  s += "  front = downslope distance holding 99.5 % of the sand mass\n";
  return s;
}

WrittenReport writeSlopeFlowReport(const SlopeFlowResult& r, const std::string& outdir,
                                   const std::string& plot_script, const std::string& python) {
  ReportDraft draft;
  draft.kind = ReportKind::slope_flow;
  draft.files = {{kFrontCsv, slopeFrontCsv(r)}, {kHeightMapCsv, heightMapCsv(r)}};
  for (const SectionResult& s : r.sections)
    draft.files.emplace_back(sectionFileName(s.section.name), sectionCsv(r, s));
  if (!r.obstacles.empty()) draft.files.emplace_back(kObstaclesCsv, obstaclesCsv(r));
  const bool loads = std::any_of(r.obstacles.begin(), r.obstacles.end(),
                                 [](const ObstacleResult& o) { return !o.loads.time.empty(); });
  if (loads) draft.files.emplace_back(kObstacleLoadsCsv, obstacleLoadsCsv(r));
  const bool faces = r.force_from_pairs &&
                     std::any_of(r.obstacles.begin(), r.obstacles.end(),
                                 [](const ObstacleResult& o) { return !o.face.cells.empty(); });
  if (faces) draft.files.emplace_back(kFacePressureCsv, facePressureCsv(r));
  if (!r.views.empty()) draft.files.emplace_back(kViewsCsv, viewsCsv(r));
  draft.files.emplace_back(kSnapshotsCsv, slopeSnapshotsCsv(r));
  draft.report_json = [&r](const std::vector<std::string>& files) {
    return slopeReportJson(r, files);
  };
  draft.charts = {Chart::front, Chart::height_map};
  if (!r.sections.empty()) draft.charts.push_back(Chart::sections);
  if (!r.views.empty()) draft.charts.push_back(Chart::views);
  if (!r.obstacles.empty()) draft.charts.push_back(Chart::forces);
  if (faces) draft.charts.push_back(Chart::face_pressure);
  draft.charts.push_back(Chart::flow);
  if (!r.at_rest)
    draft.warnings.push_back(
        "the sand was not at rest at the last frame (t = " + num(r.front.back().time) +
        " s: 99th-percentile speed " + num(r.front.back().speed_p99) + " m/s, rest below " +
        num(r.rest_speed) + " m/s for " + num(r.rest_hold) +
        " s): runout and deposit are not final; run longer");
  return writeReport(draft, outdir, plot_script, python);
}

}  // namespace scree::post
