// SPDX-License-Identifier: Apache-2.0
// Mesh files that broke the mesh reader (found by the mesh_reader fuzz target, tests/fuzz),
// read through readMeshFile as sphprep does: each must be a scree::Error naming the file, not
// an abort inside assimp. Each is in the seed corpus too (tests/fuzz/corpus/mesh_reader/,
// where the first byte picks the extension).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scree/core/error.h"
#include "scree/geometry/mesh.h"

namespace scree::geometry {
namespace {

std::string writeTemp(const std::string& name, const std::string& bytes) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("scree_mesh_regress_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

// The message readMeshFile throws for these bytes ("" if it reads them); removes the file.
std::string readError(const std::string& name, const std::string& bytes) {
  const std::string path = writeTemp(name, bytes);
  std::string what;
  try {
    (void)readMeshFile(path);
  } catch (const Error& e) {
    what = e.what();
  }
  std::filesystem::remove(path);
  return what;
}

using ::testing::HasSubstr;

TEST(MeshFuzzRegressions, OffFaceWithUnreadIndicesIsAnError) {
  // 2 vertices, 4 faces, one naming vertex 3: assimp's triangulation asserted (abort).
  const std::string path =
      writeTemp("bad.off", "OFF\n2 4 0\n0 1 0 0 1 3\n3 0 3 2\n3 3 2\nf 1 2 4\nf 1 4 1 2 3\n");
  try {
    (void)readMeshFile(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(path + ": cannot read the mesh"));
  }
  std::filesystem::remove(path);
}

// Headers that announce far more elements than the file holds: assimp reserved memory for all
// of them (an OFF or PLY of 1e9 vertices asked for 12 GB). Each is refused before assimp reads
// it, whatever the extension, and the message names the file and the count.
TEST(MeshFuzzRegressions, HugeAnnouncedCountsAreRefusedBeforeReading) {
  std::string what = readError("huge.off", "OFF\n1037037027 1 0\n0 0 0\n");
  EXPECT_THAT(what, HasSubstr("huge.off: its header announces 1037037027 vertices"));
  EXPECT_THAT(what, HasSubstr("truncated or its header is corrupt"));
  // A count followed by junk: assimp reads its leading digits.
  EXPECT_THAT(readError("junk_count.off", "OFF\n1037037027 1\xff\xff 0\n0 0 0\n"),
              HasSubstr("the vertex and face counts as whole numbers"));
  // Read as assimp reads it: "OFF" needs no space before the counts, and an .off file may
  // have no keyword at all (CI's fuzz step found the first: assimp asked for 24 GB).
  EXPECT_THAT(readError("glued.off", "OFF000000000001976339691\n  70 0\n"),
              HasSubstr("glued.off: its header announces 1976339691 vertices"));
  EXPECT_THAT(readError("no_keyword.off", "# counts only\n1976339691 70 0\n"),
              HasSubstr("no_keyword.off: its header announces 1976339691 vertices"));
  EXPECT_THAT(readError("prefixed.off", "STCNOFF 1976339691 70 0\n"),
              HasSubstr("announces 1976339691 vertices"));
  const std::string ply_head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 2000000000\n"
      "property list uchar int vertex_indices\nend_header\n";
  EXPECT_THAT(readError("huge.ply", ply_head + std::string(4 * 12 + 13, '\0')),
              HasSubstr("huge.ply: its header announces 2000000000 'face' elements"));
  EXPECT_THAT(readError("ply_named.obj",
                        "ply\nformat ascii 1.0\nelement vertex 900000000\nproperty float x\n"
                        "end_header\n0\n"),
              HasSubstr("announces 900000000 'vertex' elements"));
}

// A damaged PLY header (an element without a count, NUL bytes, no end_header) made assimp's
// PLY reader read out of bounds (SEGV): the header is checked word by word first.
TEST(MeshFuzzRegressions, DamagedPlyHeaderIsRefusedBeforeReading) {
  const std::string damaged(
      "ply\nformat ascii 1.0\nelement vert\x03OFF\n4ex 4\n"
      "property float x\0\0\0 4 \0\0"
      "0",
      69);
  std::string what = readError("damaged.ply", damaged);
  EXPECT_THAT(what, HasSubstr("damaged.ply: PLY header line 3"));
  EXPECT_THAT(what, HasSubstr("not printable"));
  EXPECT_THAT(
      readError("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"),
      HasSubstr("no end_header"));
  // assimp takes the magic in any case and after leading line ends, and its parser looped for
  // ever on this header, which has no end_header (CI's fuzz step: a timeout). Checked too, and
  // under any extension, since assimp picks its PLY reader by content.
  const std::string mixed_case =
      "plY\nformat ascii 1.0\nelement vertex 4\nproperty float y\nproperty float z\n"
      "element face 4\npropeder\n0 0 0\n1 0 0\n";
  EXPECT_THAT(readError("mixed_case.ply", mixed_case),
              HasSubstr("mixed_case.ply: PLY header line 7"));
  EXPECT_THAT(readError("mixed_case.obj", "\n\n" + mixed_case),
              HasSubstr("unknown keyword 'propeder'"));
  EXPECT_THAT(readError("no_magic.ply", "format ascii 1.0\nend_header\n"),
              HasSubstr("no_magic.ply: a PLY file starts with the word 'ply'"));
}

// A PLY face whose index count is damaged ("3XXX..."): assimp's reader marked the mesh as
// holding polygons while every face it kept had at most 3 indices, and its triangulation
// asserted (abort). The primitive types are now taken from the faces.
TEST(MeshFuzzRegressions, PlyWithDamagedFaceCountDoesNotAbort) {
  const std::string path = writeTemp(
      "damaged_face.ply",
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3" +
          std::string(50, 'X') + "\n" + std::string(19, 'X') + " 0 1 3\n3 0 3 2\n3 1 2 3\n");
  try {
    const TriangleMesh mesh = readMeshFile(path);
    // What assimp salvaged: triangles of the tetrahedron only, on its 4 vertices.
    EXPECT_LE(mesh.triangles.size(), 4u);
    EXPECT_LE(mesh.vertices.size(), 4u);
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
  std::filesystem::remove(path);
}

// A PLY whose face list the ascii reader turned into four faces of no index (a second header
// in the body; fuzzing, tests/fuzz/corpus/mesh_reader/regress_ply_empty_faces_assert):
// assimp's triangulation asserted and aborted. Now an error naming the file and the face.
TEST(MeshFuzzRegressions, PlyWithEmptyFacesIsAnError) {
  const std::string bytes =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1  1\n3 0 1 t face 4\nproperty li\x01" +
      std::string(1, '\0') + "U|\nc\xc3\x80 int vertex_indices\nend_header\n0 0 0\n1 0 0\n";
  const std::string what = readError("empty_faces.ply", bytes);
  EXPECT_THAT(what, HasSubstr("empty_faces.ply"));
  EXPECT_THAT(what, HasSubstr("lists no vertices"));
}

// The same checks let well-formed files through.
TEST(MeshFuzzRegressions, AnnouncedCountsThatFitAreRead) {
  const std::string path = writeTemp("tet.off",
                                     "OFF\n# a tetrahedron\n4 4 0\n0 0 0\n0.1 0 0\n0 0.1 0\n"
                                     "0 0 0.1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(readMeshFile(path).triangles.size(), 4u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace scree::geometry
