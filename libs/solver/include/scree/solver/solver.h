// SPDX-License-Identifier: Apache-2.0
#pragma once
// The driver: owns the particles' order, the neighbour lists, the threads and the guards.
// A step sorts when the lists are stale, then hands the step to the chosen integrator
// (integrators/) over the step's physics (src/step_physics.h), compiled for the chosen kernel
// and wall model (walls/): model_types.h builds them from the case's tables. Physics for one
// pair and one particle lives in pair_physics.h, materials.h and the wall models.
#include <array>
#include <cstdint>
#include <vector>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/solver/cell_grid.h"
#include "scree/solver/guards.h"
#include "scree/solver/materials.h"
#include "scree/solver/model_types.h"
#include "scree/solver/neighbour_list.h"
#include "scree/solver/step_fields.h"

namespace scree::solver {

// Wall time of a run's steps by phase. stress is the equation of state and the parts of
// sigma/rho^2 that each force pass starts with (prepareStress); the Jaumann rate is in forces
// (the pass's last loop) and the return map in integrate (fused with the predictor and the
// corrector).
struct PhaseSeconds {
  double sort = 0, stress = 0, forces = 0, integrate = 0, guards = 0;
  long sorts = 0;        // how many times the particles were sorted and the lists rebuilt
  long evaluations = 0;  // force evaluations (the predictor-corrector: 2 a step, the leapfrog 1)
  double total() const { return sort + stress + forces + integrate + guards; }
};

struct StepStats {
  double dt = 0;
  double max_speed = 0;         // sand, m/s
  double max_acceleration = 0;  // sand, m/s^2
  double kinetic_energy = 0;    // sand, J
  std::uint64_t pairs = 0;      // neighbour pairs inside the support, per force pass
  // Walls with friction (coulomb): the sum over sand of the walls' normal push (the normal
  // load the friction acts on), in the step's second force pass, N; zero for other models.
  double wall_normal_force = 0;
};

class Solver {
 public:
  // The particle set must have the standard fields (addStandardFields); it is reordered in
  // place (sorted by cell) as the run goes. Throws on parameters the solver cannot run.
  Solver(const RunParameters& params, ParticleSet& particles);

  void step();  // one full time step; throws GuardError when a guard trips
  double time() const { return time_; }
  long stepCount() const { return step_; }
  void setClock(double time, long step) {
    time_ = time;
    step_ = step;
  }
  const StepStats& lastStats() const { return stats_; }
  const PhaseSeconds& phaseSeconds() const { return phases_; }
  // Writes the derived fields for a frame: pressure, and, where the set has the field
  // wall_force, the force the sand's pairs put on each wall particle in the last evaluation
  // (zero for sand, walls far from it, and before the first step).
  void updateDerivedFields();
  // The force the sand puts on each wall (indexed by wall id, as params().wall_names), N: the
  // sum of the sand-wall pair reactions in the last evaluation, as wall_force holds them per
  // particle. Zero before the first step. Computed on each call (a pass over the active walls).
  std::vector<std::array<double, 3>> wallForceByWall();
  // Checks the guards on the current state (also done after every step). With
  // guards.action: warn it may remove particles that left the domain (particles().size()
  // then shrinks) and counts what it found in guardWarnings().
  void checkGuards();
  const GuardWarnings& guardWarnings() const { return warnings_; }
  // The ids of the grains counted in guardWarnings().wall_crossing_grains, ascending.
  const std::vector<std::int32_t>& crossedGrainIds() const { return crossed_ids_; }
  // A resumed run goes on counting from what the run had counted at its checkpoint. Throws
  // std::invalid_argument unless the ids are ascending, distinct and as many as the grains.
  void restoreGuardWarnings(const GuardWarnings& counts, std::vector<std::int32_t> crossed_ids);
  const RunParameters& params() const { return params_; }
  // The next step sorts the particles and rebuilds the neighbour lists, as the first step of
  // a new Solver does. sphrun calls it after each checkpoint, so that a run resumed from that
  // checkpoint takes the same steps bit for bit.
  void rebuildListsNextStep() { lists_current_ = false; }
  // What the integrator carries between steps beyond the particle fields, for the checkpoint
  // (the leapfrog's next time step; empty for the predictor-corrector and before the first
  // step), and its restoration on --resume (std::invalid_argument on a state it cannot have).
  IntegratorState integratorState() const;
  void restoreIntegratorState(const IntegratorState& state);
  std::size_t bytesPerParticle() const;
  // Chunks the pair passes were cut into at the last sort, and their colours (the chunks of
  // one colour run at once): NeighbourList::colour.
  std::size_t pairChunks() const { return neighbours_.chunkCount(); }
  // Sand particles asleep after the last sort (time.sleep_speed; mirror images counted).
  std::size_t sleepingParticles() const { return sleepers_; }
  int pairColours() const { return neighbours_.colourCount(); }

 private:
  template <class Kernel, class Wall>
  friend class StepPhysics;
  void sortParticles();  // also rebuilds the neighbour lists
  template <class F>
  void forEachNeighbour(std::uint32_t k, F&& f) const {
    for (const std::uint32_t j : neighbours_.of(k)) f(j);
  }
  State currentState();
  State halfState();
  WallPassContext wallPassContext(const State& s) const;
  void writeWallReactions();  // the walls' ax from the wall model, where it writes them
  template <class Kernel>
  void sumDensity(const Kernel& kernel, const State& s);  // density_passes.h
  template <class Kernel>
  void sumWallDensities(const Kernel& kernel);  // wall_density of the active walls
  bool densityPlausible(double rho_over_rho0) const;
  template <class Kernel>
  std::vector<std::int64_t> wallCrossings(const Kernel& kernel) const;  // solver_guards.cpp
  int wallBehind(std::int64_t i) const;
  void warnOnce(GuardKind kind, long count, const GuardError& first);
  void removeOutside();
  // Symmetry planes (solver_mirror.cpp): the mirror images of the sand within the lists'
  // reach of a plane, made at each sort, and their state refreshed from their particles'.
  void declareMirrorImages();
  void makeMirrorImages();
  void findImageSources(bool sand_only_sorted);
  void findWallImages();  // once: wall_image_ids_
  void refreshMirrorImages(const State& s);
  // Sleeping sand (solver_sleep.cpp): its fields, the decision at each sort, and the quiet
  // time of the sand that moved in a step.
  void declareSleepFields();
  void updateSleep();
  void markActiveSandQuiet();
  void resizeScratch();                            // to particles_.size()
  void prepareStress(const State& s);              // pressure and inv_rho2
  double pressureOf(double rho, bool sand) const;  // equation of state, cut
  double stableTimeStep(const State& s, const Derivatives& d);
  double applyReturnMap(double rho, Sym6& dev) const;  // returns the density after it
  ScratchOptions scratchOptions() const {
    return {summation_, artificial_epsilon_ > 0, params_.stress_diffusion > 0,
            params_.gradient_correction};
  }

  RunParameters params_;
  ParticleSet& particles_;
  YieldSurface yield_;
  double h_, support_, cell_size_, sound_speed_, shear_modulus_;
  KernelVariant kernel_;
  WallVariant wall_;
  IntegratorVariant integrator_;
  CellGrid grid_;
  NeighbourList neighbours_;
  std::vector<std::uint32_t> active_walls_;  // walls in cells near sand, after each sort
  // The particles a step works on, after each sort: the sand and the walls in cells near it,
  // in cell order (walls and sand merged: sortParticles). The others are walls that no list reads
  // and whose state cannot change, so every per-particle pass skips them; a scene's far walls (a
  // long panel, a wide plane) then cost only their share of the sort.
  std::vector<std::uint32_t> active_;
  std::vector<std::uint8_t> sort_block_;  // the grid block of each particle (sand 1) at a sort
  // Particles [0, grid_.secondBlockBegin()) are the walls, in the grid's sorted order, since
  // the last sort: the next sort re-sorts the sand only (CellGrid::rebuildSecondBlock).
  bool walls_settled_ = false;
  bool check_all_ = true;  // the next guard check covers every particle (the first step's)
  StepFields fields_;
  bool summation_ = true;  // density_model summation
  // artificial_stress: epsilon > 0: its epsilon, the exponent n, and 1/W(dp) for f = W/W(dp).
  double artificial_epsilon_ = 0, artificial_exponent_ = 0, artificial_inv_w_dp_ = 0;
  // How many sand particles had a tensile principal stress in the last prepareStress: with
  // none, the pair pass skips the term (it would add zeros).
  std::int64_t artificial_tensile_ = 0;
  double time_ = 0;
  long step_ = 0;
  StepStats stats_;
  PhaseSeconds phases_;
  bool lists_current_ = false;        // grid and neighbour lists match the particles' order
  bool derivatives_current_ = false;  // deriv_ is the last evaluation's, in today's order
  double drift_ = 0;  // the sum over steps since the lists were built of the largest travel, m
  GuardWarnings warnings_;
  // domain.outflow: remove: sand is outside the box, to be removed at the next sort.
  bool outflow_pending_ = false;
  bool outflow_logged_ = false;
  std::vector<std::int32_t>
      crossed_ids_;  // sorted ids of the grains counted in wall_crossing_grains
  std::array<long, 5> warnings_printed_{};  // per GuardKind, from kNotFinite
  // Mirror images after the last sort: their indices, each one's real particle, the planes
  // it is mirrored across (bit k: plane k), and per particle 1 for an image.
  std::vector<std::uint32_t> images_, image_source_;
  std::vector<std::uint8_t> image_mask_, image_;
  std::vector<std::uint32_t> index_of_id_;  // findImageSources: a real particle's index by id
  // Walls behind a plane that mirror a wall in front (pairs: index of the one behind, index of
  // the one in front, after the last sort), found once by id (walls do not move).
  std::vector<std::uint32_t> wall_images_;
  std::vector<std::pair<std::int32_t, std::int32_t>> wall_image_ids_;
  bool wall_images_found_ = false;
  // Sleeping sand after the last sort: 1 per sleeper (empty with time.sleep_speed 0), how
  // many, and the cells within one of awake sand faster than the sleep speed.
  std::vector<std::uint8_t> sleeping_;
  std::size_t sleepers_ = 0;
  std::vector<std::uint8_t> cells_near_fast_;
};

}  // namespace scree::solver
