// SPDX-License-Identifier: Apache-2.0
#pragma once
// A plain triangle mesh and what Scree does with it: read it (assimp for mesh formats, gmsh
// with OpenCASCADE for CAD), check it, repair simple defects on request, transform it. No
// CGAL, gmsh or assimp type appears here: those stay in a few .cpp files of libs/geometry.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace scree::geometry {

using Vec3 = std::array<double, 3>;

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into vertices
};

// Mesh formats through assimp: STL (ascii and binary), OBJ, PLY, OFF and the other formats
// assimp reads. Coordinates come as written in the file. Throws scree::Error naming the file
// when it cannot be read, holds no triangle, or has a non-finite coordinate.
TriangleMesh readMeshFile(const std::string& path);

// CAD through gmsh's OpenCASCADE kernel: STEP/IGES (converted to metres, as they state their
// unit), BREP and gmsh .geo sources (coordinates as written). Tessellated with triangles no
// longer than max_edge (in the file's length unit for BREP/.geo, metres for STEP/IGES) and
// at least 24 per full turn of curvature. notes receives what the reader found (e.g. that
// the file holds surfaces but no solid). Throws scree::Error naming the file.
// geo_parameters (a .geo source only): numbers defined before the file is read, so that its
// `If (!Exists(name)) name = ...; EndIf` defaults give way to them, as gmsh -setnumber does;
// each must be one of geoParameterNames(path). They do not outlive the call.
TriangleMesh readCadFile(const std::string& path, double max_edge, std::vector<std::string>& notes,
                         const std::vector<std::pair<std::string, double>>& geo_parameters = {});

// The parameters of a gmsh .geo source: the names it tests with Exists(name) (comments
// skipped), in the order they first appear. Throws scree::Error when the file cannot be read.
std::vector<std::string> geoParameterNames(const std::string& path);

// True for .step .stp .iges .igs .brep .brp .geo (read with readCadFile).
bool isCadFile(const std::string& path);
// True for the CAD formats that carry their own length unit (STEP, IGES).
bool cadFileStatesUnit(const std::string& path);

struct BoundaryLoop {
  Vec3 first_vertex{};  // coordinates of one vertex on the hole's rim
  std::size_t edges = 0;
};

// What checkMesh found. Counts are of triangles (or edges where said).
struct MeshCheck {
  std::size_t vertices = 0, triangles = 0;
  std::size_t duplicate_vertices = 0;       // vertices at exactly the same place as another
  std::size_t degenerate_triangles = 0;     // zero area (repeated or collinear vertices)
  std::size_t duplicate_triangles = 0;      // same three vertices as another triangle
  std::size_t non_manifold_edges = 0;       // edges shared by more than two triangles
  std::size_t misoriented_edges = 0;        // edges whose two triangles disagree on orientation
  std::size_t self_intersecting_pairs = 0;  // pairs of triangles that cross each other
  std::vector<BoundaryLoop> holes;          // boundary edge loops; empty for a closed mesh
  double signed_volume = 0;                 // m^3 after the transform; < 0: normals point inward
  std::size_t shells = 0;                   // connected pieces (triangles sharing a vertex)
  Vec3 box_min{}, box_max{};

  bool closed() const { return holes.empty() && non_manifold_edges == 0; }
  bool hasDefects() const {
    return duplicate_vertices || degenerate_triangles || duplicate_triangles || misoriented_edges ||
           self_intersecting_pairs || non_manifold_edges;
  }
  std::string summary() const;    // one line: closed/open, defects
  std::string holesText() const;  // where the holes are, for messages
};

// Checks with CGAL Polygon Mesh Processing (self-intersections) and edge counting.
MeshCheck checkMesh(const TriangleMesh& mesh);

// Repairs duplicate vertices and triangles, degenerate triangles and inconsistent
// orientation (CGAL orient_polygon_soup; closed meshes are turned to bound their volume with
// outward normals). Returns a line per kind of change made.
std::vector<std::string> repairMesh(TriangleMesh& mesh);

// Scale (uniform), then rotate about x, y, z (radians, in that order), then translate.
void transformMesh(TriangleMesh& mesh, double scale, const Vec3& rotate_xyz, const Vec3& translate);

// Meshes made in code, for tests and benchmarks (outward normals, closed).
TriangleMesh makeUvSphere(const Vec3& center, double radius, int segments, int rings);
TriangleMesh makeTorus(const Vec3& center, double major_radius, double minor_radius, int segments,
                       int tube_segments);

// The point of triangle (a, b, c) closest to p (Ericson, Real-Time Collision Detection 5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

bool writeAsciiStl(const TriangleMesh& mesh, const std::string& path);

}  // namespace scree::geometry
