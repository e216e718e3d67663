// SPDX-License-Identifier: Apache-2.0
#pragma once
// A no-slip wall that mirrors the sand's stress (after Adami, Hu & Adams 2012's extrapolated
// wall state, as the soil codes SPHinXsys and Chrono CRM use it; ../shared/SPEC.md section
// 6): in the pair with sand particle i the wall carries i's deviatoric stress besides its own
// pressure, and the velocity gradient sees the wall moving at v_wall = 2 v_w - v_i = -v_i (the
// wall at rest), so v_ij = 2 v_i. A rough wall whose friction is capped by the sand's own
// yield surface. boundary.model no_slip.
#include <cstddef>
#include <cstdint>

#include "scree/core/run_parameters.h"
#include "scree/solver/walls/wall_pair.h"

namespace scree::solver {

class NoSlipMirror_Adami2012 {
 public:
  explicit NoSlipMirror_Adami2012(const RunParameters&) {}
  struct Owner {
    double s_over_rho2[6];  // the owner's deviatoric stress over its rho^2: what j adds to A_ij
  };
  void resize(std::size_t) {}
  std::size_t bytesPerParticle() const { return 0; }
  void beginPass(const ParticleSet&) {}
  Owner beginOwner(const WallOwner& o) const {
    return {{o.s[0] * o.inv_rho2, o.s[1] * o.inv_rho2, o.s[2] * o.inv_rho2, o.s[3] * o.inv_rho2,
             o.s[4] * o.inv_rho2, o.s[5] * o.inv_rho2}};
  }
  void wallStress(Owner& o, PairSums& sum, double* A, const WallPair& p) const {
    sum.velocityGradient(p.volume_j, 2.0 * p.dvx, 2.0 * p.dvy, 2.0 * p.dvz, p.gx, p.gy, p.gz);
    for (int c = 0; c < 6; ++c) A[c] += o.s_over_rho2[c];
  }
  template <class Kernel>
  void wallForce(Owner&, PairSums& sum, const PairForce& f, const WallPair& p,
                 const Kernel&) const {
    sum.momentum(p.m_j, f);
  }
  void endOwner(Owner&, PairSums&, const WallOwner&) {}
  static constexpr bool kPairReactions = true;
  static constexpr bool kWallsInVelocityGradient = true;  // the mirrored velocity, wallStress
  template <class Kernel>
  void afterPass(const WallPassContext&, const Kernel&) {}
  template <class Kernel>
  void wallReactions(const WallPassContext&, const Kernel&, double*, double*, double*) const {}
  void kick(std::uint32_t, double, double&, double&, double&) const {}
  double normalPush(std::uint32_t) const { return 0.0; }
};

static_assert(WallModelType<NoSlipMirror_Adami2012>);

}  // namespace scree::solver
