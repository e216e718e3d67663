// SPDX-License-Identifier: Apache-2.0
#include "scree/geometry/symmetry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scree/core/error.h"
#include "scree/geometry/nearest_points.h"

namespace scree::geometry {
namespace {

constexpr const char* kAxisNames[] = {"x", "y", "z"};

}  // namespace

std::vector<SymmetryPlane> parseSymmetry(const ConfigNode& root, double dp) {
  std::vector<SymmetryPlane> planes;
  if (!root.has("symmetry")) return planes;
  for (const ConfigNode& entry : root.list("symmetry")) {
    const std::string keep = entry.string("keep");
    SymmetryPlane plane;
    bool known = false;
    for (int a = 0; a < 3; ++a)
      for (const int side : {1, -1})
        if (keep == std::string(side > 0 ? "+" : "-") + kAxisNames[a]) {
          plane.axis = a, plane.side = side, known = true;
        }
    if (!known)
      entry.fail("keep", "'" + keep +
                             "' is not a half-space: give +x or -x (the side of the plane that "
                             "is simulated), +y, -y, +z or -z");
    plane.position = entry.quantity("at", dim::kLength, 0.0, Bounds{});
    // The lattice's sites are at (i + 1/2) dp: a plane at a multiple of dp lies midway
    // between two of its layers, so the half kept mirrors the whole.
    const double steps = plane.position / dp;
    if (std::abs(steps - std::round(steps)) > 1e-6) {
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "the plane %s = %.6g m cuts through a layer of the particle lattice "
                    "(sites at (i + 1/2) dp, dp %.6g m): put it at a multiple of dp, %.6g or "
                    "%.6g m, so that the half simulated mirrors the whole",
                    kAxisNames[plane.axis], plane.position, dp, std::floor(steps) * dp,
                    std::ceil(steps) * dp);
      entry.fail("at", buf);
    }
    // A second plane on an axis must face the first across a slab (plane strain): keep +x at
    // the lower coordinate, keep -x at the higher.
    if (std::count_if(planes.begin(), planes.end(),
                      [&](const SymmetryPlane& o) { return o.axis == plane.axis; }) >= 2)
      entry.fail("keep", std::string("a third plane across ") + kAxisNames[plane.axis] +
                             ": at most two, facing each other");
    for (const auto& other : planes) {
      if (other.axis != plane.axis) continue;
      const SymmetryPlane& low = other.side > 0 ? other : plane;
      const SymmetryPlane& high = other.side > 0 ? plane : other;
      if (other.side == plane.side || !(high.position > low.position)) {
        const std::string a = kAxisNames[plane.axis];
        entry.fail("keep", "a second plane across " + a +
                               " must face the first across a slab (plane strain): keep +" + a +
                               " at the lower " + a + ", keep -" + a + " at the higher");
      }
    }
    planes.push_back(plane);
  }
  return planes;
}

std::string symmetrySideName(const SymmetryPlane& plane) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "keep %s%s at %.6g m", plane.side > 0 ? "+" : "-",
                kAxisNames[plane.axis], plane.position);
  return buf;
}

double sideDistance(const SymmetryPlane& plane, const Vec3& p) {
  return plane.side * (p[static_cast<std::size_t>(plane.axis)] - plane.position);
}

void checkSlabWidths(const ConfigNode& root, const std::vector<SymmetryPlane>& planes,
                     double list_radius) {
  for (const auto& low : planes)
    for (const auto& high : planes)
      if (low.axis == high.axis && low.side > 0 && high.side < 0 &&
          high.position - low.position < list_radius * (1 - 1e-9)) {
        char buf[400];
        const char* a = kAxisNames[low.axis];
        std::snprintf(buf, sizeof buf,
                      "the slab between %s = %.6g m and %s = %.6g m is %.6g m wide, narrower "
                      "than the neighbour lists' reach (%.6g m: the kernel support times 1 + "
                      "time.list_skin): move the planes at least %.6g m apart, or lower "
                      "time.list_skin",
                      a, low.position, a, high.position, high.position - low.position, list_radius,
                      list_radius);
        root.fail("symmetry", buf);
      }
}

MirrorMismatch mirrorMismatch(const std::vector<LatticePoint>& points, const SymmetryPlane& plane,
                              double dp, double within) {
  MirrorMismatch m;
  if (points.empty()) return m;
  const NearestPoints near(points, dp);
  const auto a = static_cast<std::size_t>(plane.axis);
  for (const auto& p : points) {
    if (std::abs(sideDistance(plane, p.position)) > within) continue;
    ++m.total;
    Vec3 image = p.position;
    image[a] = 2.0 * plane.position - image[a];
    if (near.distance(image) > 1e-6 * dp) {
      if (m.unmatched == 0) m.first = p.position;
      ++m.unmatched;
    }
  }
  return m;
}

std::string mirrorWarning(const std::string& part, const MirrorMismatch& m,
                          const SymmetryPlane& plane) {
  if (m.unmatched == 0) return "";
  char buf[500];
  std::snprintf(buf, sizeof buf,
                "%s: %zu of %zu particles have no mirror image across the symmetry plane "
                "%s = %.6g m (the first at (%.4g, %.4g, %.4g) m): it is not symmetric at this "
                "dp, so the run simulates its mirrored twin, not this scene",
                part.c_str(), m.unmatched, m.total, kAxisNames[plane.axis], plane.position,
                m.first[0], m.first[1], m.first[2]);
  return buf;
}

void cutToSimulatedSide(std::vector<LatticePoint>& points, const std::vector<SymmetryPlane>& planes,
                        double depth) {
  if (planes.empty()) return;
  const double eps = 1e-9 * std::max(depth, 1e-3);
  std::erase_if(points, [&](const LatticePoint& p) {
    for (const auto& plane : planes)
      if (sideDistance(plane, p.position) < -depth - eps) return true;
    return false;
  });
}

}  // namespace scree::geometry
