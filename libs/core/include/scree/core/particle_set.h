// SPDX-License-Identifier: Apache-2.0
#pragma once
// Structure of arrays of named, typed per-particle fields. The field list drives I/O:
// a field declared here is written to frames and checkpoints without new I/O code.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace scree {

enum class FieldType : int { Float64 = 0, Int32 = 1 };

struct FieldSpec {
  std::string name;
  FieldType type = FieldType::Float64;
  int components = 1;         // 1 scalar, 3 vector, 6 symmetric tensor (xx yy zz xy yz zx)
  std::string unit;           // SI unit, for files and reports
  bool in_frames = true;      // written to every output frame
  bool in_checkpoint = true;  // needed to resume bit-identically
};

class ParticleSet {
 public:
  // Declares a field; all components start at zero for existing particles.
  void addField(const FieldSpec& spec);
  bool hasField(std::string_view name) const;
  const FieldSpec& spec(std::string_view name) const;
  const std::vector<FieldSpec>& fields() const { return specs_; }

  std::size_t size() const { return size_; }
  void resize(std::size_t n);
  // Returns every column's spare capacity (growing by resize or append can leave up to twice
  // the size allocated): for a set that is built and will not grow.
  void shrinkToFit();

  // One array per component (component c of particle i is f64(name, c)[i]).
  std::span<double> f64(std::string_view name, int component = 0);
  std::span<const double> f64(std::string_view name, int component = 0) const;
  std::span<std::int32_t> i32(std::string_view name, int component = 0);
  std::span<const std::int32_t> i32(std::string_view name, int component = 0) const;

  // Reorders every field: new particle i is old particle order[i]; throws unless order is a
  // permutation. Only the span between the first and the last particle that moves is
  // touched, through one column of scratch that size: the solver keeps its walls, which
  // never move, in an unchanged block at the front, and moves only its sand.
  void permute(std::span<const std::uint32_t> order);
  // Keeps only the particles listed (new particle i is old particle kept[i]): how the solver
  // removes a particle that left the domain when the user chose guards.action: warn. An
  // ascending list is applied in place from the first particle that goes.
  void keep(std::span<const std::uint32_t> kept);
  // Keeps particles [0, first) as they are and, of the rest, those listed (ascending, each at
  // least first): keep() without listing a prefix known to stay (the solver's walls).
  void keepFirstAnd(std::size_t first, std::span<const std::uint32_t> kept_after);
  // Appends the particles of another set with the same fields (matched by name).
  void append(const ParticleSet& other);

 private:
  std::size_t indexOf(std::string_view name) const;
  std::vector<FieldSpec> specs_;
  std::vector<std::vector<std::vector<double>>> f64_;        // [field][component][particle]
  std::vector<std::vector<std::vector<std::int32_t>>> i32_;  // same, for integer fields
  std::size_t size_ = 0;
  std::vector<std::uint64_t> moved_;  // permute's scratch: one bit per particle
};

// The names of the fields every scene has, declared once.
namespace field {
inline constexpr std::string_view kPosition = "position";                   // m
inline constexpr std::string_view kVelocity = "velocity";                   // m/s
inline constexpr std::string_view kDensity = "density";                     // kg/m^3
inline constexpr std::string_view kMass = "mass";                           // kg
inline constexpr std::string_view kDeviatoricStress = "deviatoric_stress";  // Pa, xx yy zz xy yz zx
inline constexpr std::string_view kPressure = "pressure";  // Pa (derived, frames only)
inline constexpr std::string_view kKind = "kind";          // 0 sand, 1 wall
inline constexpr std::string_view kWallId =
    "wall_id";  // index into the scene's wall names, -1 for sand
inline constexpr std::string_view kNormal = "normal";  // outward wall normal (walls), zero for sand
inline constexpr std::string_view kId = "id";          // original index, stable across sorting
// N, walls: the force the sand's pairs put on the wall particle (frames only; sphrun adds it,
// the solver fills it with the frame's other derived fields); zero for sand.
inline constexpr std::string_view kWallForce = "wall_force";
// Sleeping sand (time.sleep_speed > 0 only): 1 for a particle the solver does not step, and
// the time from which it has been slower than the sleep speed, s (checkpoints only).
inline constexpr std::string_view kAsleep = "asleep";
inline constexpr std::string_view kQuietSince = "quiet_since";
}  // namespace field

enum ParticleKind : std::int32_t { kSand = 0, kWall = 1 };

// Adds the standard fields above to an empty or existing set.
void addStandardFields(ParticleSet& set);

}  // namespace scree
