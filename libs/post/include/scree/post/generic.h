// SPDX-License-Identifier: Apache-2.0
#pragma once
// The generic report, for a scene with no known reference (no post.kind, no post: section,
// vertical gravity: a sand block dropped onto a mesh, say): what the sand did, compared with
// nothing. Per frame the sand's mass, centre of mass, spread about it and speeds; over the run
// the centre of mass travel and drop, the spread's growth, the top speed and whether and when
// the sand came to rest.
//
// report.json (schema_version 2, scene generic) and motion.csv: the keys and columns, their
// units and definitions, are the rows of metric_table.h for the kind generic; the rest
// (stop_time_s, at_rest) as rest.h says.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/post/physics_checks.h"
#include "scree/post/report.h"
#include "scree/post/rest.h"

namespace scree::post {

inline constexpr const char* kMotionCsv = "motion.csv";
struct MotionSample {
  double time = 0;                 // s
  double mass = 0;                 // sand present, kg
  std::array<double, 3> centre{};  // centre of mass, m
  double spread = 0;               // m
  double max_speed = 0;            // m/s
  double mean_speed = 0;           // mass-weighted, m/s
  double moving_fraction = 0;      // mass faster than the rest speed / mass present
  double speed_p99 = 0;            // the 99th-percentile speed by mass (rest.h), m/s
};

struct GenericResult {
  RunParameters params;  // the first frame's
  std::string case_name, case_hash, scene_reason;
  std::size_t frames = 0, particles_sand = 0;
  double particle_spacing = 0, rest_speed = 0;
  std::array<double, 3> gravity{};
  double total_mass = 0, removed_mass = 0;  // first frame's; first less last, kg
  std::vector<MotionSample> series;
  double travel = 0, drop = 0;  // of the centre of mass, first to last frame, m
  double max_speed = 0;         // over all frames, m/s
  bool final_at_rest = false;   // the last frame's top speed below the rest speed
  double rest_hold = 0;         // s (rest.h)
  bool at_rest = false;         // rest.h: the 99th-percentile speed, for rest_hold
  double stop_time = 0;         // since the first frame (rest.h); NaN when not reached
  PhysicsCheckResult checks;    // physics_checks.h, over the frames
};

// One frame's sand motion. `where` names the frame in errors (a frame without sand).
MotionSample motionOf(double time, const ParticleSet& particles, const std::array<double, 3>& g,
                      double rest_speed, const std::string& where);

// The generic metrics of a frames folder (in time order).
class GenericAnalysis {
 public:
  void addFrame(double time, const RunParameters& params, const ParticleSet& particles,
                const std::string& where);
  GenericResult finish(const std::string& scene_reason) const;  // throws Error without frames
  // The time the sand must stay below the rest speed to be at rest (rest.h), s.
  void setRestHold(double seconds) { rest_hold_ = seconds; }

 private:
  RunParameters params_;
  std::size_t particles_sand_ = 0;
  std::vector<MotionSample> series_;
  double rest_hold_ = kDefaultRestHold;
  std::optional<PhysicsChecks> checks_;
};

std::string motionCsv(const GenericResult& result);
std::string genericReportJson(const GenericResult& result, const std::vector<std::string>& files);
std::string genericSummaryText(const GenericResult& result);
// motion.csv, report.json, report.md and report.html into `outdir` (created), atomically.
WrittenReport writeGenericReport(const GenericResult& result, const std::string& outdir);

}  // namespace scree::post
