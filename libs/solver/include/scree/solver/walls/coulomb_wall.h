// SPDX-License-Identifier: Apache-2.0
#pragma once
// A Coulomb wall: walls push a sand particle along their normal at it only, and
// resist its sliding by Coulomb friction with each wall's friction angle delta
// (walls[].friction_angle, default boundary.friction_angle). What the walls' pair forces
// would add along the wall is dropped: the tangential force is the friction alone (SPEC
// section 3), so delta, not a viscous or stress term, sets the basal resistance.
//
// The normal at a sand particle i is the direction away from the wall particles around it,
// n_i = -sum_j V_j grad_i W_ij over its wall neighbours (the gradient of the walls' kernel
// volume fraction), which is also the direction of the walls' pressure force when the
// pressures are alike. Not the wall particles' stored surface normals: a thin wall (a stake
// one or two particles across, a board's top edge) has particles whose stored normal is one
// face's, and a grain beside another face was then pushed along the wrong axis, its true
// repulsion dropped as "tangential"; grains caught between stakes gained energy and left
// sideways above the free-fall speed (docs/accuracy.md, stake rows).
//
// The normal load. The walls' pair force on one sand particle is not its contact load: it
// holds the particle's own stress against the missing neighbours, which cancels between
// particles but not within one, and near a wall the pressure carries a checkerboard, so one
// particle's normal force can be twice the mean and its neighbour's negative (a block at
// rest on a floor: the positive parts summed to 2.5 times its weight). The load each wall
// particle carries, the sum of the normal forces of its sand neighbours shared by kernel
// weight, averages that out and keeps the total (the sum over walls is the sum over sand).
// A sand particle's friction capacity is then tan(delta) times the compressive load of its
// walls, shared back by kernel weight:
//   N_j = sum_i F_n,i w_ij / W_i,  W_i = sum_j w_ij,  C_i = sum_j tan(delta_j) max(N_j, 0) w_ij /
//   S_j, S_j = sum_i w_ij,
// with w_ij = W(r_ij) and F_n,i = m_i (walls' force on i) . n_i.
//
// The friction: over a step of dt it takes at most C_i dt / m_i of the tangential velocity
// and never reverses it, so a particle driven along the wall by less than its capacity stays
// stuck (static friction) and one driven harder slides against the kinetic friction C_i (the
// velocity-limited frictional contact of DEM, Cundall & Strack 1979). The walls' reactions
// (wallReactions) are the opposite of what the sand felt: the normal push and the friction,
// shared among each particle's walls by kernel weight.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scree/core/run_parameters.h"
#include "scree/solver/walls/wall_pair.h"

namespace scree::solver {

class CoulombWall {
 public:
  explicit CoulombWall(const RunParameters& p) {
    for (const double angle : p.wall_friction_angles) tan_friction_.push_back(std::tan(angle));
    if (tan_friction_.empty())
      tan_friction_.assign(p.wall_names.size(), std::tan(p.wall_friction_angle));
    default_tan_friction_ = std::tan(p.wall_friction_angle);
  }

  struct Owner {
    double fx = 0, fy = 0, fz = 0;  // sum over walls of m_j f: the walls' force per unit mass
    double nx = 0, ny = 0, nz = 0;  // -sum over walls of V_j grad_i W_ij
    double weight = 0;              // sum over walls of W_ij
    std::int32_t wall = kNoWall;    // the id of every wall it touches, or kMixedWalls
  };
  static constexpr std::int32_t kNoWall = -2, kMixedWalls = -1;
  static constexpr bool kPairReactions = false;
  static constexpr bool kWallsInVelocityGradient = false;

  void resize(std::size_t n) {
    for (auto* v : {&push_, &nx_, &ny_, &nz_, &load_, &weight_, &capacity_, &normal_load_,
                    &friction_x_, &friction_y_, &friction_z_, &total_weight_})
      v->resize(n);
    only_wall_.resize(n);
  }
  std::size_t bytesPerParticle() const { return 12 * sizeof(double) + sizeof(std::int32_t); }
  void beginPass(const ParticleSet& set) { wall_id_ = set.i32(field::kWallId).data(); }
  Owner beginOwner(const WallOwner&) const { return {}; }
  void wallStress(Owner&, PairSums&, double*, const WallPair&) const {}
  template <class Kernel>
  void wallForce(Owner& o, PairSums&, const PairForce& f, const WallPair& p,
                 const Kernel& kernel) const {
    o.fx += p.m_j * f.x, o.fy += p.m_j * f.y, o.fz += p.m_j * f.z;
    o.nx -= p.volume_j * p.gx;
    o.ny -= p.volume_j * p.gy;
    o.nz -= p.volume_j * p.gz;
    o.weight += kernel.value(p.r);
    const std::int32_t id = wall_id_[p.j];
    o.wall = o.wall == kNoWall || o.wall == id ? id : kMixedWalls;
  }
  // The walls' force along the normal goes to the owner's sum and is kept as its push (per
  // unit mass, signed); where the normal vanishes (a particle midway between two walls) the
  // push is along the force itself.
  void endOwner(Owner& o, PairSums& sum, const WallOwner& owner) {
    double wnx = o.nx, wny = o.ny, wnz = o.nz;
    double norm = std::sqrt(wnx * wnx + wny * wny + wnz * wnz);
    if (!(norm > 0)) {
      wnx = o.fx, wny = o.fy, wnz = o.fz;
      norm = std::sqrt(wnx * wnx + wny * wny + wnz * wnz);
    }
    double push = 0;
    if (norm > 0) {
      wnx /= norm, wny /= norm, wnz /= norm;
      push = o.fx * wnx + o.fy * wny + o.fz * wnz;
      sum.ax += push * wnx;
      sum.ay += push * wny;
      sum.az += push * wnz;
    }
    push_[owner.i] = push;
    nx_[owner.i] = wnx, ny_[owner.i] = wny, nz_[owner.i] = wnz;
    total_weight_[owner.i] = o.weight;
    only_wall_[owner.i] = o.wall;
  }
  // The walls' loads from the sand's pushes, then each sand particle's friction capacity.
  template <class Kernel>
  void afterPass(const WallPassContext& c, const Kernel& kernel) {
    const auto na = static_cast<std::int64_t>(c.active.size());
#pragma omp parallel
    {
#pragma omp for schedule(static)
      for (std::int64_t a = 0; a < na; ++a) {
        const std::uint32_t j = c.active[static_cast<std::size_t>(a)];
        load_[j] = weight_[j] = 0.0;
      }
      // Writes to walls: chunks of one colour touch disjoint particles (NeighbourList).
      c.lists.forEachOwnerColoured([&](std::uint32_t a) {
        const std::uint32_t i = c.active[a];
        if (c.kind[i] != kSand || push_[i] == 0.0) return;
        const double total = total_weight_[i];  // the pair pass's sum of W_ij over walls
        if (!(total > 0)) return;
        const double share = c.mass[i] * push_[i] / total;
        forEachWall(c, kernel, i, [&](std::uint32_t j, double w) {
          load_[j] += share * w;
          weight_[j] += w;
        });
      });
      // A wall behind a symmetry plane carries the load of the wall it mirrors (every thread
      // takes the same branch: no barrier where there is no plane).
      if (c.wall_image_count > 0) {
#pragma omp for schedule(static)
        for (std::size_t k = 0; k < c.wall_image_count; ++k) {
          const std::uint32_t behind = c.wall_images[2 * k], front = c.wall_images[2 * k + 1];
          load_[behind] = load_[front];
          weight_[behind] = weight_[front];
        }
      }
#pragma omp for schedule(static)
      for (std::int64_t a = 0; a < na; ++a) {
        const std::uint32_t i = c.active[static_cast<std::size_t>(a)];
        if (c.kind[i] != kSand) continue;
        double capacity = 0, normal = 0;
        forEachWall(c, kernel, i, [&](std::uint32_t j, double w) {
          if (!(load_[j] > 0.0) || !(weight_[j] > 0.0)) return;
          const double share = load_[j] * w / weight_[j];
          normal += share;
          capacity += tanFriction(c.wall_id[j]) * share;
        });
        capacity_[i] = capacity / c.mass[i];
        normal_load_[i] = normal / c.mass[i];
      }
    }
  }
  // The friction over dt on a velocity that the other forces have already advanced; the last
  // call of a step (the corrector's) leaves the friction it applied, per unit mass.
  void kick(std::uint32_t i, double dt, double& vx, double& vy, double& vz) {
    friction_x_[i] = friction_y_[i] = friction_z_[i] = 0.0;
    if (!(capacity_[i] > 0.0)) return;
    const double nx = nx_[i], ny = ny_[i], nz = nz_[i];
    const double vn = vx * nx + vy * ny + vz * nz;
    const double tx = vx - vn * nx, ty = vy - vn * ny, tz = vz - vn * nz;
    const double slip = std::sqrt(tx * tx + ty * ty + tz * tz);
    const double taken = capacity_[i] * dt;
    const double keep = slip > taken ? 1.0 - taken / slip : 0.0;
    vx = vn * nx + keep * tx;
    vy = vn * ny + keep * ty;
    vz = vn * nz + keep * tz;
    friction_x_[i] = (keep - 1.0) * tx / dt;
    friction_y_[i] = (keep - 1.0) * ty / dt;
    friction_z_[i] = (keep - 1.0) * tz / dt;
  }
  // The compressive normal load on sand particle i from its walls, per unit mass.
  double normalPush(std::uint32_t i) const { return normal_load_[i]; }
  // The walls' reactions: minus what each sand particle felt of its walls (its normal push and
  // the friction of the last step), shared among its walls by kernel weight; per unit mass of
  // the wall particle, into ax, ay, az of the walls.
  template <class Kernel>
  void wallReactions(const WallPassContext& c, const Kernel& kernel, double* ax, double* ay,
                     double* az) const {
    const auto na = static_cast<std::int64_t>(c.active.size());
#pragma omp parallel
    {
#pragma omp for schedule(static)
      for (std::int64_t a = 0; a < na; ++a) {
        const std::uint32_t j = c.active[static_cast<std::size_t>(a)];
        if (c.kind[j] != kSand) ax[j] = ay[j] = az[j] = 0.0;
      }
      c.lists.forEachOwnerColoured([&](std::uint32_t a) {
        const std::uint32_t i = c.active[a];
        if (c.kind[i] != kSand || (c.image && c.image[i])) return;
        const double total = forEachWall(c, kernel, i, [](std::uint32_t, double) {});
        if (!(total > 0)) return;
        const double fx = push_[i] * nx_[i] + friction_x_[i];
        const double fy = push_[i] * ny_[i] + friction_y_[i];
        const double fz = push_[i] * nz_[i] + friction_z_[i];
        forEachWall(c, kernel, i, [&](std::uint32_t j, double w) {
          const double share = c.mass[i] * w / (total * c.mass[j]);
          ax[j] -= share * fx, ay[j] -= share * fy, az[j] -= share * fz;
        });
      });
    }
  }
  // The sum of the walls' reactions by wall id (wallReactions summed over each wall's
  // particles, m_j a_j), into out (one entry per id): where all a sand particle's walls in the
  // last evaluation have one id, its whole reaction goes to that wall, with no weights to form.
  template <class Kernel>
  void forceByWall(const WallPassContext& c, const Kernel& kernel,
                   std::vector<std::array<double, 3>>& out) const {
    const auto add = [&](std::int32_t wall, double m, double fx, double fy, double fz) {
      const auto w = static_cast<std::size_t>(wall);
      if (w >= out.size()) out.resize(w + 1, {0.0, 0.0, 0.0});
      out[w][0] -= m * fx, out[w][1] -= m * fy, out[w][2] -= m * fz;
    };
    for (const std::uint32_t i : c.active) {
      if (c.kind[i] != kSand || (c.image && c.image[i]) || only_wall_[i] == kNoWall) continue;
      const double fx = push_[i] * nx_[i] + friction_x_[i];
      const double fy = push_[i] * ny_[i] + friction_y_[i];
      const double fz = push_[i] * nz_[i] + friction_z_[i];
      if (only_wall_[i] >= 0) {
        add(only_wall_[i], c.mass[i], fx, fy, fz);
        continue;
      }
      const double total = forEachWall(c, kernel, i, [](std::uint32_t, double) {});
      if (!(total > 0)) continue;
      forEachWall(c, kernel, i, [&](std::uint32_t j, double w) {
        add(c.wall_id[j], c.mass[i] * w / total, fx, fy, fz);
      });
    }
  }

 private:
  // Calls f(j, W_ij) for each wall particle j within the support of sand particle i; returns
  // the sum of the weights.
  template <class Kernel, class F>
  static double forEachWall(const WallPassContext& c, const Kernel& kernel, std::uint32_t i,
                            F&& f) {
    double total = 0;
    for (const std::uint32_t j : c.lists.of(i)) {
      if (c.kind[j] == kSand) continue;
      const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j], dz = c.z[i] - c.z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= c.r2max) continue;
      const double w = kernel.value(std::sqrt(r2));
      total += w;
      f(j, w);
    }
    return total;
  }
  double tanFriction(std::int32_t wall) const {
    return wall >= 0 && static_cast<std::size_t>(wall) < tan_friction_.size()
               ? tan_friction_[static_cast<std::size_t>(wall)]
               : default_tan_friction_;
  }

  std::vector<double> tan_friction_;  // per wall id
  double default_tan_friction_ = 0;
  // Per particle, from the last force pass: a sand particle's walls' push along their mean
  // normal n (per unit mass, signed) and n; a wall particle's load and its sum of weights;
  // a sand particle's friction capacity and compressive normal load (per unit mass); and the
  // friction the last kick applied (per unit mass).
  std::vector<double> push_, nx_, ny_, nz_, load_, weight_, capacity_, normal_load_;
  std::vector<double> friction_x_, friction_y_, friction_z_;
  // A sand particle's sum of W_ij over its walls, and the one wall id they share (kNoWall,
  // kMixedWalls), in the last pair pass.
  std::vector<double> total_weight_;
  std::vector<std::int32_t> only_wall_;
  const std::int32_t* wall_id_ = nullptr;  // the particles' wall ids, for the pair pass
};

static_assert(WallModelType<CoulombWall>);

}  // namespace scree::solver
