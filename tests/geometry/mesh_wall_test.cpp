// SPDX-License-Identifier: Apache-2.0
// Walls from meshes: no gap wider than dp on curved faces, edges, corners and thin plates;
// particles on the solid side only, normals into the sand's side.
#include <functional>
#include <numbers>
#include <set>

#include "geometry_test_util.h"
#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/geometry/mesh_parts.h"
#include "scree/geometry/mesh_query.h"
#include "scree/geometry/scene_builder.h"

namespace scree::geometry::test {
namespace {

constexpr double kDp = 0.005;
constexpr int kLayers = 3;

// A closed upright cylinder of `segments` flat sides (coarse on purpose: edges between
// facets are where gaps would open).
TriangleMesh coarseCylinder(double radius, double height, int segments) {
  TriangleMesh m;
  for (int s = 0; s < segments; ++s) {
    const double phi = 2 * std::numbers::pi * (s + 0.3) / segments;
    m.vertices.push_back({radius * std::cos(phi), radius * std::sin(phi), 0});
    m.vertices.push_back({radius * std::cos(phi), radius * std::sin(phi), height});
  }
  const auto bottom = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back({0, 0, 0});
  m.vertices.push_back({0, 0, height});
  for (int s = 0; s < segments; ++s) {
    const auto a = static_cast<std::uint32_t>(2 * s),
               b = static_cast<std::uint32_t>(2 * ((s + 1) % segments));
    m.triangles.push_back({a, b, b + 1});
    m.triangles.push_back({a, b + 1, a + 1});
    m.triangles.push_back({bottom, b, a});
    m.triangles.push_back({bottom + 1, a + 1, b + 1});
  }
  return m;
}

// The largest distance from any point of the surface to its nearest wall particle.
double largestSurfaceGap(const TriangleMesh& mesh, const std::vector<LatticePoint>& wall) {
  const NearestPoints nearest(wall, 2 * kDp);
  double worst = 0;
  for (const auto& s : surfaceSamples(mesh, kDp / 4)) worst = std::max(worst, nearest.distance(s));
  return worst;
}

struct GapCheck {
  std::size_t missing = 0;     // solid-side lattice points within layers dp not in the wall
  std::size_t fluid_near = 0;  // fluid lattice points within dp/2 of the surface
  double worst_fluid_gap = 0;  // their largest distance to a wall particle
};

// Brute force over every lattice point around the mesh, independent of the band's own
// candidate search: the wall must hold every lattice point on the solid side within
// layers dp of the surface (so the wall is whole, layers deep, everywhere), and every fluid
// point within dp/2 of the surface must have a wall particle within dp.
GapCheck checkGaps(const MeshQuery& query, const std::vector<LatticePoint>& wall,
                   const std::function<bool(const Vec3&, const ClosestPoint&)>& solid_side) {
  std::set<std::array<long, 3>> in_wall;
  for (const auto& p : wall)
    in_wall.insert({std::lround(p.position[0] / kDp - 0.5), std::lround(p.position[1] / kDp - 0.5),
                    std::lround(p.position[2] / kDp - 0.5)});
  const NearestPoints nearest(wall, 2 * kDp);
  Vec3 lo = query.mesh().vertices[0], hi = lo;
  for (const auto& v : query.mesh().vertices)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], v[a]);
      hi[a] = std::max(hi[a], v[a]);
    }
  GapCheck out;
  const double band = kLayers * kDp;
  for (long k = std::lround((lo[2] - band) / kDp) - 2; k <= std::lround((hi[2] + band) / kDp) + 2;
       ++k)
    for (long j = std::lround((lo[1] - band) / kDp) - 2; j <= std::lround((hi[1] + band) / kDp) + 2;
         ++j)
      for (long i = std::lround((lo[0] - band) / kDp) - 2;
           i <= std::lround((hi[0] + band) / kDp) + 2; ++i) {
        const Vec3 p{(static_cast<double>(i) + 0.5) * kDp, (static_cast<double>(j) + 0.5) * kDp,
                     (static_cast<double>(k) + 0.5) * kDp};
        const ClosestPoint c = query.closest(p);
        if (c.distance > band) continue;
        if (solid_side(p, c)) {
          if (c.distance <= band * (1 - 1e-9) && !in_wall.count({i, j, k})) ++out.missing;
        } else if (c.distance < 0.5 * kDp) {
          ++out.fluid_near;
          out.worst_fluid_gap = std::max(out.worst_fluid_gap, nearest.distance(p));
        }
      }
  return out;
}

TEST(MeshWall, CoarseCylinderHasNoGapWiderThanDp) {
  const TriangleMesh mesh = coarseCylinder(0.05, 0.1, 10);
  const MeshQuery query(mesh);
  const auto wall = latticeWallBand(query, kDp, kLayers, WallSide::inside, true);
  ASSERT_FALSE(wall.empty());
  const GapCheck gaps =
      checkGaps(query, wall, [&](const Vec3& p, const ClosestPoint&) { return query.inside(p); });
  EXPECT_EQ(gaps.missing, 0u);
  EXPECT_GT(gaps.fluid_near, 100u);
  EXPECT_LE(gaps.worst_fluid_gap, kDp * (1 + 1e-9));  // one lattice step
  // Every point of the surface lies in a lattice cell with a solid corner: within a cell
  // diagonal (sqrt(3) dp) of a particle, at faces, edges and rims alike.
  EXPECT_LE(largestSurfaceGap(mesh, wall), std::sqrt(3.0) * kDp);
  for (const auto& p : wall) {
    // On the solid side, within layers dp of the surface, normal towards the surface.
    ASSERT_TRUE(query.inside(p.position));
    const ClosestPoint c = query.closest(p.position);
    ASSERT_LE(c.distance, kLayers * kDp * (1 + 1e-9));
    double towards = 0;
    for (int k = 0; k < 3; ++k) towards += p.normal[k] * (c.point[k] - p.position[k]);
    ASSERT_GE(towards, 0.999 * c.distance);
  }
}

// A V-shaped corner: two planes z = |x| tan 40 deg (an open surface of 4 triangles, normals
// up into the V), layers below. Gap checks, no particle above the surface, and the band is
// layers dp thick under the crease (within one lattice step).
TEST(MeshWall, VCornerHasNoGapAndStaysBelowTheSurface) {
  const double slope = std::tan(40.0 * std::numbers::pi / 180.0);
  TriangleMesh v;
  v.vertices = {{-0.1, 0, 0.1 * slope},   {0, 0, 0},   {0.1, 0, 0.1 * slope},
                {-0.1, 0.1, 0.1 * slope}, {0, 0.1, 0}, {0.1, 0.1, 0.1 * slope}};
  v.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  const MeshQuery query(v);
  const auto wall = latticeWallBand(query, kDp, kLayers, WallSide::below, true);
  // Solid side: under the faces (not beyond the rim, where the layers stop).
  const GapCheck gaps = checkGaps(query, wall, [&](const Vec3& p, const ClosestPoint& c) {
    return !c.on_rim && p[2] < std::abs(p[0]) * slope;
  });
  EXPECT_EQ(gaps.missing, 0u);
  EXPECT_GT(gaps.fluid_near, 100u);
  EXPECT_LE(gaps.worst_fluid_gap, kDp * (1 + 1e-9));  // one lattice step
  EXPECT_LE(largestSurfaceGap(v, wall), std::sqrt(3.0) * kDp);
  double lowest_under_crease = 1;
  for (const auto& p : wall) {
    const auto& x = p.position;
    ASSERT_LT(x[2], std::abs(x[0]) * slope + 1e-12) << "a wall particle above the V";
    if (std::abs(x[0]) < kDp && x[1] > 0.02 && x[1] < 0.08)
      lowest_under_crease = std::min(lowest_under_crease, x[2]);
    ASSERT_GT(p.normal[2], 0.0) << x[0] << " " << x[1] << " " << x[2];  // normals point up into the V
  }
  EXPECT_NEAR(lowest_under_crease, -kLayers * kDp, kDp);
}

// A stake 1 cm thick at dp = 5 mm (a closed plate, thinner than 3 layers) turned 30 deg
// about z: every lattice point inside it is a wall particle (solid), and the gap checks.
TEST(MeshWall, ThinPlateIsSolid) {
  TriangleMesh plate = boxMesh({0, 0, 0}, {0.01, 0.2, 0.2});
  transformMesh(plate, 1.0, {0, 0, 30 * std::numbers::pi / 180}, {0.0011, 0.0023, 0});
  const MeshQuery query(plate);
  const auto wall = latticeWallBand(query, kDp, kLayers, WallSide::inside, true);
  const auto solid = latticeInsideMesh(query, kDp);
  EXPECT_EQ(wall.size(), solid.size());
  EXPECT_GT(wall.size(), 2u * 40 * 40 * 8 / 10);  // about 2 points across, 40 x 40 along
  const GapCheck gaps =
      checkGaps(query, wall, [&](const Vec3& p, const ClosestPoint&) { return query.inside(p); });
  EXPECT_EQ(gaps.missing, 0u);
  EXPECT_LE(gaps.worst_fluid_gap, kDp * (1 + 1e-9));  // one lattice step
  EXPECT_LE(largestSurfaceGap(plate, wall), std::sqrt(3.0) * kDp);
}

// A gate across a chute, as in the cylinder chute: floor z = 0 (flow above), a side wall
// y = -0.1 (flow at y > -0.1) and a gate plate x = 0.1 from z = 0.02 up (the hopper at x <
// 0.1, solid behind it), three open rectangles with normals into the flow. Behind the gate,
// its layers must run right up to the side wall: those points are nearer the side wall, on
// its flow side, and a rule that asks the nearest face alone leaves a hole there (grains
// crossed into the gate through it at dp 4 mm). No wall particle is in the flow: not in the
// hopper, not under the gate's lower edge.
TEST(MeshWall, GateMeetingASideWallHasItsLayersUpToTheWall) {
  TriangleMesh chute;
  const auto rectangle = [&](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const auto base = static_cast<std::uint32_t>(chute.vertices.size());
    chute.vertices.insert(chute.vertices.end(), {a, b, c, d});
    chute.triangles.push_back({base, base + 1, base + 2});
    chute.triangles.push_back({base, base + 2, base + 3});
  };
  rectangle({0, -0.1, 0}, {0.2, -0.1, 0}, {0.2, 0.1, 0}, {0, 0.1, 0});          // normal +z
  rectangle({0, -0.1, 0}, {0, -0.1, 0.1}, {0.2, -0.1, 0.1}, {0.2, -0.1, 0});    // normal +y
  rectangle({0.1, -0.1, 0.02}, {0.1, -0.1, 0.1}, {0.1, 0.1, 0.1}, {0.1, 0.1, 0.02});  // -x
  const MeshQuery query(chute);
  const auto wall = latticeWallBand(query, kDp, kLayers, WallSide::below, true);
  std::set<std::array<long, 3>> in_wall;
  for (const auto& p : wall) {
    const auto& x = p.position;
    in_wall.insert({std::lround(x[0] / kDp - 0.5), std::lround(x[1] / kDp - 0.5),
                    std::lround(x[2] / kDp - 0.5)});
    const bool in_flow = x[2] > 0 && x[1] > -0.1 && (x[0] < 0.1 || x[2] < 0.02);
    ASSERT_FALSE(in_flow) << "a wall particle in the flow at (" << x[0] << ", " << x[1] << ", "
                          << x[2] << ")";
  }
  // Behind the gate: x in (0.1, 0.1 + 3 dp), across the whole chute, clear of the gate's
  // upper and lower edges (whose layers stop at the rim).
  std::size_t behind = 0, missing = 0, missing_near_side_wall = 0;
  for (long i = 20; i < 23; ++i)
    for (long j = -20; j < 20; ++j)
      for (long k = 5; k < 19; ++k) {
        ++behind;
        if (in_wall.count({i, j, k})) continue;
        ++missing;
        if (j < -20 + kLayers) ++missing_near_side_wall;
      }
  EXPECT_EQ(behind, 3u * 40 * 14);
  EXPECT_EQ(missing_near_side_wall, 0u);
  EXPECT_EQ(missing, 0u);
}

// Two walls of particles on the lattice, surfaces at z = 0 (solid below) and z = 0.03 m
// (solid above): the gap reported is 0.03 m within dp/2; walls further apart than the reach
// are not reported.
TEST(WallGaps, GapBetweenTwoWallsIsTheSurfaceDistance) {
  ParticleSet set;
  addStandardFields(set);
  std::vector<std::array<double, 4>> particles;  // x, y, z, wall
  for (int i = 0; i < 10; ++i)
    for (int layer = 0; layer < 3; ++layer) {
      const double x = (i + 0.5) * kDp;
      particles.push_back({x, 0.0025, -(layer + 0.5) * kDp, 0});
      particles.push_back({x, 0.0025, 0.03 + (layer + 0.5) * kDp, 1});
    }
  set.resize(particles.size());
  auto x = set.f64(field::kPosition, 0), y = set.f64(field::kPosition, 1),
       z = set.f64(field::kPosition, 2);
  auto kind = set.i32(field::kKind), wall = set.i32(field::kWallId);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    x[i] = particles[i][0];
    y[i] = particles[i][1];
    z[i] = particles[i][2];
    kind[i] = kWall;
    wall[i] = static_cast<std::int32_t>(particles[i][3]);
  }
  const auto gaps = findWallGaps(set, {"floor", "roof"}, kDp, 0.05);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_EQ(gaps[0].first, "floor");
  EXPECT_EQ(gaps[0].second, "roof");
  EXPECT_NEAR(gaps[0].gap, 0.03, 0.5 * kDp);
  EXPECT_TRUE(findWallGaps(set, {"floor", "roof"}, kDp, 0.02).empty());
}

class MeshWallKeys : public ScratchTest {};

// An open surface in a case: default side below, wall side keys read, normals up.
TEST_F(MeshWallKeys, OpenSurfaceDefaultsToBelow) {
  TriangleMesh floor;
  floor.vertices = {{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.1, 0}, {0, 0.1, 0}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  ASSERT_TRUE(writeAsciiStl(floor, path("floor.stl")));
  const auto file = caseWith("walls", "shape: mesh\n    file: floor.stl");
  MeshPartReport report;
  const auto wall = meshWallPoints(file.root().list("walls")[0], kDp, kLayers, report);
  ASSERT_FALSE(wall.empty());
  for (const auto& p : wall) {
    ASSERT_LT(p.position[2], 0.0);
    ASSERT_GT(p.position[2], -kLayers * kDp - kDp);
  }
  EXPECT_NE(report.side.find("below"), std::string::npos);
  EXPECT_EQ(report.check.holes.size(), 1u);
}

// A stake (closed box) standing through an open floor mesh and a primitive cylinder through
// it too: built as a scene, no two wall particles share a place, the stake keeps its
// particles above the floor's layers, and the pre-flight finds the walls touching (gap 0).
TEST_F(MeshWallKeys, OverlappingWallsShareNoParticle) {
  TriangleMesh floor;
  floor.vertices = {{0, 0, 0}, {0.2, 0, 0}, {0.2, 0.2, 0}, {0, 0.2, 0}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  ASSERT_TRUE(writeAsciiStl(floor, path("floor.stl")));
  ASSERT_TRUE(writeAsciiStl(boxMesh({0.1, 0.1, -0.05}, {0.11, 0.11, 0.1}), path("stake.stl")));
  const std::string text =
      "name: t\nunits: SI\ndp: 0.005\nmaterial: {rho: 1500, E: 5e6, nu: 0.3, phi: 30}\n"
      "time: {end: 0.01, output_interval: 0.01}\n"
      "fills:\n  - {shape: box, min: [0.02, 0.02, 0], max: [0.06, 0.06, 0.04]}\n"
      "walls:\n  - {name: floor, shape: mesh, file: floor.stl}\n"
      "  - {name: stake, shape: mesh, file: stake.stl}\n"
      "  - {name: post, shape: cylinder, center: [0.15, 0.15, -0.02], radius: 0.01, height: 0.1}\n";
  const auto file = CaseFile::fromString(text, path("case.yaml"));
  RunParameters params = parseRunParameters(file.root());
  const BuiltScene scene = buildScene(file.root(), params);
  file.requireAllUsed();
  std::set<std::array<long, 3>> places;
  const auto x = scene.particles.f64(field::kPosition, 0),
             y = scene.particles.f64(field::kPosition, 1),
             z = scene.particles.f64(field::kPosition, 2);
  const auto kind = scene.particles.i32(field::kKind);
  std::size_t walls = 0;
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    if (kind[i] != kWall) continue;
    ++walls;
    // Twice the lattice index: staggered primitive layers sit at half steps.
    ASSERT_TRUE(places
                    .insert({std::lround(2 * x[i] / kDp), std::lround(2 * y[i] / kDp),
                             std::lround(2 * z[i] / kDp)})
                    .second)
        << "two wall particles at (" << x[i] << ", " << y[i] << ", " << z[i] << ")";
  }
  EXPECT_GT(walls, 40u * 40 * 3);
  ASSERT_FALSE(scene.wall_gaps.empty());
  EXPECT_EQ(scene.wall_gaps.front().gap, 0.0);
}

}  // namespace
}  // namespace scree::geometry::test
