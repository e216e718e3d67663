// SPDX-License-Identifier: Apache-2.0
// Symmetry planes: ghost particles (Libersky, Petschek, Carney, Hipp & Allahdadi 1993, J.
// Comput. Phys. 109, 67, their mirror boundary). Two planes on one axis face each other across
// a slab (plane strain) at least a list radius wide. The sand within a list radius of a plane
// (kMirrorBandRadii) gets a mirror image across it, made at each sort (images of images across a
// second plane give a quarter scene its corner), and each wall behind a plane takes the state
// of the wall it mirrors in front (density, a Coulomb wall's load: sums over the sand within
// its support, which the images alone cannot give it); an image takes part in every pass as sand,
// and before each evaluation its state is its particle's reflected (position, velocity,
// stress; density copied), so each real particle's sums are those of the whole scene. What an
// image's own sums come to is never used: the integrator steps it, and the next refresh
// overwrites it. The lists stay valid as long as the real particles' do (an image moves as
// far as its particle).
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "scree/core/error.h"
#include "scree/core/mirror_images.h"
#include "scree/solver/solver.h"

namespace scree::solver {
namespace {

// The band of sand given images, in list radii (support x (1 + skin)) from the plane.
constexpr double kMirrorBandRadii = 1.0;

}  // namespace

void Solver::declareMirrorImages() {
  const auto& planes = params_.symmetry_planes;
  if (planes.size() > 3) throw Error("solver: more than three symmetry planes");
  // A slab (two planes on one axis, facing) at least a list radius wide: the images across
  // one face then never reach the other, so none needs an image of an image across both.
  for (const auto& low : planes)
    for (const auto& high : planes)
      if (&low != &high && low.axis == high.axis &&
          !(low.side > 0 && high.side < 0 ? high.position - low.position >= cell_size_ * (1 - 1e-9)
                                          : low.side != high.side))
        throw Error(
            "solver: two symmetry planes on one axis must face each other across a slab "
            "at least a neighbour-list radius wide (" +
            std::to_string(cell_size_) + " m)");
  const bool resumed = particles_.hasField(field::kMirrorOf);  // a checkpoint's, images too
  const auto ids = particles_.i32(field::kId);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (resumed && particles_.i32(field::kMirrorOf)[i] >= 0) continue;
    if (ids[i] < 0 || ids[i] >= mirrorIdOffset(0))
      throw Error(
          "solver: symmetry planes need particle ids below 2^28 (268 million "
          "particles); this scene has id " +
          std::to_string(ids[i]) + ": run it whole or at a coarser dp");
  }
  if (resumed) return;
  particles_.addField({std::string(field::kMirrorOf), FieldType::Int32, 1, "", true, true});
  const auto mirror_of = particles_.i32(field::kMirrorOf);
  std::fill(mirror_of.begin(), mirror_of.end(), -1);
}

void Solver::makeMirrorImages() {
  const auto& planes = params_.symmetry_planes;
  // Images are sand: with the walls settled ahead of it (sortParticles) only the sand block
  // is walked here.
  const std::size_t first = walls_settled_ ? grid_.secondBlockBegin() : 0;
  {
    const auto mirror_of = particles_.i32(field::kMirrorOf);
    std::vector<std::uint32_t> real;
    real.reserve(particles_.size() - first);
    for (std::size_t i = first; i < particles_.size(); ++i)
      if (mirror_of[i] < 0) real.push_back(static_cast<std::uint32_t>(i));
    if (first + real.size() != particles_.size()) particles_.keepFirstAnd(first, real);
  }
  // A grain that crossed a plane (pressed through by its images) is replaced by its image,
  // which is on the simulated side: the same grain of the whole scene.
  const auto kind = particles_.i32(field::kKind);
  for (const auto& plane : planes) {
    auto coord = particles_.f64(field::kPosition, plane.axis);
    for (std::size_t i = first; i < particles_.size(); ++i) {
      if (kind[i] != kSand || plane.side * (coord[i] - plane.position) >= 0) continue;
      for (const auto& spec : particles_.fields()) {
        if (spec.type != FieldType::Float64) continue;
        for (int c = 0; c < spec.components; ++c) {
          auto v = particles_.f64(spec.name, c);
          if (spec.name == field::kPosition && c == plane.axis)
            v[i] = 2.0 * plane.position - v[i];
          else
            v[i] *= mirrorSign(spec.components, c, plane.axis);
        }
      }
    }
  }
  // Images of the sand (real, and the images so far) within a list radius of each plane: what
  // the real sand sums over. A wall's state (its density, a Coulomb wall's load) is summed
  // over the sand within its support: the walls behind the plane take theirs from the walls
  // they mirror (findImageSources), which the images one radius deep cannot give them.
  const double band = kMirrorBandRadii * cell_size_;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const auto coord = particles_.f64(field::kPosition, planes[k].axis);
    const auto kinds = particles_.i32(field::kKind);
    std::vector<std::uint32_t> sources;
    for (std::size_t i = first; i < particles_.size(); ++i)
      if (kinds[i] == kSand && planes[k].side * (coord[i] - planes[k].position) < band)
        sources.push_back(static_cast<std::uint32_t>(i));
    appendMirrorImages(particles_, sources, planes, k);
  }
  resizeScratch();
}

// sorted_again: this sort moved the sand only (the walls kept their indices, and so the
// pairs of wall_images_).
void Solver::findImageSources(bool sand_only_sorted) {
  const std::size_t n = particles_.size();
  const auto mirror_of = particles_.i32(field::kMirrorOf);
  const auto id = particles_.i32(field::kId);
  image_.assign(n, 0);
  images_.clear();
  image_source_.clear();
  image_mask_.clear();
  // index_of_id_[id] is the index of the real particle of that id: every particle's after a
  // full sort (the walls' for wall_images_), the sand's after a sort of the sand only.
  const std::size_t first = sand_only_sorted ? grid_.secondBlockBegin() : 0;
  if (!sand_only_sorted) {
    std::int32_t max_id = -1;
    for (std::size_t i = 0; i < n; ++i)
      if (mirror_of[i] < 0) max_id = std::max(max_id, id[i]);
    index_of_id_.assign(static_cast<std::size_t>(max_id + 1), ~0u);
  }
  for (std::size_t i = first; i < n; ++i)
    if (mirror_of[i] < 0) {
      if (static_cast<std::size_t>(id[i]) >= index_of_id_.size())
        index_of_id_.resize(static_cast<std::size_t>(id[i]) + 1, ~0u);
      index_of_id_[static_cast<std::size_t>(id[i])] = static_cast<std::uint32_t>(i);
    }
  if (!sand_only_sorted) {
    const auto& index_of = index_of_id_;
    if (!wall_images_found_) findWallImages();
    wall_images_.clear();
    for (const auto& [behind, front] : wall_image_ids_) {
      wall_images_.push_back(index_of[static_cast<std::size_t>(behind)]);
      wall_images_.push_back(index_of[static_cast<std::size_t>(front)]);
    }
  }
  const auto& index_of = index_of_id_;
  for (std::size_t i = first; i < n; ++i) {
    if (mirror_of[i] < 0) continue;
    const auto source = static_cast<std::size_t>(mirror_of[i]);
    if (source >= index_of.size() || index_of[source] == ~0u || index_of[source] >= n ||
        id[index_of[source]] != mirror_of[i])
      throw Error("solver: a mirror image's particle (id " + std::to_string(mirror_of[i]) +
                  ") is not in the scene");
    std::uint8_t mask = 0;
    for (std::size_t k = 0; k < params_.symmetry_planes.size(); ++k)
      if (id[i] & mirrorIdOffset(k)) mask |= static_cast<std::uint8_t>(1u << k);
    image_[i] = 1;
    images_.push_back(static_cast<std::uint32_t>(i));
    image_source_.push_back(index_of[source]);
    image_mask_.push_back(mask);
  }
}

void Solver::findWallImages() {
  wall_images_found_ = true;
  wall_image_ids_.clear();
  const auto& planes = params_.symmetry_planes;
  const double dp = params_.particle_spacing;
  const auto kind = particles_.i32(field::kKind);
  const auto id = particles_.i32(field::kId);
  const double* x[3] = {particles_.f64(field::kPosition, 0).data(),
                        particles_.f64(field::kPosition, 1).data(),
                        particles_.f64(field::kPosition, 2).data()};
  // Walls on the lattice (i + 1/2) dp or shifted by dp/2: a position is its multiple of dp/2.
  const auto key = [&](const double p[3]) {
    std::int64_t k = 0;
    for (int a = 0; a < 3; ++a) k = k * 4000003 + std::llround(2.0 * p[a] / dp);
    return k;
  };
  std::unordered_map<std::int64_t, std::int32_t> front;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (kind[i] == kSand) continue;
    bool behind = false;
    for (const auto& plane : planes) behind |= plane.side * (x[plane.axis][i] - plane.position) < 0;
    if (behind) continue;
    const double p[3] = {x[0][i], x[1][i], x[2][i]};
    front.emplace(key(p), id[i]);
  }
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (kind[i] == kSand) continue;
    double p[3] = {x[0][i], x[1][i], x[2][i]};
    bool behind = false;
    for (const auto& plane : planes)
      if (plane.side * (p[plane.axis] - plane.position) < 0) {
        p[plane.axis] = 2.0 * plane.position - p[plane.axis];
        behind = true;
      }
    if (!behind) continue;
    const auto found = front.find(key(p));
    if (found == front.end()) continue;  // no wall mirrors it (sphprep warned)
    wall_image_ids_.emplace_back(id[i], found->second);
  }
}

void Solver::refreshMirrorImages(const State& s) {
  for (std::size_t k = 0; k + 1 < wall_images_.size(); k += 2)
    s.rho[wall_images_[k]] = s.rho[wall_images_[k + 1]];
  if (images_.empty()) return;
  const auto& planes = params_.symmetry_planes;
  const auto count = static_cast<std::int64_t>(images_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < count; ++a) {
    const std::size_t g = images_[static_cast<std::size_t>(a)];
    const std::size_t i = image_source_[static_cast<std::size_t>(a)];
    const std::uint8_t mask = image_mask_[static_cast<std::size_t>(a)];
    double x[3] = {s.x[i], s.y[i], s.z[i]}, v[3] = {s.vx[i], s.vy[i], s.vz[i]};
    double dev[6];
    for (int c = 0; c < 6; ++c) dev[c] = s.s[c][i];
    for (std::size_t k = 0; k < planes.size(); ++k) {
      if (!(mask & (1u << k))) continue;
      const int axis = planes[k].axis;
      x[axis] = 2.0 * planes[k].position - x[axis];
      v[axis] = -v[axis];
      for (int c = 3; c < 6; ++c) dev[c] *= mirrorSign(6, c, axis);
    }
    s.x[g] = x[0], s.y[g] = x[1], s.z[g] = x[2];
    s.vx[g] = v[0], s.vy[g] = v[1], s.vz[g] = v[2];
    s.rho[g] = s.rho[i];
    for (int c = 0; c < 6; ++c) s.s[c][g] = dev[c];
  }
}

}  // namespace scree::solver
