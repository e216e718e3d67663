// SPDX-License-Identifier: Apache-2.0
#pragma once
// The dynamic boundary of Crespo, Gomez-Gesteira & Dalrymple (2007) (after Dalrymple & Knio
// 2001): fixed particles that carry density and pressure through the same equations as the
// sand, so approaching sand is repelled. They carry no deviatoric stress and take no part in
// the velocity gradient (a sand particle sliding past resting wall particles builds no shear
// against them): the wall is free-slip but for the artificial viscosity. boundary.model
// pressure_only; the seed study's walls.
#include <cstddef>
#include <cstdint>

#include "scree/core/run_parameters.h"
#include "scree/solver/walls/wall_pair.h"

namespace scree::solver {

class DynamicBoundary_Crespo2007 {
 public:
  explicit DynamicBoundary_Crespo2007(const RunParameters&) {}
  struct Owner {};
  void resize(std::size_t) {}
  std::size_t bytesPerParticle() const { return 0; }
  void beginPass(const ParticleSet&) {}
  Owner beginOwner(const WallOwner&) const { return {}; }
  void wallStress(Owner&, PairSums&, double*, const WallPair&) const {}
  template <class Kernel>
  void wallForce(Owner&, PairSums& sum, const PairForce& f, const WallPair& p,
                 const Kernel&) const {
    sum.momentum(p.m_j, f);
  }
  void endOwner(Owner&, PairSums&, const WallOwner&) {}
  static constexpr bool kPairReactions = true;
  static constexpr bool kWallsInVelocityGradient = false;
  template <class Kernel>
  void afterPass(const WallPassContext&, const Kernel&) {}
  template <class Kernel>
  void wallReactions(const WallPassContext&, const Kernel&, double*, double*, double*) const {}
  void kick(std::uint32_t, double, double&, double&, double&) const {}
  double normalPush(std::uint32_t) const { return 0.0; }
};

static_assert(WallModelType<DynamicBoundary_Crespo2007>);

}  // namespace scree::solver
