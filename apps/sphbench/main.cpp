// SPDX-License-Identifier: Apache-2.0
// sphbench: the performance figures of issue 6 on the 3-D column collapse (a = 0.9).
//
// The scene is the case file's (cases/column_collapse_a0.9/case.yaml, read through the normal
// case-file path: CaseFile -> parseRunParameters -> buildScene -> resolveStiffness ->
// applyInitialStress) with two
// keys overridden: dp, chosen so that sand + floor particles come to about --particles, and
// the floor's radius, cut to --floor-factor times the column's radius so that most particles
// are sand. The solver then runs warm-up steps (the column starts to fall) and the timed steps;
// nothing but Solver::step() runs inside the timed loop.
#include <malloc.h>
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "machine_info.h"
#include "openmp_wait.h"
#include "scree/core/config.h"
#include "scree/core/error.h"
#include "scree/core/log.h"
#include "scree/core/run_parameters.h"
#include "scree/core/units.h"
#include "scree/geometry/initial_stress.h"
#include "scree/geometry/scene_builder.h"
#include "scree/solver/guards.h"
#include "scree/solver/solver.h"

namespace {

using json = nlohmann::ordered_json;
using scree::bench::cpuNow;
using scree::bench::heapBytesInUse;
using scree::bench::machineInfo;
using scree::bench::now;
using scree::bench::statusBytes;

struct Options {
  std::string case_path;
  long particles = 100000;
  int threads = 0;   // 0: OpenMP's default (all cores)
  long steps = -1;   // -1: automatic (see --help)
  long warmup = -1;  // -1: automatic
  double floor_factor = 1.5;
  std::string json_path;
  bool sweep = false;
  std::vector<long> sizes{10000, 30000, 100000, 300000, 1000000, 2000000};
  std::vector<int> thread_list{1, 2};
  int repeat = 1;          // sweep: runs of each size and thread count, interleaved
  long rebuild_every = 0;  // 0: when the solver's skin criterion asks
  bool quiet = false;
};

// Automatic step counts: a few hundred warm-up steps where that is affordable, so the column
// is falling when the clock starts, and about 1e7 particle-steps timed; both depend on N only.
long autoWarmup(long n) {
  return std::clamp<long>(std::lround(2e7 / static_cast<double>(n)), 5, 300);
}
long autoSteps(long n) {
  return std::clamp<long>(std::lround(1e7 / static_cast<double>(n)), 5, 200);
}

std::string defaultCasePath() {
  const std::string local = "cases/column_collapse_a0.9/case.yaml";
  if (std::ifstream(local).good()) return local;
  return std::string(SCREE_SOURCE_DIR) + "/" + local;
}

std::string lengthValue(double metres) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g m", metres);
  return buf;
}

struct Scene {
  scree::RunParameters params;
  scree::geometry::BuiltScene built;
  double floor_radius = 0;
  double column_radius = 0;
};

// The case with dp and the floor's radius set, through the same path as sphprep.
Scene buildAt(const std::string& case_path, double dp, double floor_factor) {
  Scene s;
  {
    const auto probe = scree::CaseFile::load(case_path);
    const auto fills = probe.root().list("fills");
    if (fills.empty() || fills[0].string("shape") != "cylinder")
      throw scree::Error("sphbench: the case's first fill must be the column (a cylinder)");
    s.column_radius = fills[0].quantity("radius", scree::dim::kLength);
  }
  s.floor_radius = floor_factor * s.column_radius;
  const auto file = scree::CaseFile::load(
      case_path, {"dp=" + lengthValue(dp), "walls.0.radius=" + lengthValue(s.floor_radius)});
  const auto root = file.root();
  s.params = scree::parseRunParameters(root);
  s.built = scree::geometry::buildScene(root, s.params);
  file.requireAllUsed();
  s.params.case_hash = file.hash();
  s.params.case_text = file.text();
  scree::resolveStiffness(s.params);
  scree::geometry::applyInitialStress(s.built, s.params);
  return s;
}

// dp such that sand + floor is about `target` particles: a few secant steps on
// log N(log dp) from the sand-only estimate, keeping the closest count.
Scene sceneFor(const std::string& case_path, long target, double floor_factor) {
  const auto probe = scree::CaseFile::load(case_path);
  const auto fill = probe.root().list("fills")[0];
  const double r = fill.quantity("radius", scree::dim::kLength);
  const double hgt = fill.quantity("height", scree::dim::kLength);
  const double volume = 3.14159265358979323846 * r * r * hgt;
  double dp = std::cbrt(volume / static_cast<double>(target));
  std::optional<Scene> best;
  double best_err = 1e300;
  double prev_ldp = 0, prev_lerr = 0;
  for (int it = 0; it < 8; ++it) {
    Scene s = buildAt(case_path, dp, floor_factor);
    const double n = static_cast<double>(s.built.particles.size());
    const double lerr = std::log(n / static_cast<double>(target));
    const double ldp = std::log(dp);
    if (std::abs(lerr) < best_err) {
      best_err = std::abs(lerr);
      best = std::move(s);
    }
    if (best_err < 0.005) break;
    // Slope d log N / d log dp: -3 for sand alone, secant once there are two points.
    double slope = -3.0;
    if (it > 0 && ldp != prev_ldp)
      slope = std::clamp((lerr - prev_lerr) / (ldp - prev_ldp), -3.5, -2.0);
    prev_ldp = ldp;
    prev_lerr = lerr;
    dp = std::exp(ldp - lerr / slope);
  }
  return std::move(*best);
}

struct Counts {
  std::size_t sand = 0, wall = 0;
};
Counts countKinds(const scree::ParticleSet& p) {
  Counts c;
  for (const auto k : p.i32(scree::field::kKind)) (k == scree::kSand ? c.sand : c.wall)++;
  return c;
}

json runOne(const Options& opt, long target, int threads) {
  if (threads > 0) omp_set_num_threads(threads);
  const int used_threads = omp_get_max_threads();
  const double rss0 = statusBytes("VmRSS"), heap0 = heapBytesInUse();
  const double t_setup0 = now();
  Scene scene = sceneFor(opt.case_path, target, opt.floor_factor);
  scree::ParticleSet& particles = scene.built.particles;
  const Counts counts = countKinds(particles);
  const auto n = particles.size();
  const long warmup = opt.warmup >= 0 ? opt.warmup : autoWarmup(static_cast<long>(n));
  const long steps = opt.steps > 0 ? opt.steps : autoSteps(static_cast<long>(n));
  const double dp = scene.params.particle_spacing;
  if (!opt.quiet)
    std::fprintf(stderr,
                 "sphbench: %zu particles (%zu sand, %zu wall), dp %.4g m, %d threads: %ld warm-up "
                 "+ %ld timed steps\n",
                 n, counts.sand, counts.wall, dp, used_threads, warmup, steps);

  scree::solver::Solver solver(scene.params, particles);
  // Give the scene builder's freed scratch back to the system (glibc keeps freed heap pages),
  // so that the RSS growth below counts what the run holds, not what building it left behind.
  malloc_trim(0);
  const double t_setup1 = now();
  for (long k = 0; k < warmup; ++k) solver.step();
  const double t_warm = now();
  const double sim_time_start = solver.time();
  const double speed_start = solver.lastStats().max_speed;

  // The timed loop: Solver::step() and two reads of its statistics, nothing else.
  const scree::solver::PhaseSeconds p0 = solver.phaseSeconds();
  std::uint64_t pairs = 0;
  const double t0 = now(), cpu0 = cpuNow();
  for (long k = 0; k < steps; ++k) {
    if (opt.rebuild_every > 0 && k % opt.rebuild_every == 0) solver.rebuildListsNextStep();
    solver.step();
    pairs += solver.lastStats().pairs;
  }
  const double t1 = now(), cpu1 = cpuNow();
  const scree::solver::PhaseSeconds p1 = solver.phaseSeconds();
  const double rss1 = statusBytes("VmRSS"), heap1 = heapBytesInUse();

  const double wall = t1 - t0;
  const double particle_steps = static_cast<double>(n) * static_cast<double>(steps);
  // lastStats().pairs counts, for one force pass (the step's last), the ordered pairs
  // (i sand, j != i sand or wall, |r_ij| < support): the pair terms the momentum loop
  // evaluates. A step has two such passes with the predictor-corrector, one with the leapfrog.
  const long evaluations = p1.evaluations - p0.evaluations;
  const double pair_terms =
      static_cast<double>(pairs) * static_cast<double>(evaluations) / static_cast<double>(steps);
  json r;
  r["case"] = opt.case_path;
  r["particles"] = n;
  r["particles_target"] = target;
  r["particles_sand"] = counts.sand;
  r["particles_wall"] = counts.wall;
  r["dp_m"] = dp;
  r["h_m"] = scene.params.smoothingLength();
  r["kernel"] = nameOf(scene.params.kernel);
  r["integrator"] = nameOf(scene.params.integrator);
  r["cfl"] = scene.params.cfl;
  r["column_radius_m"] = scene.column_radius;
  r["floor_radius_m"] = scene.floor_radius;
  r["threads"] = used_threads;
  r["warmup_steps"] = warmup;
  r["steps"] = steps;
  r["sim_time_at_timing_start_s"] = sim_time_start;
  r["max_speed_at_timing_start_m_per_s"] = speed_start;
  r["sim_time_at_end_s"] = solver.time();
  r["last_dt_s"] = solver.lastStats().dt;
  r["wall_seconds"] = wall;
  r["cpu_seconds"] = cpu1 - cpu0;
  r["particle_steps_per_cpu_s"] = particle_steps / (cpu1 - cpu0);
  r["force_evaluations"] = evaluations;
  // Time to an answer: simulated seconds per wall second over the timed steps.
  r["sim_seconds_per_wall_second"] = (solver.time() - sim_time_start) / wall;
  r["setup_seconds"] = t_setup1 - t_setup0;
  r["warmup_seconds"] = t_warm - t_setup1;
  r["particle_steps_per_s"] = particle_steps / wall;
  r["seconds_per_particle_step"] = wall / particle_steps;
  r["core_seconds_per_particle_step"] = wall * used_threads / particle_steps;
  // Per sand particle: walls own no pairs and cost little, and their share of the column's
  // particles falls from about a third at 10k to a tenth at 1M, which alone makes the cost per
  // particle-step (all particles) look size-dependent.
  r["seconds_per_sand_particle_step"] =
      wall / (static_cast<double>(counts.sand) * static_cast<double>(steps));
  r["pair_interactions_per_s"] = pair_terms / wall;
  r["neighbours_per_particle"] =
      static_cast<double>(pairs) / static_cast<double>(steps) / static_cast<double>(counts.sand);
  r["neighbours_per_particle_counts"] =
      "sand particles; ordered pairs within the support, self excluded";
  r["bytes_per_particle"] = solver.bytesPerParticle();
  // Three views of the memory: the solver's own account of its arrays (the figure tracked),
  // what the heap handed out over the run's setup and steps (the particle set, the solver,
  // everything), and the RSS growth (also pages the allocator keeps after the scene builder
  // freed its scratch).
  r["heap_growth_bytes_per_particle"] = (heap1 - heap0) / static_cast<double>(n);
  r["rss_growth_bytes_per_particle"] = (rss1 - rss0) / static_cast<double>(n);
  r["peak_rss_bytes"] = statusBytes("VmHWM");
  json ph;
  ph["sort_search"] = p1.sort - p0.sort;
  ph["stress"] = p1.stress - p0.stress;
  ph["forces"] = p1.forces - p0.forces;
  ph["integrate"] = p1.integrate - p0.integrate;
  ph["guards"] = p1.guards - p0.guards;
  ph["other"] = wall - (p1.total() - p0.total());
  r["phase_seconds"] = ph;
  // Sorts and list rebuilds inside the timed window: with Verlet lists a short window may
  // hold none, and then its figure leaves their cost out (docs/performance.md).
  r["list_rebuilds"] = p1.sorts - p0.sorts;
  r["rebuild_every"] = opt.rebuild_every;
  r["pair_chunks"] = solver.pairChunks();
  r["pair_colours"] = solver.pairColours();
  return r;
}

void printRun(const json& r) {
  const auto& ph = r["phase_seconds"];
  const double wall = r["wall_seconds"].get<double>();
  auto pct = [&](const char* k) { return 100.0 * ph[k].get<double>() / wall; };
  std::printf("particles               %ld (sand %ld, wall %ld), dp %.4g m, floor radius %.4g m\n",
              r["particles"].get<long>(), r["particles_sand"].get<long>(),
              r["particles_wall"].get<long>(), r["dp_m"].get<double>(),
              r["floor_radius_m"].get<double>());
  std::printf("threads                 %d\n", r["threads"].get<int>());
  std::printf("integrator              %s, time.cfl %.3g, %ld force evaluations\n",
              r["integrator"].get<std::string>().c_str(), r["cfl"].get<double>(),
              r["force_evaluations"].get<long>());
  std::printf(
      "steps                   %ld warm-up, %ld timed (t = %.4g .. %.4g s, max speed %.3g m/s at "
      "start)\n",
      r["warmup_steps"].get<long>(), r["steps"].get<long>(),
      r["sim_time_at_timing_start_s"].get<double>(), r["sim_time_at_end_s"].get<double>(),
      r["max_speed_at_timing_start_m_per_s"].get<double>());
  std::printf("wall time               %.3f s (CPU %.3f s: %.4g particle-steps per CPU second)\n",
              wall, r["cpu_seconds"].get<double>(), r["particle_steps_per_cpu_s"].get<double>());
  std::printf(
      "list rebuilds           %ld in the timed steps%s%s\n", r["list_rebuilds"].get<long>(),
      r["rebuild_every"].get<long>() > 0 ? " (forced by --rebuild-every)" : "",
      r["list_rebuilds"].get<long>() == 0 ? " (none: their cost is not in the figures)" : "");
  std::printf("pair chunks             %ld in %d colours (the chunks of one colour run at once)\n",
              r["pair_chunks"].get<long>(), r["pair_colours"].get<int>());
  std::printf("particle_steps_per_s    %.4g\n", r["particle_steps_per_s"].get<double>());
  std::printf("sim_s_per_wall_s        %.4g (simulated time per wall second)\n",
              r["sim_seconds_per_wall_second"].get<double>());
  std::printf("cost per particle-step  %.4g us (%.4g core-us)\n",
              1e6 * r["seconds_per_particle_step"].get<double>(),
              1e6 * r["core_seconds_per_particle_step"].get<double>());
  std::printf("pair_interactions_per_s %.4g\n", r["pair_interactions_per_s"].get<double>());
  std::printf("neighbours_per_particle %.2f (sand)\n", r["neighbours_per_particle"].get<double>());
  std::printf("bytes_per_particle      %ld (solver's account; heap growth %.0f, RSS growth %.0f)\n",
              r["bytes_per_particle"].get<long>(),
              r["heap_growth_bytes_per_particle"].get<double>(),
              r["rss_growth_bytes_per_particle"].get<double>());
  std::printf(
      "phases                  sort/search %.3f s (%.1f %%), stress %.3f s (%.1f %%), forces %.3f "
      "s (%.1f %%), integrate %.3f s (%.1f %%), guards %.3f s (%.1f %%), other %.3f s\n",
      ph["sort_search"].get<double>(), pct("sort_search"), ph["stress"].get<double>(),
      pct("stress"), ph["forces"].get<double>(), pct("forces"), ph["integrate"].get<double>(),
      pct("integrate"), ph["guards"].get<double>(), pct("guards"), ph["other"].get<double>());
}

void writeJson(const std::string& path, const json& j) {
  const std::string text = j.dump(2) + "\n";
  if (path == "-") {
    std::fputs(text.c_str(), stdout);
    return;
  }
  std::ofstream out(path);
  out << text;
  if (!out) throw scree::IoError(path, "cannot write the JSON file");
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// The runs of one size and thread count, in the order they ran.
std::vector<const json*> runsOf(const json& runs, long size, int threads) {
  std::vector<const json*> out;
  for (const auto& r : runs)
    if (r["particles_target"].get<long>() == size && r["threads"].get<int>() == threads)
      out.push_back(&r);
  return out;
}

double medianOf(const std::vector<const json*>& runs, const char* key) {
  std::vector<double> v;
  for (const json* r : runs) v.push_back((*r)[key].get<double>());
  return median(v);
}

// Every size at every thread count, --repeat times. This machine's speed drifts by tens of
// per cent over minutes (other guests on the host), so a repeat runs the thread counts back
// to back, in alternating order, and the speed-up of a size is the median over the repeats of
// the ratio within one repeat; the figures per size and thread count are medians too.
json sweep(const Options& opt) {
  json runs = json::array();
  std::printf("%10s %8s %8s %9s %3s %6s %11s %9s %11s %6s %6s %6s %6s\n", "particles", "sand",
              "wall", "dp [m]", "T", "steps", "p-steps/s", "us/p-step", "pairs/s", "neigh", "B/p",
              "frc %", "sort %");
  std::fflush(stdout);
  for (const long size : opt.sizes) {
    for (int rep = 0; rep < opt.repeat; ++rep) {
      std::vector<int> order = opt.thread_list;
      if (rep % 2) std::reverse(order.begin(), order.end());
      for (const int t : order) {
        json r = runOne(opt, size, t);
        r["repeat"] = rep;
        const double wall = r["wall_seconds"].get<double>();
        std::printf("%10ld %8ld %8ld %9.4g %3d %6ld %11.4g %9.4g %11.4g %6.1f %6ld %6.1f %6.1f\n",
                    r["particles"].get<long>(), r["particles_sand"].get<long>(),
                    r["particles_wall"].get<long>(), r["dp_m"].get<double>(),
                    r["threads"].get<int>(), r["steps"].get<long>(),
                    r["particle_steps_per_s"].get<double>(),
                    1e6 * r["seconds_per_particle_step"].get<double>(),
                    r["pair_interactions_per_s"].get<double>(),
                    r["neighbours_per_particle"].get<double>(), r["bytes_per_particle"].get<long>(),
                    100.0 * r["phase_seconds"]["forces"].get<double>() / wall,
                    100.0 * r["phase_seconds"]["sort_search"].get<double>() / wall);
        std::fflush(stdout);
        runs.push_back(std::move(r));
      }
    }
  }
  // Speed-up from the first to the last thread count, per size (the median over the repeats
  // of the ratio within a repeat); flatness per thread count, from the median costs.
  json speedups = json::array();
  if (opt.thread_list.size() >= 2) {
    const int t_lo = opt.thread_list.front(), t_hi = opt.thread_list.back();
    for (const long size : opt.sizes) {
      const auto a = runsOf(runs, size, t_lo), b = runsOf(runs, size, t_hi);
      if (a.empty() || a.size() != b.size()) continue;
      std::vector<double> ratios;
      for (std::size_t k = 0; k < a.size(); ++k)
        ratios.push_back((*b[k])["particle_steps_per_s"].get<double>() /
                         (*a[k])["particle_steps_per_s"].get<double>());
      const double s = median(ratios);
      const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
      speedups.push_back({{"particles", (*b[0])["particles"]},
                          {"threads_from", t_lo},
                          {"threads_to", t_hi},
                          {"speedup", s},
                          {"speedup_per_repeat", ratios}});
      std::printf("speed-up %d -> %d threads at %ld particles: %.3f", t_lo, t_hi,
                  (*b[0])["particles"].get<long>(), s);
      if (ratios.size() > 1)
        std::printf(" (median of %zu repeats, %.3f .. %.3f)", ratios.size(), *lo, *hi);
      std::printf("\n");
    }
  }
  json medians = json::array();
  for (const long size : opt.sizes)
    for (const int t : opt.thread_list) {
      const auto rs = runsOf(runs, size, t);
      if (rs.empty()) continue;
      medians.push_back(
          {{"particles", (*rs[0])["particles"]},
           {"particles_sand", (*rs[0])["particles_sand"]},
           {"threads", t},
           {"repeats", rs.size()},
           {"particle_steps_per_s", medianOf(rs, "particle_steps_per_s")},
           {"seconds_per_particle_step", medianOf(rs, "seconds_per_particle_step")},
           {"seconds_per_sand_particle_step", medianOf(rs, "seconds_per_sand_particle_step")}});
    }
  if (opt.repeat > 1)
    for (const auto& m : medians)
      std::printf("median of %ld at %ld particles, %d threads: %.4g particle-steps/s\n",
                  m["repeats"].get<long>(), m["particles"].get<long>(), m["threads"].get<int>(),
                  m["particle_steps_per_s"].get<double>());
  json flatness = json::array();
  for (const int t : opt.thread_list)
    for (const char* per : {"particle", "sand_particle"}) {
      const std::string key = std::string("seconds_per_") + per + "_step";
      double lo = 1e300, hi = 0;
      for (const auto& m : medians)
        if (m["threads"].get<int>() == t) {
          const double c = m[key].get<double>();
          lo = std::min(lo, c);
          hi = std::max(hi, c);
        }
      if (hi > 0) {
        flatness.push_back({{"threads", t},
                            {"per", per},
                            {"min_" + key, lo},
                            {"max_" + key, hi},
                            {"max_over_min", hi / lo}});
        std::printf("cost per %s-step on %d threads: %.4g .. %.4g us (max/min %.3f)\n",
                    per == std::string("particle") ? "particle" : "sand particle", t, 1e6 * lo,
                    1e6 * hi, hi / lo);
      }
    }
  json out;
  out["runs"] = runs;
  out["medians"] = medians;
  out["speedup"] = speedups;
  out["flatness"] = flatness;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  scree::app::useSleepingOpenMpWaits(argv);  // as sphrun
  CLI::App app{
      "sphbench: performance figures of the solver on the 3-D column collapse (a = 0.9).\n"
      "Builds cases/column_collapse_a0.9/case.yaml through the normal case-file path with dp\n"
      "chosen so that the particle count (sand + floor wall particles) is about --particles\n"
      "and the floor's radius cut to --floor-factor column radii, runs warm-up steps (the\n"
      "column starts to fall), then the timed steps, and prints particle-steps per second\n"
      "(whole step of the case's time.integrator, all particles), pair interactions per second,\n"
      "neighbours per sand particle, bytes per particle, the phase split and the machine.\n"
      "Automatic step counts (depend on N only): warm-up clamp(2e7/N, 5, 300),\n"
      "timed clamp(1e7/N, 5, 200).\n"
      "--sweep runs every --sizes at every --thread-list and reports the cost per\n"
      "particle-step and per sand particle-step (walls own no pairs; their share falls\n"
      "with N), and the speed-up; with --repeat R each size runs R times, the thread\n"
      "counts back to back in alternating order, and the figures are medians (the\n"
      "speed-up: of the ratios within a repeat), which the machine's drift moves less.\n"
      "\n"
      "Exit codes: 0 done, 1 bad command line, 2 bad case file, 3 other failure,\n"
      "4 a guard tripped during the run."};
  Options opt;
  opt.case_path = defaultCasePath();
  app.add_option("-n,--particles", opt.particles,
                 "about this many particles, sand + wall (default 100000)")
      ->check(CLI::Range(1000L, 100000000L));
  app.add_option("-t,--threads", opt.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  app.add_option("-s,--steps", opt.steps, "timed steps (default: automatic)")
      ->check(CLI::Range(1L, 1000000L));
  app.add_option("--warmup", opt.warmup, "warm-up steps before timing (default: automatic)")
      ->check(CLI::Range(0L, 1000000L));
  app.add_option("--json", opt.json_path, "write the figures as JSON to FILE ('-' for stdout)");
  app.add_option("--case", opt.case_path, "case file (default: the a = 0.9 column collapse)");
  app.add_option("--floor-factor", opt.floor_factor, "floor radius in column radii (default 1.5)")
      ->check(CLI::Range(1.0, 10.0));
  app.add_flag("--sweep", opt.sweep, "run every --sizes at every --thread-list");
  app.add_option("--sizes", opt.sizes,
                 "particle counts for --sweep (default 10k 30k 100k 300k 1M 2M)")
      ->delimiter(',');
  app.add_option("--thread-list", opt.thread_list, "thread counts for --sweep (default 1,2)")
      ->delimiter(',');
  app.add_option("--repeat", opt.repeat,
                 "--sweep: runs of each size and thread count, interleaved (default 1)")
      ->check(CLI::Range(1, 100));
  app.add_option("--rebuild-every", opt.rebuild_every,
                 "sort and rebuild the neighbour lists every K timed steps, so that windows of "
                 "any size carry the same share of that cost (default 0: only when the "
                 "particles have moved far enough, which a short window of a slow column may "
                 "never see)")
      ->check(CLI::Range(0L, 1000000L));
  app.add_flag("-q,--quiet", opt.quiet, "no progress lines on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  scree::log::setQuiet(true);  // the scene builder's and solver's info lines

  try {
    json out;
    out["benchmark"] = "sphbench column collapse a = 0.9";
    out["machine"] = machineInfo();
    if (opt.sweep) {
      json s = sweep(opt);
      for (auto& [k, v] : s.items()) out[k] = v;
    } else {
      json r = runOne(opt, opt.particles, opt.threads);
      printRun(r);
      for (auto& [k, v] : r.items()) out[k] = v;
    }
    const auto& m = out["machine"];
    std::printf("machine                 %s, nproc %ld, load at start %s, git %s\n",
                m["cpu_model"].get<std::string>().c_str(), m["nproc"].get<long>(),
                m["loadavg_at_start"].get<std::string>().c_str(),
                m["git_describe"].get<std::string>().c_str());
    if (!opt.json_path.empty()) writeJson(opt.json_path, out);
  } catch (const scree::solver::GuardError& e) {
    std::fprintf(stderr, "sphbench: guard tripped: %s\n", e.what());
    return 4;
  } catch (const scree::InputError& e) {
    std::fprintf(stderr, "sphbench: error: %s\n", e.what());
    return 2;
  } catch (const scree::Error& e) {
    std::fprintf(stderr, "sphbench: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
