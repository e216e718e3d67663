// SPDX-License-Identifier: Apache-2.0
#pragma once
// Turns the geometry sections of a case (fills: and walls:) into particles on the scene's
// lattice: sand inside each fill, staggered layers of boundary particles on the solid side
// of each wall, with the outward normal and the wall's id.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/geometry/primitives.h"

namespace scree {
class ConfigNode;
}

namespace scree::geometry {

// The thinnest of the connected bodies of a part's particles (centres within 1.5 spacings are
// connected): its smallest extent, the centres' span plus one spacing, over the lattice's 13
// directions (axes, face and body diagonals) and the body's thinnest principal axis; in
// particles, that extent over the spacing rounded down (n on a lattice box n across).
struct ThinnestBody {
  std::size_t bodies = 0;  // connected bodies found; 0: not measured
  int particles = 0;       // across the thinnest body, along `direction`
  std::array<double, 3> direction{};
  double extent = 0;           // m
  std::array<double, 3> at{};  // the body's centre, m
  // The narrowest gap between two of the bodies (their closest particles' distance less one
  // spacing, the width the sand sees, as WallGap's) where one is within 3 spacings; -1 if none.
  double narrowest_gap = -1;       // m
  std::array<double, 3> gap_at{};  // midway between those two particles, m
};
ThinnestBody thinnestBody(const std::vector<LatticePoint>& points, double spacing);

struct PartSummary {
  std::string name;
  std::string kind;  // "fill" or "wall"
  std::size_t particles = 0;
  double mass = 0;  // kg
  // For `shape: mesh` parts: what was read (file, triangles, closed/open, defects, box in m
  // after the transform), for the pre-flight report.
  std::vector<std::string> details;
  // The thinnest connected body of a fill, or of a solid wall (a closed mesh with its layers
  // inside): thinnestBody(). Not measured (bodies 0) for walls of layers, whose thickness is
  // their `layers` by design.
  ThinnestBody thinnest;
  std::size_t mesh_pieces = 0;  // a mesh part's connected pieces (MeshCheck::shells); 0: none
  // A solid whose mesh's separate pieces its particles join into fewer bodies: gaps between
  // pieces closed at this dp (sphprep's warning, prep.json's geometry_resolved).
  bool piecesJoined() const {
    return mesh_pieces > 0 && thinnest.bodies > 0 && mesh_pieces > thinnest.bodies;
  }
};

// The closest approach of two different walls: their particles' distance less the dp that
// separates each wall's surface from its first layer, about the gap the sand sees.
struct WallGap {
  std::string first, second;  // wall names
  double gap = 0;             // m; 0 where the walls touch
};

// The particles of one fill in the scene (fills come first, in case order) and the stress it
// starts with (fills[].initial_stress, fills[].k0: negative for nu/(1 - nu) of the material;
// fills[].surface_normal: the unit normal of its free top, empty for against gravity).
struct FillRange {
  std::string name;
  std::size_t first = 0, count = 0;
  InitialStress initial_stress = InitialStress::geostatic;
  double k0 = -1;
  std::optional<std::array<double, 3>> surface_normal;
  double layer_spacing = 0;  // m
};

struct BuiltScene {
  ParticleSet particles;
  std::vector<FillRange> fill_ranges;
  std::vector<PartSummary> parts;
  double fill_top = 0;  // highest fill particle + dp/2, m
  double fill_bottom = 0;
  // The smallest gap of each pair of walls that come within kernel support + 2 dp of each
  // other, smallest first.
  std::vector<WallGap> wall_gaps;
};

// Reads `fills:` and `walls:` of the case, and `domain:` if given (otherwise the domain is the
// particles' box grown by `domain_margin`). Updates params: wall_names, max_height, domain.
BuiltScene buildScene(const ConfigNode& root, RunParameters& params);

// The closest approach of every pair of different walls whose particles come within reach.
std::vector<WallGap> findWallGaps(const ParticleSet& particles,
                                  const std::vector<std::string>& wall_names, double dp,
                                  double reach);

}  // namespace scree::geometry
