// SPDX-License-Identifier: Apache-2.0
#pragma once
// The metrics of the axisymmetric column collapse (SPEC section 4; Lube et al. 2004), built
// frame by frame so a long run is read once and only the last frame is kept in memory.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scree/core/run_parameters.h"
#include "scree/post/column.h"
#include "scree/post/flow_snapshot.h"
#include "scree/post/front.h"
#include "scree/post/physics_checks.h"
#include "scree/post/profile.h"
#include "scree/post/rest.h"

namespace scree::post {

// The definitions of these metrics, as report.json and --help give them: metric_table.h.
struct ColumnCollapseResult {
  RunParameters params;  // the first frame's
  std::string case_name;
  std::string scene_reason;  // why this report kind (chooseScene); set by the caller
  std::string case_hash;
  std::string first_frame, last_frame;  // file paths
  std::size_t frames = 0;
  std::size_t particles_sand = 0;  // in the first frame
  double total_mass = 0;           // sand released: the first frame's, kg
  double removed_mass = 0;         // sand in the first frame and not in the last, kg
  double particle_spacing = 0;     // dp, m
  double gravity = 0;              // |g|, m/s^2
  double rest_speed = 0;           // m/s, from the run parameters
  double rest_hold = 0;            // s (rest.h)

  InitialColumn initial;
  std::vector<FrontSample> front;       // one per frame
  std::vector<RestSample> speeds;       // one per frame: the 99th-percentile sand speed
  std::vector<ProfileBin> profile;      // last frame
  std::vector<FlowSnapshot> snapshots;  // the first and the last frame's sand, world frame

  double runout = 0;           // front radius at the last frame, m
  double deposit_height = 0;   // m
  double stop_time = 0;        // s since the first frame (rest.h); NaN when not reached
  bool at_rest = false;        // at rest for at least rest_hold by the last frame
  double final_max_speed = 0;  // max sand speed in the last frame, m/s
  PhysicsCheckResult checks;   // physics_checks.h, over the frames

  double runout_reference = 0;  // Lube et al. 2004, m
  double deposit_height_reference = 0;
  bool deposit_height_reference_secondary = false;
  double stop_time_reference = 0;  // s

  double scaledRunout(double radius) const { return (radius - initial.radius) / initial.radius; }
};

// Relative error (measured - reference) / reference.
double relativeError(double measured, double reference);

class ColumnCollapseAnalysis {
 public:
  // Frames must arrive in time order. The first one fixes the initial column and the axis.
  // `where` names the frame in errors.
  void addFrame(double time, const RunParameters& params, const ParticleSet& particles,
                const std::string& where);
  std::size_t frames() const { return front_.size(); }
  // The time the sand must stay below the rest speed to be at rest (rest.h), s.
  void setRestHold(double seconds) { rest_hold_ = seconds; }
  // Throws Error if no frame was added.
  ColumnCollapseResult finish() const;

 private:
  RunParameters params_;
  InitialColumn initial_;
  double first_time_ = 0;
  std::size_t particles_sand_ = 0;
  double released_mass_ = 0;
  std::vector<FrontSample> front_;
  std::vector<RestSample> speeds_;
  double rest_hold_ = kDefaultRestHold;
  SandPoints first_, last_;
  std::string first_frame_, last_frame_;
  std::optional<PhysicsChecks> checks_;
};

}  // namespace scree::post
