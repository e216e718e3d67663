// SPDX-License-Identifier: Apache-2.0
#include "scree/post/sand.h"

#include <cmath>
#include <numeric>

#include "scree/core/error.h"
#include "scree/core/mirror_images.h"

namespace scree::post {
namespace {

void require(const ParticleSet& set, std::string_view name, FieldType type, int components,
             const std::string& where) {
  const std::string prefix = where.empty() ? std::string() : where + ": ";
  if (!set.hasField(name))
    throw Error(prefix + "the particles have no '" + std::string(name) +
                "' field, which the metrics need");
  const FieldSpec& s = set.spec(name);
  if (s.type != type || s.components < components)
    throw Error(prefix + "the particle field '" + std::string(name) +
                "' has an unexpected type or component count");
}

}  // namespace

double SandPoints::totalMass() const { return std::accumulate(mass.begin(), mass.end(), 0.0); }

SandPoints sandPoints(const ParticleSet& set, const std::string& where) {
  require(set, field::kPosition, FieldType::Float64, 3, where);
  require(set, field::kMass, FieldType::Float64, 1, where);
  require(set, field::kKind, FieldType::Int32, 1, where);
  const bool has_velocity = set.hasField(field::kVelocity);
  if (has_velocity) require(set, field::kVelocity, FieldType::Float64, 3, where);

  const auto kind = set.i32(field::kKind);
  const auto px = set.f64(field::kPosition, 0), py = set.f64(field::kPosition, 1),
             pz = set.f64(field::kPosition, 2);
  const auto mass = set.f64(field::kMass);
  // The solver's mirror images of the sand (symmetry planes) are not sand of the scene.
  const bool mirrored = set.hasField(field::kMirrorOf);
  const bool has_id = set.hasField(field::kId) && set.spec(field::kId).type == FieldType::Int32;
  SandPoints out;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (kind[i] != kSand || (mirrored && set.i32(field::kMirrorOf)[i] >= 0)) continue;
    out.x.push_back(px[i]);
    out.y.push_back(py[i]);
    out.z.push_back(pz[i]);
    out.mass.push_back(mass[i]);
    double speed = 0;
    if (has_velocity) {
      const double vx = set.f64(field::kVelocity, 0)[i], vy = set.f64(field::kVelocity, 1)[i],
                   vz = set.f64(field::kVelocity, 2)[i];
      speed = std::sqrt(vx * vx + vy * vy + vz * vz);
    }
    out.speed.push_back(speed);
    if (has_id) out.id.push_back(set.i32(field::kId)[i]);
  }
  return out;
}

VerticalAxis massCentreAxis(const SandPoints& sand) {
  double m = 0, mx = 0, my = 0;
  for (std::size_t i = 0; i < sand.size(); ++i) {
    m += sand.mass[i];
    mx += sand.mass[i] * sand.x[i];
    my += sand.mass[i] * sand.y[i];
  }
  if (!(m > 0)) throw Error("the sand has no mass: cannot place the column axis");
  return {mx / m, my / m};
}

std::vector<double> radialDistances(const SandPoints& sand, const VerticalAxis& axis) {
  std::vector<double> r(sand.size());
  for (std::size_t i = 0; i < sand.size(); ++i)
    r[i] = std::hypot(sand.x[i] - axis.x, sand.y[i] - axis.y);
  return r;
}

}  // namespace scree::post
