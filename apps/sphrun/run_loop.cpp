// SPDX-License-Identifier: Apache-2.0
#include "run_loop.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "load_recorder.h"
#include "scree/core/error.h"
#include "scree/core/log.h"
#include "scree/io/atomic_file.h"
#include "scree/io/files.h"
#include "scree/post/physics_checks.h"
#include "scree/post/rest.h"
#include "scree/post/sand.h"
#include "scree/solver/guards.h"
#include "scree/solver/solver.h"

namespace scree::app {
namespace {

namespace fs = std::filesystem;

// The deposit's rest sample of a state, as sphpost takes it from a frame (post/rest.h; the
// sand only, not the solver's mirror images: post::sandPoints).
post::RestSample restSample(double time, const post::SandPoints& sand) {
  if (sand.size() == 0) return {time, 0.0};
  return {time, post::speedPercentile(sand.speed, sand.mass, post::kRestPercentile)};
}
using io::FrameInfo;
using Clock = std::chrono::steady_clock;

// Adds the wall time of its scope to a total (the run's output phase).
class ScopeTimer {
 public:
  explicit ScopeTimer(double& total) : total_(total), start_(Clock::now()) {}
  ~ScopeTimer() { total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
  ScopeTimer(const ScopeTimer&) = delete;
  ScopeTimer& operator=(const ScopeTimer&) = delete;

 private:
  double& total_;
  Clock::time_point start_;
};

// "sort/search 1.2 s (3 %), ..." for the done line: the solver's phases over this run's
// steps, then the frames and checkpoints written, then the rest of the wall time.
std::string phaseSplit(const solver::PhaseSeconds& a, const solver::PhaseSeconds& b, double output,
                       double wall) {
  const std::pair<const char*, double> parts[] = {
      {"sort/search", b.sort - a.sort},
      {"stress", b.stress - a.stress},
      {"forces", b.forces - a.forces},
      {"integrate", b.integrate - a.integrate},
      {"guards", b.guards - a.guards},
      {"output", output},
      {"other", wall - (b.total() - a.total()) - output}};
  std::string out;
  for (const auto& [name, seconds] : parts) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s %.3g s (%.0f %%", out.empty() ? "" : ", ", name, seconds,
                  100.0 * seconds / std::max(wall, 1e-9));
    out += buf;
    // How many sorts and list rebuilds the sort time is for (time.list_skin sets how often).
    if (out.size() == std::strlen(buf))
      out += ", " + std::to_string(b.sorts - a.sorts) + " rebuilds";
    out += ')';
  }
  return out;
}

class FrameWriter {
 public:
  FrameWriter(std::string dir, const RunParameters& params)
      : dir_(std::move(dir)), params_(params) {}

  void write(const FrameInfo& info, ParticleSet& particles) {
    io::writeFrame(path(io::frameFileName(info.index)), info, params_, particles);
    if (static_cast<std::size_t>(info.index) < infos_.size()) {
      infos_.resize(info.index);
      counts_.resize(info.index);
    }
    infos_.push_back(info);
    counts_.push_back(particles.size());  // shrinks where guards.action: warn removed sand
    std::vector<std::string> files;
    for (const auto& i : infos_) files.push_back(path(io::frameFileName(i.index)));
    std::vector<FieldSpec> frame_fields;
    for (const auto& f : particles.fields())
      if (f.in_frames) frame_fields.push_back(f);
    io::writeXdmfSeries(path("frames.xdmf"), files, infos_, counts_, frame_fields);
  }
  // Frames already written before a checkpoint, restored on --resume.
  void restore(std::vector<FrameInfo> infos, std::vector<std::size_t> counts) {
    infos_ = std::move(infos);
    counts_ = std::move(counts);
  }
  const std::vector<FrameInfo>& infos() const { return infos_; }
  const std::vector<std::size_t>& counts() const { return counts_; }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }

 private:
  std::string dir_;
  const RunParameters& params_;
  std::vector<FrameInfo> infos_;
  std::vector<std::size_t> counts_;  // particles in each frame
};

// What the guards found where guards.action: warn let the run go on. With domain.outflow:
// remove, the sand removed left through the open boundary: counted apart, not a warning.
long warningTotal(const solver::GuardWarnings& w, bool outflow) {
  return w.total() - (outflow ? w.removed : 0);
}
std::string outflowCount(const solver::GuardWarnings& w) {
  return std::to_string(w.removed) +
         " sand particles have left the domain box (domain.outflow: remove)";
}
std::string warningCounts(const solver::GuardWarnings& w, bool outflow) {
  return "guards (action: warn) so far: " +
         (outflow ? std::string()
                  : std::to_string(w.removed) + " particles removed (left-domain), ") +
         std::to_string(w.wall_crossing_grains) + " grains found behind a wall (" +
         std::to_string(w.wall_crossings) + " detections, one per grain per check), " +
         std::to_string(w.density) + " particle-steps outside the density band";
}

std::string formatDuration(double s) {
  char buf[32];
  if (!std::isfinite(s)) return "?";
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
  else
    std::snprintf(buf, sizeof buf, "%.1fh", s / 3600);
  return buf;
}

// The files an earlier run left in the output folder: its frames, XDMF, loads and checkpoint.
std::vector<fs::path> earlierRunFiles(const std::string& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool frame = name.size() >= 14 && name.rfind("frame_", 0) == 0 &&
                       name.compare(name.size() - 3, 3, ".h5") == 0 &&
                       name.find_first_not_of("0123456789", 6) == name.size() - 3;
    if (frame || name == "checkpoint.h5" || name == "frames.xdmf" || name == io::kLoadsCsv)
      out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A run that does not resume starts in a folder without another run's frames: mixed with
// this run's, they would read as one run (sphpost refuses frames of two cases; ParaView and
// a scene of the same case name do not tell). Refused, with what to do, unless --overwrite,
// which deletes them first; nothing is deleted otherwise.
void claimOutputFolder(const RunOptions& opt, const RunParameters& params) {
  const std::vector<fs::path> files = earlierRunFiles(opt.out_dir);
  if (files.empty()) return;
  if (opt.overwrite) {
    for (const auto& f : files) {
      std::error_code ec;
      if (!fs::remove(f, ec) && ec)
        throw IoError(f.string(), "cannot remove it for --overwrite: " + ec.message());
    }
    log::info("--overwrite: removed " + std::to_string(files.size()) +
              " files of an earlier run from " + opt.out_dir);
    return;
  }
  std::size_t frames = 0;
  std::string of_case;
  for (const auto& f : files) {
    if (f.extension() != ".h5" || f.filename() == "checkpoint.h5") continue;
    ++frames;
    if (of_case.empty()) {
      const auto summary = io::peekFile(f.string());
      of_case =
          !summary ? " (" + f.filename().string() + " is not a readable frame)"
          : summary->case_hash == params.case_hash
              ? " of this case ('" + summary->case_name + "', hash " + summary->case_hash + ")"
              : " of case '" + summary->case_name + "' (hash " + summary->case_hash +
                    "; this scene is '" + params.case_name + "', hash " + params.case_hash + ")";
    }
  }
  const std::string held = frames > 0 ? std::to_string(frames) + " frames"
                                      : std::string("the checkpoint, frames.xdmf or loads.csv");
  throw IoError(opt.out_dir,
                "holds " + held + " of an earlier run" + of_case +
                    ", which this run's frames would mix with; nothing was changed. Choose "
                    "another output folder (-o), continue that run with --resume (same scene), "
                    "or replace it with --overwrite (deletes its frames, frames.xdmf and "
                    "checkpoint.h5)");
}

}  // namespace

int run(const RunOptions& opt) {
  io::Scene scene = io::readScene(opt.scene_path);
  RunParameters& params = scene.params;
  const bool outflow = params.domain_outflow == Outflow::remove;
  ParticleSet& particles = scene.particles;
  FrameWriter frames(opt.out_dir, params);
  const std::string checkpoint_path = frames.path("checkpoint.h5");
  // Checked before the folder is made, so that a failed --resume leaves nothing behind.
  if (opt.resume && !fs::exists(checkpoint_path))
    throw IoError(checkpoint_path, "no checkpoint to resume from (run without --resume)");
  io::ensureWritableFolder(opt.out_dir);
  if (!opt.resume) claimOutputFolder(opt, params);

  double next_output = params.start_time;
  int next_index = 0;
  double start_time = params.start_time;
  long start_step = 0;
  solver::GuardWarnings restored_warnings;
  std::vector<std::int32_t> restored_crossed_ids;
  std::vector<double> restored_load_interval;
  solver::IntegratorState restored_integrator_state;
  if (opt.resume) {
    io::Checkpoint cp;
    try {
      cp = io::readCheckpoint(checkpoint_path);
    } catch (const FormatError& e) {
      // Damaged or truncated: the frames before it are intact, but this run cannot go on.
      std::string what = e.what();
      if (what.rfind(checkpoint_path + ": ", 0) == 0) what.erase(0, checkpoint_path.size() + 2);
      throw FormatError(checkpoint_path, what +
                                             "; --resume cannot continue from it: run without "
                                             "--resume to start over (the frames in " +
                                             opt.out_dir + " are then rewritten)");
    }
    if (cp.params.case_hash != params.case_hash)
      throw FormatError(checkpoint_path, "checkpoint is of case '" + cp.params.case_name +
                                             "' (hash " + cp.params.case_hash +
                                             ") but the scene is of case '" + params.case_name +
                                             "' (hash " + params.case_hash +
                                             "): resume with the scene it was made from");
    ParticleSet restored = std::move(cp.particles);
    addStandardFields(restored);  // fields not in checkpoints (pressure) come back as zeros
    particles = std::move(restored);
    frames.restore(std::move(cp.frames), std::move(cp.frame_particles));
    restored_warnings = cp.guard_counts;
    restored_crossed_ids = std::move(cp.crossed_grains);
    restored_load_interval = std::move(cp.load_interval);
    restored_integrator_state = std::move(cp.integrator_state);
    start_time = cp.time;
    start_step = cp.step;
    next_output = cp.next_output_time;
    next_index = cp.last_frame.index + 1;
    log::info("resuming at t = " + std::to_string(cp.time) + " s, step " + std::to_string(cp.step));
  }

  // Frames carry the force of the sand on each wall particle (sphpost's obstacle forces).
  if (!particles.hasField(field::kWallForce))
    particles.addField({std::string(field::kWallForce), FieldType::Float64, 3, "N", true, false});
  solver::Solver solver(params, particles);
  solver.setClock(start_time, start_step);
  // The wall loads, finer than the frames (loads.csv); continued from the checkpoint on --resume.
  LoadRecorder loads(frames.path(io::kLoadsCsv), params, opt.resume, start_time, start_step);
  if (!restored_load_interval.empty() && !loads.restore(restored_load_interval))
    throw FormatError(checkpoint_path,
                      "checkpoint's load interval does not fit the scene's walls; --resume "
                      "cannot continue from it: run without --resume to start over");
  if (opt.resume && loads.startedFresh())
    log::warn(frames.path(io::kLoadsCsv) + " was missing: its rows start at the checkpoint, t = " +
              std::to_string(start_time) + " s");
  try {
    solver.restoreGuardWarnings(restored_warnings, std::move(restored_crossed_ids));
  } catch (const std::invalid_argument&) {
    throw FormatError(checkpoint_path,
                      "checkpoint's guard counts are damaged; --resume cannot continue from it: "
                      "run without --resume to start over");
  }
  try {
    solver.restoreIntegratorState(restored_integrator_state);
  } catch (const std::invalid_argument& e) {
    throw FormatError(checkpoint_path, std::string("checkpoint's integrator state does not fit "
                                                   "the scene's time.integrator (") +
                                           e.what() +
                                           "); --resume cannot continue from it: "
                                           "run without --resume to start over");
  }
  if (restored_warnings.total() > 0)
    log::warn("resuming with the checkpoint's counts: " +
              warningCounts(restored_warnings, outflow));

  double output_seconds = 0;  // frames and checkpoints written inside the timed loop
  auto writeCheckpoint = [&] {
    const ScopeTimer timer(output_seconds);
    // The load rows up to this state reach the disk before the checkpoint that vouches for
    // them; the interval under way goes into the checkpoint.
    loads.flush();
    io::Checkpoint cp;
    cp.last_frame = frames.infos().back();
    cp.time = solver.time();
    cp.step = solver.stepCount();
    cp.next_output_time = next_output;
    cp.frames = frames.infos();
    cp.frame_particles = frames.counts();
    cp.guard_counts = solver.guardWarnings();
    cp.crossed_grains = solver.crossedGrainIds();
    cp.load_interval = loads.partial();
    cp.integrator_state = solver.integratorState();
    cp.params = params;
    cp.particles = particles;
    io::writeCheckpoint(checkpoint_path, cp);
    // A run resumed from here starts with fresh neighbour lists: so does this one.
    solver.rebuildListsNextStep();
  };
  long warnings_logged = warningTotal(restored_warnings, outflow);
  long outflow_logged = outflow ? restored_warnings.removed : 0;
  // The physics checks on each frame (post/physics_checks.h), each logged the first time it
  // fails; the energy's reference is the first frame, read back on --resume.
  post::PhysicsChecks checks(params.gravity, params.particle_spacing);
  if (opt.resume) {
    const io::FrameInfo& first = frames.infos().front();
    const std::string path = frames.path(io::frameFileName(first.index));
    try {
      checks.addFrame(first.time, post::sandPoints(io::readFrame(path).particles));
    } catch (const Error& e) {  // a diagnosis only: the run goes on from the checkpoint
      log::warn(std::string("physics check: the first frame could not be read (") + e.what() +
                "): the energy is measured from the checkpoint's state instead");
    }
  }
  // The last frame's sand, for the physics checks and the rest sample.
  post::SandPoints frame_sand;
  auto checkPhysics = [&] {
    frame_sand = post::sandPoints(particles);
    const post::PhysicsChecks::News news = checks.addFrame(solver.time(), frame_sand);
    char line[400];
    if (news.energy_gained) {
      std::snprintf(line, sizeof line,
                    "physics check: energy gained at t = %.4g s: the sand's kinetic plus "
                    "gravitational energy is %.3g m|g|H above the first frame's (tolerance %.3g): "
                    "the time integration made it; lower time.cfl, or use time.integrator: "
                    "predictor_corrector",
                    solver.time(), checks.lastEnergyGain(), post::kEnergyGainTolerance);
      log::endProgress();
      log::warn(line);
    }
    // Clumping is an info line: cohesionless sand on the tension cut (stress-free) shows it in
    // every case at today's defaults (docs/speed.md, "The stability map"); a warning on every
    // run would teach users to skip warnings.
    if (news.clumped) {
      std::snprintf(line, sizeof line,
                    "physics check: clumping at t = %.4g s: %lld sand pairs closer than %.3g dp "
                    "(particles pulled together, or meeting with no pressure between them); "
                    "sphpost reports the most in one frame (close_sand_pairs)",
                    solver.time(), static_cast<long long>(checks.lastClosePairs()),
                    post::kClumpDistance);
      log::endProgress();
      log::info(line);
    }
  };
  auto writeFrame = [&] {
    const ScopeTimer timer(output_seconds);
    solver.updateDerivedFields();
    frames.write({next_index, solver.time(), solver.stepCount()}, particles);
    ++next_index;
    checkPhysics();
    const solver::GuardWarnings& w = solver.guardWarnings();
    if (warningTotal(w, outflow) != warnings_logged) {
      warnings_logged = warningTotal(w, outflow);
      log::endProgress();
      log::warn(warningCounts(w, outflow) + " (at t = " + std::to_string(solver.time()) + " s)");
    }
    if (outflow && w.removed != outflow_logged) {
      outflow_logged = w.removed;
      log::endProgress();
      log::info(outflowCount(w) + " (at t = " + std::to_string(solver.time()) + " s)");
    }
  };

  if (!opt.resume) {
    writeFrame();
    next_output += params.output_interval;
    writeCheckpoint();
  }
  // time.stop_at_rest: the frames' rest samples so far (a resumed run reads its frames back).
  std::vector<post::RestSample> rest_samples;
  if (params.stop_at_rest) {
    if (opt.resume) {
      // A frame that cannot be read leaves its sample out (the rest rule then sees fewer
      // frames), with a warning: it is no reason to stop the run.
      std::size_t unread = 0;
      for (const auto& info : frames.infos()) {
        try {
          rest_samples.push_back(restSample(
              info.time, post::sandPoints(
                             io::readFrame(frames.path(io::frameFileName(info.index))).particles)));
        } catch (const Error& e) {
          if (unread++ == 0)
            log::warn(std::string("time.stop_at_rest: a frame could not be read (") + e.what() +
                      "): its rest sample is left out");
        }
      }
      if (rest_samples.empty())
        rest_samples.push_back(restSample(solver.time(), post::sandPoints(particles)));
    } else {
      rest_samples.push_back(restSample(solver.time(), frame_sand));  // the first frame's
    }
  }
  const auto atRest = [&] {
    return params.stop_at_rest &&
           post::restOf(rest_samples, params.rest_speed, params.rest_hold).at_rest;
  };

  const auto wall0 = std::chrono::steady_clock::now();
  const solver::PhaseSeconds phases0 = solver.phaseSeconds();
  output_seconds = 0;
  auto last_progress = wall0;
  const long steps0 = solver.stepCount();
  const double sim0 = solver.time();
  // Times are compared with a tolerance of a millionth of the interval so that the
  // accumulated sum of dt hitting an output time exactly does not skip it.
  const double tol = 1e-6 * params.output_interval;
  try {
    while (solver.time() < params.end_time - tol && !atRest()) {
      if (opt.max_steps >= 0 && solver.stepCount() - steps0 >= opt.max_steps) break;
      solver.step();
      loads.afterStep(solver.time(), solver.stepCount(), solver.lastStats().dt,
                      solver.wallForceByWall());
      // The run's last load row (the last checkpoint then holds no interval under way).
      if (solver.time() >= params.end_time - tol) loads.finish(solver.time(), solver.stepCount());
      if (solver.time() >= next_output - tol) {
        writeFrame();
        while (next_output <= solver.time() + tol) next_output += params.output_interval;
        if (params.stop_at_rest) {
          rest_samples.push_back(restSample(solver.time(), frame_sand));  // writeFrame's
          if (atRest()) loads.finish(solver.time(), solver.stepCount());  // the last row
        }
        writeCheckpoint();
      }
      const auto now = std::chrono::steady_clock::now();
      const double since = std::chrono::duration<double>(now - last_progress).count();
      if (since >= opt.progress_seconds) {
        last_progress = now;
        const double wall = std::chrono::duration<double>(now - wall0).count();
        const double steps = static_cast<double>(solver.stepCount() - steps0);
        const double rate = steps * static_cast<double>(particles.size()) / wall;
        const double eta = (params.end_time - solver.time()) / (solver.time() - sim0) * wall;
        char line[200];
        std::snprintf(line, sizeof line,
                      "t %.4f / %.4f s  step %ld  dt %.3g s  %.3g particle-steps/s  "
                      "v_max %.3g m/s  ETA %s",
                      solver.time(), params.end_time, solver.stepCount(), solver.lastStats().dt,
                      rate, solver.lastStats().max_speed, formatDuration(eta).c_str());
        std::string text = line;
        if (params.sleep_speed > 0)
          text += "  asleep " + std::to_string(solver.sleepingParticles());
        log::progress(text);
      }
    }
  } catch (const solver::GuardError& e) {
    log::endProgress();
    log::error(e.what());
    writeFrame();
    loads.finish(solver.time(), solver.stepCount());
    log::error("wrote the state at the guard as " + frames.path(io::frameFileName(next_index - 1)) +
               " for inspection (open frames.xdmf in ParaView)");
    return e.exitCode();
  }
  log::endProgress();
  if (atRest()) {
    const auto rest = post::restOf(rest_samples, params.rest_speed, params.rest_hold);
    char line[300];
    std::snprintf(line, sizeof line,
                  "the sand has been at rest since t = %.4g s (99th-percentile speed below "
                  "%.3g m/s for %.3g s): stopped at t = %.4g s of time.end %.4g s "
                  "(time.stop_at_rest)",
                  rest.since, params.rest_speed, rest.held, solver.time(), params.end_time);
    log::info(line);
  }
  // The last state is always a frame, so post-processing sees the end of the run.
  if (frames.infos().back().step != solver.stepCount()) {
    writeFrame();
    writeCheckpoint();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double steps = static_cast<double>(solver.stepCount() - steps0);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.3g",
                steps * static_cast<double>(particles.size()) / std::max(wall, 1e-9));
  log::info("done: t = " + std::to_string(solver.time()) + " s in " +
            std::to_string(solver.stepCount()) + " steps, " + std::to_string(next_index) +
            " frames, wall " + formatDuration(wall) + ", " + rate + " particle-steps/s");
  log::info("time by phase: " + phaseSplit(phases0, solver.phaseSeconds(), output_seconds, wall));
  if (outflow && solver.guardWarnings().removed > 0)
    log::info(outflowCount(solver.guardWarnings()));
  if (warningTotal(solver.guardWarnings(), outflow) > 0)
    log::warn("done with warnings: " + warningCounts(solver.guardWarnings(), outflow));
  return 0;
}

}  // namespace scree::app
