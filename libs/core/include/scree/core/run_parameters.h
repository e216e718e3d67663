// SPDX-License-Identifier: Apache-2.0
#pragma once
// Everything the solver needs from a case besides the particles. Parsed from the case file
// by sphprep, stored in the scene file as JSON, read back by sphrun. SI units throughout.
#include <array>
#include <string>
#include <vector>

#include "scree/core/models.h"

namespace scree {

class ConfigNode;

struct MaterialParameters {
  std::string name = "sand";
  double density = 0;          // rho0, kg/m^3
  double youngs_modulus = 0;   // E, Pa
  double poisson_ratio = 0;    // nu
  double friction_angle = 0;   // phi, rad
  double cohesion = 0;         // c, Pa
  double dilatancy_angle = 0;  // psi, rad (only 0 is modelled)
  // Yield surface (models.h; constants in libs/solver/src/yield_surfaces.cpp).
  YieldModel model = YieldModel::mohr_coulomb;

  double shearModulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

// A mirror plane of the scene (symmetry: section): the plane x_axis = position. Only the
// half on the side `side` (+1: x_axis > position, -1: below) is simulated; the plane is a
// frictionless wall, and sphpost mirrors the frames and loads back to the whole scene.
struct SymmetryPlane {
  int axis = 0;         // 0 x, 1 y, 2 z
  double position = 0;  // m
  int side = 1;         // +1 or -1
};

// Verlet lists: the neighbour lists hold every pair within support * (1 + skin), and the
// cells have that side. They stay valid while no pair has closed by more than the skin, that
// is while twice the largest displacement since the lists were built, plus one more step's
// travel, stays within the skin; then the particles are sorted and the lists rebuilt. A
// larger skin rebuilds less often but lists more pairs that the passes reject
// (docs/performance.md, docs/speed.md "The neighbour lists' skin" have the measured
// trade-off). The skin is RunParameters::list_skin (time.list_skin), by default this.
inline constexpr double kNeighbourListSkin = 0.1;

struct RunParameters {
  std::string case_name;
  std::string case_hash;  // hash of the case text with overrides
  std::string case_text;  // the case text itself, so a scene says where it came from

  double particle_spacing = 0;  // dp, m
  KernelKind kernel = KernelKind::cubic_spline;
  double smoothing_ratio = 1.2;  // h / dp

  MaterialParameters material;
  // The elastic stiffness (stiffness: section, models.h): K in P = K (rho/rho0 - 1) and the
  // shear modulus G. mach (the default) lowers E, never raises it, so that the P-wave speed
  // sqrt((K + 4G/3)/rho0) is `speed / mach`, with K and G at the material's nu: it sets the
  // wave speed (and so the time step) and nothing else. speed 0: the free-fall speed over the
  // scene's drop height sqrt(2 |g| drop_height), the fastest the sand can go. elastic: K and G
  // of E and nu as given. lithostatic: K = factor rho0 |g| max_height with G from E (the seed
  // study's choice, whose implied Poisson ratio is negative; kept by name to compare with it).
  StiffnessModel stiffness_model = StiffnessModel::mach;
  double stiffness_factor = 50;  // lithostatic
  double stiffness_speed = 0;    // mach: the flow's expected top speed, m/s; 0: free fall
  double stiffness_mach = 0.1;   // mach: top speed over the P-wave speed
  double max_height = 0;         // H_max of the fills, m (set by sphprep)
  double drop_height = 0;        // from the highest sand to the lowest particle along g, m
  double bulk_modulus = 0;       // K, Pa, resolved by resolveStiffness()
  double shear_modulus = 0;      // G, Pa, resolved by resolveStiffness()

  double viscosity_alpha = 0.1;  // Monaghan artificial viscosity
  double viscosity_beta = 0.0;
  double viscosity_epsilon = 0.01;

  // Wall treatment for sand next to boundary particles (SPEC section 6):
  //   pressure_only  the seed's dynamic boundary: walls carry pressure, no shear stress, so
  //                  the only wall friction is the artificial viscosity;
  //   no_slip        the wall also carries the adjacent sand particle's deviatoric stress
  //                  (stress mirror) and the velocity gradient sees v_wall = -v_i (no slip):
  //                  a rough wall whose friction is capped by the sand's own yield surface
  //                  (after SPHinXsys and Chrono CRM);
  //   coulomb        walls push along their normal only, and resist sliding by Coulomb
  //                  friction tan(delta) times their normal load, delta per wall
  //                  (walls/coulomb_wall.h); the default, with delta = phi unless given.
  WallModel boundary_model = WallModel::coulomb;
  double wall_friction_angle = -1;  // [rad]; negative: the material's friction angle
  // Per wall (as wall_names), the wall's own friction angle (walls[].friction_angle, default
  // wall_friction_angle), rad; set by sphprep. Empty: every wall has wall_friction_angle.
  std::vector<double> wall_friction_angles;

  // Where each particle's density comes from (SPEC section 6):
  //   summation   rho_i = sum_j m_j W_ij over sand and walls, from the positions, every
  //               force evaluation: the density always reflects the packing, but falls
  //               short of rho0 in the top two layers of a free surface (no pressure there);
  //   continuity  d rho/dt = sum_j m_j v_ij . grad W, integrated in time (the seed's; the
  //               default, with the tension lift and density diffusion 0.1).
  DensityModel density_model = DensityModel::continuity;
  // continuity only: the loosest density an integrated density keeps (as a ratio to rho0),
  // and whether a tension cut lifts it straight back to the apex density instead.
  double density_min_ratio = 0.98;
  bool density_lift_on_tension = true;
  // continuity only: the delta of the density diffusion of Molteni & Colagrossi (2009),
  // d rho_i/dt += delta h c sum_j 2 (rho_j - rho_i) (x_ji . grad_i W_ij)/r_ij^2 V_j over sand
  // pairs, c = sqrt(K/rho0): it damps the odd-even (zig-zag) density mode that the continuity
  // sum cannot see. 0 is off; 0.1 is the usual value (DualSPHysics' default).
  double density_diffusion = 0.1;
  // The diffusion of the deviatoric stress (Feng, Fourtakas, Rogers & Lombardi 2021, Comput.
  // Geotech. 138, 104356: the density diffusion's form on the stress, stress: section):
  // dS_i/dt += delta h c sum_j 2 (S_j - S_i) (x_ji . grad_i W_ij)/r_ij^2 V_j over sand pairs,
  // c = sqrt(K/rho0). It damps the particle-to-particle scatter of S (the stress zig-zag)
  // that leaves every particle on the yield surface while their mean carries less shear
  // (measured in docs/remedies.md). 0 is off.
  double stress_diffusion = 0;
  // The kernel gradient correction of the velocity gradient (Bonet & Lok 1999, Comput.
  // Methods Appl. Mech. Engrg. 180, 97-115; Randles & Libersky 1996): L_i = (sum_j V_j
  // (v_j - v_i) (x) grad_i W_ij) M_i^-1 with M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij over the
  // same sand pairs, so that a linear velocity field's gradient is exact also where the
  // kernel's support is cut (the free surface, the sand by a wall), where the plain sum
  // understates the strain rate that drives the stress (stress.gradient_correction).
  bool gradient_correction = false;

  // The artificial stress of Gray, Monaghan & Swift (2001) against the tensile instability
  // (artificial_stress: section; SPEC section 6): each sand particle's principal stresses
  // that are tensile give R = -epsilon sigma/rho^2 along their axes, and a sand pair adds
  // (R_i + R_j) (W(r)/W(dp))^n to its sigma/rho^2 terms. epsilon 0 (the default) is off;
  // exponent 0: n = W(0)/W(dp) of the case's kernel (2.55 for the cubic spline at 1.2 dp).
  double artificial_stress_epsilon = 0;
  double artificial_stress_exponent = 0;

  Integrator integrator = Integrator::predictor_corrector;
  double cfl = 0.2;            // C in dt = C h / (c + |v|max)
  double force_cfl = 0.25;     // C in dt = C sqrt(h / |a|max)
  double start_time = 0;       // s
  double end_time = 0;         // s
  double output_interval = 0;  // s
  // Time between rows of loads.csv (each row the mean wall force over its interval), s; 0:
  // every step; negative (not set): output_interval / 100, as the case parser defaults it.
  double load_interval = -1;
  std::array<double, 3> gravity{0, 0, -9.81};

  // Guards (SPEC/issue: stop with a diagnosis, never silently).
  std::array<double, 3> domain_min{0, 0, 0}, domain_max{0, 0, 0};  // set by sphprep
  // What sand leaving the domain box is (domain.outflow): "guard" (the default), the
  // left-domain guard, which stops the run unless guards.action is warn; "remove", an open
  // boundary: sand that ran off the end of a chute is taken out of the run at the next sort,
  // with no warning, and counted.
  Outflow domain_outflow = Outflow::guard;
  double density_band = 0.5;    // |rho/rho0 - 1| above this stops the run
  double min_time_step = 1e-9;  // s; a smaller stable step stops the run
  // What the guards that can let a run go on do when they trip (guards.action): "stop" (the
  // default) stops the run with the guard's exit code; "warn" logs the first few, counts
  // them and goes on: a particle that left the domain is removed, a wall crossing and a
  // density outside the band are only reported. NaN/inf and the time step collapse always stop.
  GuardAction guard_action = GuardAction::stop;
  // Sand whose speed is below this counts as at rest (for stop time and diagnostics).
  double rest_speed = 0.005;  // m/s
  // time.stop_at_rest: sphrun ends the run at the first frame where the deposit has been at
  // rest for rest_hold (sphpost's rule, post/rest.h: the 99th-percentile sand speed by mass
  // below rest_speed at every frame over that time) instead of stepping a still deposit to
  // time.end.
  bool stop_at_rest = false;
  double rest_hold = 0.1;  // s (time.rest_hold; sphpost's default hold)
  // time.sleep_speed (0: off) and time.sleep_hold: a sand particle slower than sleep_speed
  // for sleep_hold, with no faster sand in the cells about it, sleeps: it is not stepped, its
  // state is frozen (its velocity zero), and pairs of two sleepers are not evaluated, until
  // sand faster than sleep_speed comes within a cell of it (the solver decides at each sort:
  // solver_sleep.cpp).
  double sleep_speed = 0;   // m/s
  double sleep_hold = 0.1;  // s
  // The neighbour lists' skin, a fraction of the kernel support (time.list_skin; above).
  double list_skin = kNeighbourListSkin;

  std::vector<std::string> wall_names;
  // Mirror planes (set by sphprep from symmetry:); empty: the scene is simulated whole.
  std::vector<SymmetryPlane> symmetry_planes;

  double kernelSupportRadius() const;  // the kernel's support (models.h) at h
  // The solver's neighbour lists hold every pair within this: the support times
  // (1 + list_skin).
  double neighbourListRadius() const { return kernelSupportRadius() * (1.0 + list_skin); }
  double smoothingLength() const { return smoothing_ratio * particle_spacing; }
  // Fastest elastic wave, sqrt((K + 4 G / 3) / rho0) (SPEC section 3): the time step's.
  double soundSpeed() const;
  // The bulk wave, sqrt(K / rho0): the artificial viscosity's sound speed.
  double bulkWaveSpeed() const;
  // The Poisson ratio that K and G imply, (3K - 2G) / (2 (3K + G)), and its K0 = nu/(1 - nu).
  double impliedPoissonRatio() const;
};

// Reads the physics and time sections of a case (material, pressure, kernel, viscosity,
// time, gravity, guards, dp). Geometry sections are read by the geometry library.
RunParameters parseRunParameters(const ConfigNode& root);
// Fills in bulk_modulus and shear_modulus from stiffness_model; needs max_height
// (lithostatic) and drop_height (mach without a speed).
void resolveStiffness(RunParameters& p);

std::string toJson(const RunParameters& p);
RunParameters runParametersFromJson(const std::string& json, const std::string& file);

}  // namespace scree
