// SPDX-License-Identifier: Apache-2.0
#include "scree/geometry/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_set>

#include "scree/core/config.h"
#include "scree/core/error.h"
#include "scree/core/log.h"
#include "scree/core/mirror_images.h"
#include "scree/geometry/mesh_parts.h"
#include "scree/geometry/nearest_points.h"
#include "scree/geometry/primitives.h"
#include "scree/geometry/symmetry.h"

namespace scree::geometry {
namespace {

void appendParticles(ParticleSet& set, const std::vector<LatticePoint>& points, ParticleKind kind,
                     int wall_id, double mass, double density) {
  const std::size_t old = set.size();
  set.resize(old + points.size());
  auto x = set.f64(field::kPosition, 0), y = set.f64(field::kPosition, 1),
       z = set.f64(field::kPosition, 2);
  auto nx = set.f64(field::kNormal, 0), ny = set.f64(field::kNormal, 1),
       nz = set.f64(field::kNormal, 2);
  auto m = set.f64(field::kMass);
  auto rho = set.f64(field::kDensity);
  auto k = set.i32(field::kKind);
  auto w = set.i32(field::kWallId);
  auto id = set.i32(field::kId);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const std::size_t i = old + p;
    x[i] = points[p].position[0];
    y[i] = points[p].position[1];
    z[i] = points[p].position[2];
    nx[i] = points[p].normal[0];
    ny[i] = points[p].normal[1];
    nz[i] = points[p].normal[2];
    m[i] = mass;
    rho[i] = density;
    k[i] = kind;
    w[i] = wall_id;
    id[i] = static_cast<std::int32_t>(i);
  }
}

bool isMeshPart(const ConfigNode& part) {
  // An unknown shape is not a mesh: the primitive's choice() reports it.
  return part.has("shape") && modelNamed<FillShape>(part.string("shape")) == FillShape::mesh;
}

std::vector<std::string> reportLines(const MeshPartReport& r) {
  char buf[400];
  const auto& c = r.check;
  std::snprintf(buf, sizeof buf,
                "%s: %zu triangles, %s; box (%.4g, %.4g, %.4g) .. (%.4g, %.4g, %.4g) m",
                r.file.c_str(), c.triangles, c.summary().c_str(), c.box_min[0], c.box_min[1],
                c.box_min[2], c.box_max[0], c.box_max[1], c.box_max[2]);
  std::vector<std::string> lines{buf};
  if (!c.holes.empty()) lines.push_back("holes: " + c.holesText());
  if (!r.side.empty()) lines.push_back("side: " + r.side);
  for (const auto& n : r.notes) lines.push_back(n);
  for (const auto& w : r.warnings) {
    log::warn(w);
    lines.push_back("warning: " + w);
  }
  return lines;
}

// Lattice key of a mesh wall's point (mesh walls sit on the scene's lattice).
std::uint64_t latticeKeyOf(const LatticePoint& p, double dp) {
  std::uint64_t key = 0;
  for (int a = 0; a < 3; ++a)
    key = (key << 21) |
          static_cast<std::uint64_t>(std::lround(p.position[a] / dp - 0.5) + (1L << 20));
  return key;
}

// Primitive walls put some layers on the lattice and shift others by dp/2 (staggered).
bool onLattice(const LatticePoint& p, double dp) {
  for (double x : p.position) {
    const double i = x / dp - 0.5;
    if (std::abs(i - std::round(i)) > 1e-6) return false;
  }
  return true;
}

// fills[].surface_normal: the unit normal of the fill's free top (a layer parallel to a slope
// takes the slope's), or none for the plane normal to gravity.
std::optional<std::array<double, 3>> surfaceNormal(const ConfigNode& f, const Vec3& g) {
  if (!f.has("surface_normal")) return std::nullopt;
  Vec3 n = f.vector3("surface_normal", dim::kNone);
  const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(norm > 0))
    f.fail("surface_normal", "is the zero vector; give the normal of the fill's top");
  for (double& c : n) c /= norm;
  if (!(n[0] * g[0] + n[1] * g[1] + n[2] * g[2] < 0))
    f.fail("surface_normal",
           "must point against gravity (g . n < 0): it is the outward normal of the fill's top, "
           "on which the sand rests");
  return n;
}

// The lowest point of a primitive fill's volume along `up` (box corners; a vertical cylinder's
// lowest rim point).
double lowestHeight(const ConfigNode& f, const Vec3& up) {
  if (f.choice<FillShape>("shape") == FillShape::box) {
    const auto lo = f.vector3("min", dim::kLength), hi = f.vector3("max", dim::kLength);
    double lowest = std::numeric_limits<double>::max();
    for (int corner = 0; corner < 8; ++corner) {
      double h = 0;
      for (int a = 0; a < 3; ++a) h += ((corner >> a) & 1 ? hi[a] : lo[a]) * up[a];
      lowest = std::min(lowest, h);
    }
    return lowest;
  }
  const auto c = f.vector3("center", dim::kLength);
  const double r = f.quantity("radius", dim::kLength, Bounds::positive());
  const double h = f.quantity("height", dim::kLength, Bounds::positive());
  return c[0] * up[0] + c[1] * up[1] + c[2] * up[2] + std::min(0.0, h * up[2]) -
         r * std::hypot(up[0], up[1]);
}

// A fill on its way into the scene: its points, lattice and report, before sand that
// overlaps a wall's layers is taken out.
struct PendingFill {
  ConfigNode node;
  std::string name;
  std::vector<LatticePoint> points;
  Lattice lattice;
  std::optional<double> total_mass;
  std::vector<std::string> details;
  // The share of the fill's lattice points on the simulated side of the symmetry planes: a
  // fill given its total mass gets that share of it.
  double kept_fraction = 1.0;
  // The whole fill's thinnest body, measured before the cut (a slab or a half is thinner than
  // the body it stands for).
  std::optional<ThinnestBody> thinnest_whole;
};

// Removes the sand closer than `clearance` to any wall particle: such sand sits inside the
// wall's layers (a fill overlapping a wall, or an hcp fill against a wall on the cubic
// lattice) and two particles that close would blow the summed density up at the start.
// Returns the count removed per fill.
std::vector<std::size_t> removeSandInWalls(std::vector<PendingFill>& fills,
                                           const std::vector<LatticePoint>& wall_points,
                                           double clearance) {
  std::vector<std::size_t> removed(fills.size(), 0);
  if (wall_points.empty()) return removed;
  const NearestPoints walls(wall_points, clearance);
  for (std::size_t f = 0; f < fills.size(); ++f) {
    const std::size_t before = fills[f].points.size();
    std::erase_if(fills[f].points,
                  [&](const LatticePoint& p) { return walls.distance(p.position) < clearance; });
    removed[f] = before - fills[f].points.size();
  }
  return removed;
}

struct PendingWall {
  std::vector<LatticePoint> points;
  int id;
};

// The walls on the simulated side of the symmetry planes and within
// kSymmetryWallDepthSupports of them behind (what the sand's mirror images can see).
void cutWallsToSimulatedSide(const ConfigNode& root, const RunParameters& params,
                             std::vector<PendingWall>& walls,
                             std::vector<PartSummary>& wall_parts) {
  const double dp = params.particle_spacing;
  const double depth = kSymmetryWallDepthSupports * params.kernelSupportRadius();
  // The loads of mirrored walls are the real sand's reactions (sphpost doubles them), which the
  // Coulomb walls write apart from their mirror images' (walls/coulomb_wall.h).
  if (params.boundary_model != WallModel::coulomb)
    root.fail("symmetry", "symmetry planes need 'boundary: {model: coulomb}' (the " +
                              std::string(nameOf(params.boundary_model)) +
                              " walls' loads would count the mirror images' reactions)");
  const double m = params.material.density * dp * dp * dp;
  // The walls, all together, must be their own mirror image (one wall may be another's).
  std::vector<LatticePoint> all;
  for (const auto& w : walls) all.insert(all.end(), w.points.begin(), w.points.end());
  // A slab's face is checked only where the run keeps walls: a wall need not mirror itself
  // across the slab's faces beyond the other planes' cut.
  const auto& planes = params.symmetry_planes;
  std::vector<LatticePoint> kept = all;
  cutToSimulatedSide(kept, planes, depth);
  for (std::size_t k = 0; k < planes.size(); ++k)
    if (const std::string text =
            mirrorWarning("the walls",
                          isSlabPlane(planes, k) ? mirrorMismatch(kept, planes[k], dp, depth)
                                                 : mirrorMismatch(all, planes[k], dp),
                          planes[k]);
        !text.empty() && !wall_parts.empty()) {
      log::warn(text);
      wall_parts.front().details.push_back("warning: " + text);
    }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    cutToSimulatedSide(walls[w].points, params.symmetry_planes, depth);
    wall_parts[w].particles = walls[w].points.size();
    wall_parts[w].mass = m * static_cast<double>(walls[w].points.size());
  }
}

}  // namespace

BuiltScene buildScene(const ConfigNode& root, RunParameters& params) {
  BuiltScene scene;
  addStandardFields(scene.particles);
  const double dp = params.particle_spacing;
  const double rho0 = params.material.density;
  const int default_layers = static_cast<int>(std::ceil(params.kernelSupportRadius() / dp - 1e-9));
  const Packing default_packing = casePacking(root);
  const auto& g = params.gravity;
  const double g_norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  const Vec3 up = g_norm > 0 ? Vec3{-g[0] / g_norm, -g[1] / g_norm, -g[2] / g_norm} : Vec3{0, 0, 1};

  ParticleBudget budget;
  budget.max_particles =
      root.number("max_particles", ParticleBudget::kDefaultMaxParticles, Bounds::closed(1, 1e12));

  std::vector<PendingFill> fills;
  std::vector<MeshPartReport> fill_reports;
  for (const ConfigNode& f : root.list("fills")) {
    PendingFill fill{f, {}, {}, {}, {}, {}, 1.0, {}};
    fill.name = f.string("name", "fill" + std::to_string(fills.size()));
    MeshPartReport mesh_report;
    const bool mesh = isMeshPart(f);
    fill.points =
        mesh ? meshFillPoints(f, dp, default_packing, up, fill.lattice, mesh_report, budget)
             : fillPoints(f, dp, default_packing, fill.lattice, budget);
    budget.used += static_cast<double>(fill.points.size());
    if (fill.lattice.packing == Packing::hcp)
      mesh_report.notes.push_back("hexagonal close packing: " + std::to_string(dp) +
                                  " m between neighbours, dp^3/sqrt(2) per particle");
    // A hopper filled to a level: the sand up to `level` above the volume's lowest point,
    // heights measured against gravity (so the free surface is level in the world).
    if (const auto level = f.optionalQuantity("level", dim::kLength, Bounds::positive())) {
      if (!(g_norm > 0))
        f.fail("level",
               "a fill to a level measures heights against gravity, but gravity is "
               "zero: set gravity or remove 'level'");
      const double lowest = mesh ? mesh_report.lowest_height : lowestHeight(f, up);
      const double top = lowest + *level + 1e-9 * dp;
      std::erase_if(fill.points, [&](const LatticePoint& p) {
        return p.position[0] * up[0] + p.position[1] * up[1] + p.position[2] * up[2] > top;
      });
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "filled to %.4g m above its lowest point (%.4g m along -g), free surface "
                    "normal to g",
                    *level, lowest);
      mesh_report.notes.push_back(buf);
    }
    if (fill.points.empty())
      f.fail("shape", "the fill '" + fill.name + "' holds no lattice point at dp = " +
                          std::to_string(dp) + " m: make it larger than dp or lower dp");
    fill.total_mass = f.optionalQuantity("mass", dim::kMass, Bounds::positive());
    if (mesh) {
      fill.details = reportLines(mesh_report);
    } else {
      for (const auto& n : mesh_report.notes) fill.details.push_back(n);
    }
    fills.push_back(std::move(fill));
  }

  // Mirror planes: the sand behind them is left out. The sand, all fills together, must be
  // its own mirror image (else the run is of the mirrored twin: a warning that says so).
  params.symmetry_planes = parseSymmetry(root, dp);
  checkSlabWidths(root, params.symmetry_planes, params.neighbourListRadius());
  if (!params.symmetry_planes.empty()) {
    std::vector<LatticePoint> sand;
    for (const auto& fill : fills) sand.insert(sand.end(), fill.points.begin(), fill.points.end());
    const auto& planes = params.symmetry_planes;
    for (std::size_t k = 0; k < planes.size(); ++k)
      if (const std::string w = mirrorWarning(
              "the sand",
              mirrorMismatch(sand, planes[k], dp,
                             isSlabPlane(planes, k) ? params.neighbourListRadius()
                                                    : std::numeric_limits<double>::infinity()),
              planes[k]);
          !w.empty()) {
        log::warn(w);
        fills.front().details.push_back("warning: " + w);
      }
  }
  for (auto& fill : fills) {
    if (params.symmetry_planes.empty()) break;
    if (fill.lattice.packing == Packing::hcp)
      fill.node.fail("packing",
                     "a symmetry plane mirrors the cubic lattice only: give this fill "
                     "'packing: cubic' or leave out symmetry:");
    const double before = static_cast<double>(fill.points.size());
    fill.thinnest_whole = thinnestBody(fill.points, fill.lattice.layerSpacing());
    cutToSimulatedSide(fill.points, params.symmetry_planes, 0.0);
    fill.kept_fraction = static_cast<double>(fill.points.size()) / before;
    std::string sides;
    for (const auto& plane : params.symmetry_planes)
      sides += std::string(sides.empty() ? "" : ", ") + symmetrySideName(plane);
    fill.details.push_back("symmetry (" + sides + "): " + std::to_string(fill.points.size()) +
                           " of its " + std::to_string(static_cast<std::size_t>(before)) +
                           " lattice points simulated; sphpost reports the whole scene");
    if (fill.points.empty())
      fill.node.fail("shape", "the fill '" + fill.name +
                                  "' lies wholly behind the symmetry planes: change their "
                                  "'keep' side");
  }

  std::vector<PendingWall> walls;
  std::vector<PartSummary> wall_parts;
  if (root.has("walls")) {
    // Lattice points held by earlier walls: a mesh wall does not put a second particle on
    // them, nor a primitive wall on a mesh wall's (two particles at one place would break
    // the SPH sums). Primitive walls among themselves are left as they always were.
    std::unordered_set<std::uint64_t> held_by_mesh, held_by_primitive;
    for (const ConfigNode& w : root.list("walls")) {
      const std::string name = w.string("name", "wall" + std::to_string(params.wall_names.size()));
      const long layers = w.integer("layers", default_layers, Bounds::closed(1, 20));
      MeshPartReport mesh_report;
      const bool mesh = isMeshPart(w);
      auto points = mesh ? meshWallPoints(w, dp, static_cast<int>(layers), mesh_report, budget)
                         : wallPoints(w, dp, static_cast<int>(layers), budget);
      budget.used += static_cast<double>(points.size());
      const std::size_t before = points.size();
      if (mesh) {
        std::erase_if(points, [&](const LatticePoint& p) {
          const std::uint64_t key = latticeKeyOf(p, dp);
          return held_by_primitive.count(key) || !held_by_mesh.insert(key).second;
        });
      } else if (!held_by_mesh.empty()) {
        std::erase_if(points, [&](const LatticePoint& p) {
          return onLattice(p, dp) && held_by_mesh.count(latticeKeyOf(p, dp));
        });
      }
      if (!mesh)
        for (const auto& p : points)
          if (onLattice(p, dp)) held_by_primitive.insert(latticeKeyOf(p, dp));
      if (points.size() != before) {
        const std::string note = std::to_string(before - points.size()) +
                                 " lattice points already held by earlier walls left to them";
        if (mesh) {
          mesh_report.notes.push_back(note);
        } else {
          log::info("wall '" + name + "': " + note);
        }
      }
      const int id = static_cast<int>(params.wall_names.size());
      params.wall_names.push_back(name);
      // Coulomb walls: this wall's friction angle against the sand (default: boundary's).
      const double friction = w.quantity("friction_angle", dim::kAngle, params.wall_friction_angle,
                                         Bounds::closed(0.0, 1.5533430342749532));  // 89 deg
      if (w.has("friction_angle") && params.boundary_model != WallModel::coulomb)
        w.fail("friction_angle",
               "a wall's friction angle needs 'boundary: {model: coulomb}' (the " +
                   std::string(nameOf(params.boundary_model)) +
                   " walls take their friction from the sand's own strength)");
      params.wall_friction_angles.push_back(friction);
      const double m = rho0 * dp * dp * dp;
      wall_parts.push_back({name,
                            "wall",
                            points.size(),
                            m * static_cast<double>(points.size()),
                            mesh ? reportLines(mesh_report) : std::vector<std::string>{},
                            {}});
      if (mesh && mesh_report.side.rfind("inside", 0) == 0) {
        wall_parts.back().thinnest = thinnestBody(points, dp);
        wall_parts.back().mesh_pieces = mesh_report.check.shells;
      }
      walls.push_back({std::move(points), id});
    }
  }

  if (!params.symmetry_planes.empty()) cutWallsToSimulatedSide(root, params, walls, wall_parts);

  // Sand inside a wall's layers: closer to a wall particle than half the spacing (on one
  // lattice sand and walls are dp apart or at one place).
  {
    std::vector<LatticePoint> all_walls;
    for (const auto& w : walls) all_walls.insert(all_walls.end(), w.points.begin(), w.points.end());
    const auto removed = removeSandInWalls(fills, all_walls, 0.5 * dp);
    for (std::size_t f = 0; f < fills.size(); ++f) {
      if (removed[f] == 0) continue;
      const std::string text =
          "fill '" + fills[f].name + "': " + std::to_string(removed[f]) +
          " particles closer than dp/2 to a wall particle were removed (they lie in a wall's "
          "layers" +
          (fills[f].lattice.packing == Packing::hcp
               ? std::string(", or an hcp fill meets a wall on the cubic lattice")
               : std::string(": the fill overlaps a wall; move or shrink it")) +
          ")";
      log::warn(text);
      fills[f].details.push_back("warning: " + text);
      if (fills[f].points.empty())
        fills[f].node.fail("shape", "every particle of the fill '" + fills[f].name +
                                        "' lies in a wall's layers: the fill is inside a "
                                        "wall; move it into the sand's space");
    }
  }

  double zmin = std::numeric_limits<double>::max(), zmax = std::numeric_limits<double>::lowest();
  for (auto& fill : fills) {
    const double n = static_cast<double>(fill.points.size());
    const double m = fill.total_mass ? *fill.total_mass * fill.kept_fraction / n
                                     : rho0 * fill.lattice.volumePerSite();
    scene.fill_ranges.push_back({fill.name, scene.particles.size(), fill.points.size(),
                                 fill.node.choice("initial_stress", InitialStress::geostatic),
                                 fill.node.number("k0", -1.0, Bounds{-1.0}),
                                 surfaceNormal(fill.node, params.gravity),
                                 fill.lattice.layerSpacing()});
    if (scene.fill_ranges.back().k0 < 0 && fill.node.has("k0"))
      fill.node.fail("k0", "must be 0 or more (sigma_h / sigma_v); leave it out for nu/(1 - nu)");
    appendParticles(scene.particles, fill.points, kSand, -1, m, rho0);
    scene.parts.push_back({fill.name, "fill", fill.points.size(), m * n, fill.details, {}});
    scene.parts.back().thinnest = fill.thinnest_whole
                                      ? *fill.thinnest_whole
                                      : thinnestBody(fill.points, fill.lattice.layerSpacing());
    const double half = 0.5 * fill.lattice.layerSpacing();
    for (const auto& p : fill.points) {
      zmin = std::min(zmin, p.position[2] - half);
      zmax = std::max(zmax, p.position[2] + half);
    }
  }
  scene.fill_bottom = zmin;
  scene.fill_top = zmax;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    appendParticles(scene.particles, walls[w].points, kWall, walls[w].id, rho0 * dp * dp * dp,
                    rho0);
    scene.parts.push_back(std::move(wall_parts[w]));
  }

  params.max_height = zmax - zmin;
  // The drop: from the highest sand particle to the lowest particle of the scene, along g
  // (the free-fall speed over it bounds the sand's speed: stiffness model mach).
  if (g_norm > 0) {
    const auto px = scene.particles.f64(field::kPosition, 0),
               py = scene.particles.f64(field::kPosition, 1),
               pz = scene.particles.f64(field::kPosition, 2);
    const auto kind = scene.particles.i32(field::kKind);
    double top = -std::numeric_limits<double>::max(), bottom = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
      const double height = px[i] * up[0] + py[i] * up[1] + pz[i] * up[2];
      bottom = std::min(bottom, height);
      if (kind[i] == kSand) top = std::max(top, height);
    }
    params.drop_height = std::max(0.0, top - bottom);
  }
  scene.wall_gaps =
      findWallGaps(scene.particles, params.wall_names, dp, params.kernelSupportRadius() + 2 * dp);

  // The domain: given, or the particles' box grown on every side.
  const auto x = scene.particles.f64(field::kPosition, 0);
  const auto y = scene.particles.f64(field::kPosition, 1);
  const auto z = scene.particles.f64(field::kPosition, 2);
  std::array<double, 3> lo{*std::min_element(x.begin(), x.end()),
                           *std::min_element(y.begin(), y.end()),
                           *std::min_element(z.begin(), z.end())};
  std::array<double, 3> hi{*std::max_element(x.begin(), x.end()),
                           *std::max_element(y.begin(), y.end()),
                           *std::max_element(z.begin(), z.end())};
  if (auto d = root.optionalChild("domain")) {
    params.domain_min = d->vector3("min", dim::kLength);
    params.domain_max = d->vector3("max", dim::kLength);
    params.domain_outflow = d->choice("outflow", params.domain_outflow);
    for (int a = 0; a < 3; ++a)
      if (!(params.domain_max[a] > params.domain_min[a]))
        d->fail("max", "the domain's max must exceed its min on every axis");
    for (int a = 0; a < 3; ++a)
      if (lo[a] < params.domain_min[a] || hi[a] > params.domain_max[a])
        d->fail("min", "the domain box does not hold every particle of the scene (particles span " +
                           std::to_string(lo[a]) + " .. " + std::to_string(hi[a]) + " m on axis " +
                           std::to_string(a) + ")");
  } else {
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const double margin = 0.25 * extent + 4.0 * dp;
    for (int a = 0; a < 3; ++a) {
      params.domain_min[a] = lo[a] - margin;
      params.domain_max[a] = hi[a] + margin;
    }
  }
  scene.particles.shrinkToFit();  // the parts were appended one by one
  return scene;
}

}  // namespace scree::geometry
