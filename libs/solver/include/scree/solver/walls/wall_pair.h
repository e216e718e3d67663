// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the pair loop hands a wall model, and what a wall model is (the concept WallModelType).
// A wall model is the sand's contact with boundary particles: one type per model, one file
// each (walls/), chosen by boundary.model through the table in scree/core/models.h.
//
// The pair loop (src/pair_pass.h) visits the pairs of each sand particle i, its owner. For a
// pair with a wall particle j it forms the pressure part of the stress term,
// A_ij = sigma_i/rho_i^2 - p_j/rho_j^2 I, and calls the model's hooks in this order:
//   beginOwner   once per owner, before its pairs (per-owner accumulators: Owner);
//   wallStress   may add to A_ij and to the owner's sums (a no-slip wall's mirrored shear);
//   (the loop forms the pair force f = (A_ij - Pi I) . g and gives its reaction to j)
//   wallForce    adds the owner's share of f (the dynamic boundary: m_j f; a Coulomb wall
//                keeps it apart to split it into push and friction);
//   endOwner     once per owner, after its pairs, before its sums are stored.
//   afterPass    once after the pass, over every sand-wall pair (WallPassContext).
// A model whose kPairReactions is true leaves the walls' reactions to the loop (each pair's
// -m_i m_j f); one that changes what the sand feels of its walls writes them itself in
// wallReactions(), when the walls' forces are wanted (frames, loads), so that they are always
// the opposite of what the sand felt. The integrator calls kick() after each velocity update
// v += dt a: a wall model with friction applies it there (the only place that sees the dt).
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "scree/core/particle_set.h"
#include "scree/solver/kernels.h"
#include "scree/solver/neighbour_list.h"
#include "scree/solver/pair_physics.h"

namespace scree::solver {

// One sand-wall pair as the loop sees it: x_ij, v_ij = v_i - v_j and g = grad_i W_ij.
struct WallPair {
  std::uint32_t j;
  double m_j, volume_j;  // the wall particle's mass and m_j / rho_j
  double r;              // |x_ij|
  double dvx, dvy, dvz;  // v_ij
  double gx, gy, gz;     // grad_i W_ij
};

// The owner's own state a wall model may read (its deviatoric stress s and 1/rho^2).
struct WallOwner {
  std::uint32_t i;
  const double* s;  // six components xx yy zz xy yz zx (a copy)
  double inv_rho2;
};

// What a wall model's own passes over the sand-wall pairs may read (afterPass after the pair
// pass, wallReactions when the walls' forces are wanted). Sand owns its pairs with walls, so
// a sand particle's list holds every wall particle within its reach.
struct WallPassContext {
  const std::vector<std::uint32_t>& active;  // the step's particles, in cell order
  const std::uint8_t* kind;                  // ParticleKind
  const NeighbourList& lists;
  const double *x, *y, *z;  // positions of the state evaluated
  const double* mass;
  const std::int32_t* wall_id;
  double r2max;  // support^2
  // Per particle, 1 for a mirror image of the sand across a symmetry plane (a ghost: its
  // reactions are its real particle's mirrored, not loads of their own); null without planes.
  const std::uint8_t* image = nullptr;
  // Walls behind a symmetry plane and the walls in front they mirror, as pairs (behind,
  // front): a wall model copies the state it sums (a Coulomb wall's load) to the one behind,
  // which the sand's images, one support deep, could not give it. Null without planes.
  const std::uint32_t* wall_images = nullptr;
  std::size_t wall_image_count = 0;
};

template <class W>
concept WallModelType = requires(W w, const W cw, typename W::Owner o, PairSums sum, double A[6],
                                 const WallPair p, const WallOwner owner, const PairForce f,
                                 const ParticleSet set, std::size_t n, double v) {
  typename W::Owner;
  {w.resize(n)};  // per-particle scratch, n particles
  { cw.bytesPerParticle() } -> std::convertible_to<std::size_t>;
  {w.beginPass(set)};  // once per force pass
  { cw.beginOwner(owner) } -> std::same_as<typename W::Owner>;
  {cw.wallStress(o, sum, A, p)};
  {cw.wallForce(o, sum, f, p, CubicSpline(1.0))};  // the last argument: the kernel
  {w.endOwner(o, sum, owner)};
  { W::kPairReactions } -> std::convertible_to<bool>;  // the loop gives walls the reactions
  // wallStress adds the wall pairs to the velocity gradient (the kernel gradient correction's
  // moment then takes them too: RunParameters::gradient_correction)
  { W::kWallsInVelocityGradient } -> std::convertible_to<bool>;
  {w.afterPass(std::declval<const WallPassContext&>(), CubicSpline(1.0))};
  {w.kick(std::uint32_t{}, 0.0, v, v, v)};                            // after v += dt a
  { cw.normalPush(std::uint32_t{}) } -> std::convertible_to<double>;  // per unit mass, >= 0
};

}  // namespace scree::solver
