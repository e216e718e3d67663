// SPDX-License-Identifier: Apache-2.0
#include "scree/solver/guards.h"

#include <cstdio>

namespace scree::solver {

const char* guardName(GuardKind k) {
  switch (k) {
    case GuardKind::kNotFinite:
      return "not-finite";
    case GuardKind::kLeftDomain:
      return "left-domain";
    case GuardKind::kTimeStepCollapse:
      return "time-step-collapse";
    case GuardKind::kDensityRunaway:
      return "density-runaway";
    case GuardKind::kWallCrossing:
      return "wall-crossing";
  }
  return "unknown";
}

namespace {
std::string describe(GuardKind kind, long step, double time, long id, std::array<double, 3> p,
                     const std::string& detail) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "guard %s at step %ld, t = %.6g s", guardName(kind), step, time);
  std::string s = buf;
  if (id >= 0) {
    std::snprintf(buf, sizeof buf, ", particle id %ld at (%.6g, %.6g, %.6g) m", id, p[0], p[1],
                  p[2]);
    s += buf;
  }
  return s + ": " + detail;
}
}  // namespace

GuardError::GuardError(GuardKind kind, long step, double time, long particle_id,
                       std::array<double, 3> position, const std::string& detail)
    : Error(describe(kind, step, time, particle_id, position, detail)),
      kind_(kind),
      step_(step),
      time_(time),
      particle_id_(particle_id) {}

}  // namespace scree::solver
