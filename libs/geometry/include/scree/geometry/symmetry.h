// SPDX-License-Identifier: Apache-2.0
#pragma once
// Mirror planes (the case's symmetry: section). A scene symmetric about a coordinate plane
// is simulated on one side of it: sand on the other side is left out, and walls there are
// kept only within kSymmetryWallDepthSupports kernel supports of the plane (the floor and a
// stake cut by the plane stay whole where the sand and its images can see them). The solver
// gives the sand within a list radius of a plane its mirror images (ghost particles, Libersky
// et al. 1993: position, velocity and stress reflected, Solver::makeMirrorImages), and the walls
// behind it their mirror walls' state, so the plane is an exact mirror: no flow across it, no shear
// on it. sphpost mirrors frames and loads back to the whole scene (post::unfoldSymmetry).
//
//   symmetry:
//     - keep: +x      # the half simulated: +x (x above the plane) or -x; +y, -y, +z, -z
//       at: 0 m       # the plane's coordinate on that axis (default 0), a multiple of dp
//
// Two planes may share an axis when they face each other across a slab at least a list radius
// wide (keep +y at 0, keep -y at W): a plane-strain scene, mirrored on both faces, whose
// images of images are then never needed; sphpost leaves it folded (post::unfoldSymmetry).
#include <limits>
#include <string>
#include <vector>

#include "scree/core/config.h"
#include "scree/core/run_parameters.h"
#include "scree/geometry/mesh.h"
#include "scree/geometry/primitives.h"

namespace scree::geometry {

// Walls behind a plane are kept this many kernel supports deep: the solver's images reach a
// list radius (1.1 supports) behind it, and an image sums over the walls within a support of
// it (a tenth to spare).
inline constexpr double kSymmetryWallDepthSupports = 2.2;

// The planes of root's symmetry: list (empty without one). Errors name the entry's key: a
// `keep` that is not an axis, two planes on one axis that do not face each other (or three),
// a plane off the lattice's mid-planes.
std::vector<SymmetryPlane> parseSymmetry(const ConfigNode& root, double dp);

// Throws (naming symmetry:) where a slab's two planes are closer than `list_radius`: the
// images across one face would need images across the other.
void checkSlabWidths(const ConfigNode& root, const std::vector<SymmetryPlane>& planes,
                     double list_radius);

// "keep +x" and the like.
std::string symmetrySideName(const SymmetryPlane& plane);

// Signed distance of p from the plane, positive on the simulated side.
double sideDistance(const SymmetryPlane& plane, const Vec3& p);

// How far a part is from mirroring itself across a plane: its points whose mirror image is
// not one of its points (within 1e-6 dp), their count and the first; only the points within
// `within` of the plane, either side, are checked (a slab's faces: the part need only mirror
// itself where the images reach).
struct MirrorMismatch {
  std::size_t unmatched = 0, total = 0;
  Vec3 first{0, 0, 0};
};
MirrorMismatch mirrorMismatch(const std::vector<LatticePoint>& points, const SymmetryPlane& plane,
                              double dp, double within = std::numeric_limits<double>::infinity());
// The warning sphprep gives for a part that does not mirror itself ("" when it does).
std::string mirrorWarning(const std::string& part, const MirrorMismatch& m,
                          const SymmetryPlane& plane);

// Leaves out the points farther than `depth` behind any plane (depth 0: every point behind).
void cutToSimulatedSide(std::vector<LatticePoint>& points, const std::vector<SymmetryPlane>& planes,
                        double depth);

}  // namespace scree::geometry
