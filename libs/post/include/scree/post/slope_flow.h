// SPDX-License-Identifier: Apache-2.0
#pragma once
// The metrics of a granular flow down a slope (SPEC section 4: stake rows, cylinder, wedge),
// built frame by frame: the front along the flow direction, the deposit-height map and its
// cross-sections, the sand in each region, and around each obstacle the vacuum, the bow
// shock's stand-off, the upstream flow and the force.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "scree/core/particle_set.h"
#include "scree/post/flow_snapshot.h"
#include "scree/post/height_map.h"
#include "scree/post/obstacle.h"
#include "scree/post/obstacle_loads.h"
#include "scree/post/physics_checks.h"
#include "scree/post/rest.h"
#include "scree/post/sand.h"
#include "scree/post/slope_setup.h"

namespace scree::post {

// Sand mass with centres in each region's box [min, max), kg, in the order of `regions`.
std::vector<double> regionMasses(const SandPoints& sand, const std::vector<Region>& regions);

// The smallest s_k such that the particles with s <= s_k hold at least `fraction` of the mass;
// NaN when there are none or no mass. fraction in (0, 1].
double downslopePercentile(const std::vector<double>& s, const std::vector<double>& mass,
                           double fraction);

struct SlopeFrontSample {
  double time = 0;             // s
  double front = 0;            // m
  double front_moving = 0;     // m; NaN when no sand moves
  double moving_fraction = 0;  // mass of moving sand / all sand
  double speed_p99 = 0;        // m/s, the 99th-percentile sand speed by mass (rest.h)
};

struct ObstacleSample {
  double time = 0;
  Footprint footprint;
  Vacuum vacuum;
  Upstream upstream;
  Vec3 force{0, 0, 0};       // N, world frame
  double peak_pressure = 0;  // Pa
  double face_pressure = 0;  // max over the face map (FaceMap), Pa; with wall_force only
  double flow_depth = 0;     // flowDepthAtFace, m
  double mass_above = 0;     // massAboveTop, kg
};

struct ObstacleResult {
  std::string name;
  int wall = -1;
  std::vector<ObstacleSample> series;  // one per frame
  std::size_t snapshot = 0;            // index of the frame the report quotes
  double top = 0;                      // obstacleTop, m
  LoadTrace loads;                     // its column of loads.csv; empty without the file
  FaceMap face;                        // at the frame nearest the peak load (face_time)
  double face_time = 0;                // s
  double overtopped_mass = 0;          // sand that passed over it between frames (passesOver), kg
};

struct SectionResult {
  Section section;
  double time = 0;  // of the frame it was cut from, s
  std::vector<SectionSample> samples;
};

// A frame kept for the view from above (views.csv, views.png): its sand and obstacles.
struct ViewSnapshot {
  double time = 0;  // s
  std::vector<SlopePoint> sand, obstacles;
};

// Frames shown from above when no times are asked for: this many, evenly spaced by index
// from the first frame to the last (the release, the flow, the deposit).
inline constexpr std::size_t kDefaultViews = 4;

struct SlopeFlowResult {
  RunParameters params;  // the first frame's
  std::string case_name, case_hash;
  std::string scene_reason;  // why this report kind (chooseScene); set by the caller
  std::size_t frames = 0;
  std::size_t particles_sand = 0;  // first frame
  double particle_spacing = 0;
  double rest_speed = 0;
  double rest_hold = 0;  // s (rest.h)
  double first_time = 0;
  SlopeSetup setup;
  bool has_force_fields = false;  // pressure in the frames, wall normals from them or the scene
  bool has_pressure = false;      // the frames carry pressure (peak pressure)
  std::string normals_source;     // "frames", "scene file PATH" or "" (no force)
  bool force_from_pairs = false;  // the frames' wall_force (kPairForceDefinition) gave it
  std::string loads_file;         // sphrun's loads.csv the peaks come from; "" without it
  double load_interval = 0;       // the run's time.load_interval, s

  std::vector<SlopeFrontSample> front;
  double runout = 0;          // m
  double stop_time = 0;       // s since the first frame (rest.h); NaN when not reached
  bool at_rest = false;       // at rest for at least rest_hold by the last frame
  PhysicsCheckResult checks;  // physics_checks.h, over the frames
  double final_max_speed = 0;
  // Sand released, the first frame's, kg: the efficiency's denominator even where sand left
  // the domain box later (domain.outflow: remove, or guards.action: warn).
  double total_mass = 0;
  double removed_mass = 0;  // sand in the first frame and not in the last, kg

  HeightMap deposit;  // last frame
  double deposit_max_height = 0;
  std::vector<SectionResult> sections;
  std::vector<double> region_mass;  // kg, as setup.regions
  double efficiency_percent = 0;    // NaN unless regions area1 and area2 exist
  std::vector<ObstacleResult> obstacles;
  std::vector<ViewSnapshot> views;  // in time order, one per distinct frame kept
  // The frame nearest the largest peak force of the obstacles (where there is a force) and
  // the last frame: sand and obstacles in (s, t, n).
  std::vector<FlowSnapshot> snapshots;
};

class SlopeFlowAnalysis {
 public:
  explicit SlopeFlowAnalysis(SlopeSetup setup) : setup_(std::move(setup)) {}
  // Frames in time order; `where` names the frame in errors.
  void addFrame(double time, const RunParameters& params, const ParticleSet& particles,
                const std::string& where);
  std::size_t frames() const { return front_.size(); }
  // The time the sand must stay below the rest speed to be at rest (rest.h), s.
  void setRestHold(double seconds) { rest_hold_ = seconds; }
  SlopeFlowResult finish() const;  // throws Error if no frame was added
  // Wall normals by particle id from the scene file (frames do not store normals), for the
  // force estimate. `scene` must hold the id and normal fields.
  void setWallNormals(const ParticleSet& scene, const std::string& source);
  // The wall loads of the run (sphrun's loads.csv, `source` its path), before the first frame:
  // the peak force of each obstacle and the frame its face map is taken from. Without a call
  // the frames give them.
  void setLoads(const io::LoadSeries& loads, const std::string& source);
  // The frames to keep for the view from above: the frame nearest each of `times` (s), or,
  // when `times` is empty, kDefaultViews frames evenly spaced by index over `frames_total`
  // frames. Without a call no frame is kept.
  void setViews(const std::vector<double>& times, std::size_t frames_total);

 private:
  // The grains of this frame (`sand`, in the particles' order) that passed over an obstacle
  // since the last frame, by id (passesOver).
  void countOvertopping(const ParticleSet& particles, const std::vector<SlopePoint>& sand);
  // The snapshot of a frame: `sand` (world) and the `obstacles` in (s, t, n).
  FlowSnapshot flowSnapshot(SnapshotKind kind, double time, const SandPoints& sand,
                            const std::vector<SlopePoint>& obstacles) const;

  SlopeSetup setup_;
  RunParameters params_;
  std::size_t particles_sand_ = 0;
  double released_mass_ = 0;  // sand, first frame, kg
  double first_time_ = 0;
  bool has_force_fields_ = false, has_pressure_ = false, has_wall_force_ = false;
  std::string normals_source_;
  std::unordered_map<std::int32_t, Vec3> scene_normals_;
  std::vector<SlopeFrontSample> front_;
  double rest_hold_ = kDefaultRestHold;
  std::optional<PhysicsChecks> checks_;
  std::vector<ObstacleResult> obstacles_;
  std::string loads_file_;
  io::LoadSeries loads_;
  // Per obstacle: the time its face map should be of (the peak load; NaN: the frame of the
  // largest force so far), the gap or force of the map kept, and the grains counted as having
  // passed over it.
  std::vector<double> face_target_, face_best_;
  std::vector<std::unordered_set<std::int32_t>> overtopped_;
  std::unordered_map<std::int32_t, SlopePoint> previous_sand_;  // by id, the last frame's
  // The frame at the peak load: the time it should be nearest (the largest peak in loads.csv;
  // NaN: the frame of the largest obstacle force so far), the gap or force of the one kept.
  double peak_target_ = 0, peak_best_ = 0;
  std::optional<FlowSnapshot> peak_snapshot_;
  std::vector<SectionResult> sections_;
  std::vector<double> section_gap_;  // |frame time - asked time| of the kept section
  struct ViewRequest {
    bool by_time = false;
    double time = 0;        // asked for, s
    std::size_t index = 0;  // frame index, when not by time
    double gap = 0;         // |frame time - asked time| of the kept frame
    bool kept = false;
    ViewSnapshot snapshot;
  };
  std::vector<ViewRequest> views_;
  SandPoints last_;
  std::vector<SlopePoint> last_sand_, last_obstacles_;
};

}  // namespace scree::post
