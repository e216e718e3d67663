// SPDX-License-Identifier: Apache-2.0
// sphrun: scene file -> frames (elastic-perfectly-plastic SPH over time).
#include <omp.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "openmp_wait.h"
#include "run_loop.h"
#include "scree/core/error.h"
#include "scree/core/log.h"

int main(int argc, char** argv) {
  scree::app::useSleepingOpenMpWaits(argv);
  CLI::App app{
      "sphrun: run a scene made by sphprep.\n"
      "Writes OUT/frame_NNNNN.h5 every output interval, OUT/frames.xdmf (open it in ParaView\n"
      "for the whole time series) and OUT/checkpoint.h5 after every frame; --resume continues\n"
      "from the checkpoint and ends bit-identical to an uninterrupted run (same thread count\n"
      "not required: the pair loops run in chunks fixed by the particles, not by the threads,\n"
      "so results do not depend on it), with the guards' counts (guards.action: warn) carried\n"
      "on from the checkpoint.\n"
      "\n"
      "Exit codes:\n"
      "   0  finished\n"
      "   1  bad command line\n"
      "   2  bad input: unreadable, truncated or other-version scene or checkpoint\n"
      "   3  input/output failure (read-only or full disk, missing folder, an output folder\n"
      "      holding an earlier run's frames without --resume or --overwrite)\n"
      "  10  guard: NaN or inf in a field\n"
      "  11  guard: a particle left the domain box\n"
      "  12  guard: the stable time step fell below guards.min_time_step\n"
      "  13  guard: density left rho0 (1 +- guards.density_band)\n"
      "  14  guard: a sand particle got behind a wall's boundary particles (checked every\n"
      "      8 steps, from step 1)\n"
      "A guard writes the state where it tripped as one more frame, and prints the step,\n"
      "time, particle id and position. With guards.action: warn in the case, guards 11, 13\n"
      "and 14 warn instead (the first 3 of each printed, all counted in the log at every\n"
      "frame and at the end) and the run goes on; a particle that left the domain is\n"
      "removed. 10 and 12 always stop.\n"
      "Physics checks on every frame, logged the first time one fails (the run goes on;\n"
      "sphpost reports them): energy gained (the sand's kinetic plus gravitational energy\n"
      "above the first frame's by more than 1 % of m|g|H: lower time.cfl) and clumping\n"
      "(sand pairs closer than dp/2)."};
  scree::app::RunOptions opt;
  int threads = 0;
  bool quiet = false;
  app.add_option("scene", opt.scene_path, "scene file from sphprep (default: scene.h5)");
  app.add_option("-o,--output", opt.out_dir, "folder for frames and checkpoint (default: frames)");
  app.add_flag("--resume", opt.resume, "continue from OUT/checkpoint.h5");
  app.add_flag("--overwrite", opt.overwrite,
               "delete the frames, frames.xdmf, loads.csv and checkpoint.h5 an earlier run left "
               "in OUT "
               "first (without it, a folder holding them is refused)")
      ->excludes("--resume");
  app.add_option("--threads", threads,
                 "OpenMP threads (default: all cores; waiting threads sleep, as with "
                 "OMP_WAIT_POLICY=passive, unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--max-steps", opt.max_steps, "stop after this many steps (for tests)");
  app.add_option("--progress-seconds", opt.progress_seconds, "wall time between progress lines");
  app.add_flag("-q,--quiet", quiet, "print only errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a "success" parse error; anything else is exit status 1, as --help says.
    return app.exit(e) == 0 ? 0 : 1;
  }
  scree::log::setQuiet(quiet);
  if (threads > 0) omp_set_num_threads(threads);
  try {
    return scree::app::run(opt);
  } catch (const scree::IoError& e) {
    std::fprintf(stderr, "sphrun: error: %s\n", e.what());
    return 3;
  } catch (const scree::Error& e) {
    std::fprintf(stderr, "sphrun: error: %s\n", e.what());
    return 2;
  }
}
