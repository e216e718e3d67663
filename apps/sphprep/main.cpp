// SPDX-License-Identifier: Apache-2.0
// sphprep: case file -> scene file (particles + run parameters), with a pre-flight report.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>
#include <unordered_map>

#include "mesh_case.h"
#include "scree/core/config.h"
#include "scree/core/error.h"
#include "scree/core/log.h"
#include "scree/core/models.h"
#include "scree/core/run_parameters.h"
#include "scree/geometry/initial_stress.h"
#include "scree/geometry/scene_builder.h"
#include "scree/io/atomic_file.h"
#include "scree/io/files.h"

namespace {

// The cost estimate: wall seconds per active particle and predictor-corrector step on an idle
// machine. Active: the sand and the wall particles within the kernel support of it, the set
// the solver walks at every step (walls elsewhere take part in the sorts only). Two threads:
// the demo's idle run, 25 s for 8,087 steps of 3,641 active particles; one thread: that times
// the measured two-thread speed-up of about 1.8 (docs/performance.md, "Cost estimate").
constexpr double kSecondsPerActiveParticleStep1Thread = 1.5e-6;
constexpr double kSecondsPerActiveParticleStep2Threads = 0.85e-6;
// Below this many particles across, a body's flow field is not resolved (a stake two particles
// wide has no particle between its faces' layers).
constexpr int kMinParticlesAcross = 4;

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// Wall particles within `reach` of any sand particle.
std::size_t wallsNearSand(const scree::ParticleSet& set, double reach) {
  using scree::field::kKind;
  using scree::field::kPosition;
  const auto x = set.f64(kPosition, 0), y = set.f64(kPosition, 1), z = set.f64(kPosition, 2);
  const auto kind = set.i32(kKind);
  auto cell = [&](double v) { return static_cast<long>(std::floor(v / reach)); };
  auto key = [](long i, long j, long k) {
    return (static_cast<std::uint64_t>(i + (1L << 20)) << 42) ^
           (static_cast<std::uint64_t>(j + (1L << 20)) << 21) ^
           static_cast<std::uint64_t>(k + (1L << 20));
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> sand;
  for (std::size_t i = 0; i < set.size(); ++i)
    if (kind[i] == scree::kSand) sand[key(cell(x[i]), cell(y[i]), cell(z[i]))].push_back(i);
  std::size_t near = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (kind[i] == scree::kSand) continue;
    bool found = false;
    for (long dk = -1; dk <= 1 && !found; ++dk)
      for (long dj = -1; dj <= 1 && !found; ++dj)
        for (long di = -1; di <= 1 && !found; ++di) {
          const auto it = sand.find(key(cell(x[i]) + di, cell(y[i]) + dj, cell(z[i]) + dk));
          if (it == sand.end()) continue;
          for (const std::size_t j : it->second) {
            const double d2 = (x[i] - x[j]) * (x[i] - x[j]) + (y[i] - y[j]) * (y[i] - y[j]) +
                              (z[i] - z[j]) * (z[i] - z[j]);
            if (d2 <= reach * reach) {
              found = true;
              break;
            }
          }
        }
    near += found;
  }
  return near;
}

std::string alongText(const std::array<double, 3>& d) {
  return "(" + fmt("%.3g", d[0]) + ", " + fmt("%.3g", d[1]) + ", " + fmt("%.3g", d[2]) + ")";
}

// What the lattice does not resolve, each as a warning (issued whether or not the pre-flight
// report is printed, and written to prep.json): bodies too thin, a solid's separate pieces
// joined by its particles, gaps inside a solid or between walls too narrow for the sand.
void resolutionWarnings(const scree::geometry::BuiltScene& scene, const scree::RunParameters& p) {
  const double dp = p.particle_spacing;
  const double support = p.kernelSupportRadius();
  for (const auto& part : scene.parts) {
    const auto& t = part.thinnest;
    if (t.bodies == 0) continue;
    const std::string what = part.kind + " '" + part.name + "'";
    if (t.particles < kMinParticlesAcross)
      scree::log::warn(what + ": its thinnest body is " + std::to_string(t.particles) +
                       " particles across (" + fmt("%.4g", t.extent) + " m along " +
                       alongText(t.direction) + "), below " + std::to_string(kMinParticlesAcross) +
                       ": the flow in and round it is not resolved; dp " +
                       fmt("%.3g", t.extent / kMinParticlesAcross) + " m or less resolves it");
    // Pieces of the mesh that the particles join: the gaps between them (or some of them)
    // are closed at this dp, whatever their faces' place on the lattice.
    if (part.piecesJoined())
      scree::log::warn(what + ": its mesh has " + std::to_string(part.mesh_pieces) +
                       " separate pieces but its particles make " + std::to_string(t.bodies) +
                       " bodies (centres within 1.5 dp joined): gaps between pieces are closed "
                       "at dp " +
                       fmt("%.3g", dp) +
                       " m and no sand passes them (unless the pieces touch by design); "
                       "lower dp until each gap is at least two spacings across");
    // Two spacings of free width hold two files of sand particles; one is a single file
    // pressed by both sides (a 1 cm gap at dp 1 cm).
    if (t.narrowest_gap >= 0 && t.narrowest_gap < 2 * dp - 1e-9 * dp)
      scree::log::warn(what + ": a gap between its bodies is " + fmt("%.3g", t.narrowest_gap) +
                       " m across (" + fmt("%.2g", t.narrowest_gap / dp) + " spacings, at (" +
                       fmt("%.4g", t.gap_at[0]) + ", " + fmt("%.4g", t.gap_at[1]) + ", " +
                       fmt("%.4g", t.gap_at[2]) +
                       ") m): the flow through it is not resolved; lower dp to about " +
                       fmt("%.3g", 0.5 * t.narrowest_gap) + " m (two spacings across)");
  }
  // Walls that touch by design (a stake on a panel, side walls on its edges, a mesh on the
  // floor) have particles that are lattice neighbours: dp, sqrt(2) dp or sqrt(3) dp apart, a
  // gap of at most 0.73 dp. No sand particle fits in a gap below dp (it needs 2 dp between
  // centres), so those count as contact, not as a gap to resolve.
  for (const auto& gap : scene.wall_gaps)
    if (gap.gap >= dp && gap.gap < support)
      scree::log::warn("the gap between walls '" + gap.first + "' and '" + gap.second + "' (" +
                       fmt("%.3g", gap.gap) + " m) is narrower than the kernel support (" +
                       fmt("%.3g", support) +
                       " m): sand in it sees both walls; widen it or lower dp");
}

// OUT/prep.json: the scene's parts, what the lattice resolves of them and every warning this
// sphprep issued, for scripts and sphstudy's table (the pre-flight report is for people).
void writePrepJson(const std::filesystem::path& path, const scree::geometry::BuiltScene& scene,
                   const scree::RunParameters& p) {
  using nlohmann::json;
  json parts = json::array();
  bool resolved = true;  // every piece of every mesh a body of its own
  for (const auto& part : scene.parts) {
    resolved = resolved && !part.piecesJoined();
    json j{{"name", part.name},
           {"kind", part.kind},
           {"particles", part.particles},
           {"mass_kg", part.mass}};
    if (part.thinnest.bodies > 0) {
      j["bodies"] = part.thinnest.bodies;
      j["thinnest_particles_across"] = part.thinnest.particles;
      j["narrowest_gap_m"] =
          part.thinnest.narrowest_gap >= 0 ? json(part.thinnest.narrowest_gap) : json(nullptr);
    }
    if (part.mesh_pieces > 0) j["mesh_pieces"] = part.mesh_pieces;
    parts.push_back(j);
  }
  const json out{{"case", p.case_name},
                 {"case_hash", p.case_hash},
                 {"dp_m", p.particle_spacing},
                 {"particles", scene.particles.size()},
                 {"geometry_resolved", resolved},
                 {"parts", parts},
                 {"warnings", scree::log::warningsIssued()}};
  scree::io::writeTextAtomically(path.string(), out.dump(2) + "\n");
}

void preflight(const scree::geometry::BuiltScene& scene, const scree::RunParameters& p) {
  std::printf("Scene '%s' (case hash %s)\n", p.case_name.c_str(), p.case_hash.c_str());
  std::printf("  %-24s %-6s %10s %12s\n", "part", "kind", "particles", "mass [kg]");
  std::size_t total = 0, sand = 0;
  for (const auto& part : scene.parts) {
    if (part.kind == "fill") sand += part.particles;
    std::printf("  %-24s %-6s %10zu %12.5g\n", part.name.c_str(), part.kind.c_str(), part.particles,
                part.mass);
    total += part.particles;
  }
  std::printf("  %-31s %10zu\n", "total", total);
  for (const auto& part : scene.parts)
    for (const auto& line : part.details)
      std::printf("  %s: %s\n", part.name.c_str(), line.c_str());
  // Resolution: the thinnest connected body of each fill and solid wall, in particles, and
  // the narrowest gap between a solid wall's bodies (warnings: resolutionWarnings()).
  for (const auto& part : scene.parts) {
    const auto& t = part.thinnest;
    if (t.bodies == 0) continue;
    std::printf(
        "  %s: thinnest body %d particles across (%.4g m along %s, the body about "
        "(%.4g, %.4g, %.4g) m; %zu bodies",
        part.name.c_str(), t.particles, t.extent, alongText(t.direction).c_str(), t.at[0], t.at[1],
        t.at[2], t.bodies);
    if (part.mesh_pieces > 0) std::printf(" of its mesh's %zu pieces", part.mesh_pieces);
    std::printf(")\n");
    if (t.narrowest_gap >= 0)
      std::printf("  %s: narrowest gap between its bodies %.4g m, at (%.4g, %.4g, %.4g) m\n",
                  part.name.c_str(), t.narrowest_gap, t.gap_at[0], t.gap_at[1], t.gap_at[2]);
  }
  const double support = p.kernelSupportRadius();
  const double dp = p.particle_spacing;
  std::vector<scree::geometry::WallGap> touching, apart;
  for (const auto& g : scene.wall_gaps) (g.gap < dp ? touching : apart).push_back(g);
  if (!touching.empty()) {
    std::string list;
    for (const auto& g : touching)
      list += (list.empty() ? "'" : ", '") + g.first + "' - '" + g.second + "'";
    std::printf(
        "  walls that touch (particles within 2 dp: no sand fits between them; a gap meant to "
        "let sand through needs a smaller dp): %s\n",
        list.c_str());
  }
  if (!apart.empty()) {
    const auto& g = apart.front();
    std::printf("  smallest gap between walls: %.4g m ('%s' - '%s'), kernel support %.4g m\n",
                g.gap, g.first.c_str(), g.second.c_str(), support);
  } else if (p.wall_names.size() > 1) {
    std::printf("  smallest gap between walls: none within %.4g m (kernel support %.4g m)\n",
                support + 2 * p.particle_spacing, support);
  }
  std::printf("  domain box: (%.4g, %.4g, %.4g) .. (%.4g, %.4g, %.4g) m\n", p.domain_min[0],
              p.domain_min[1], p.domain_min[2], p.domain_max[0], p.domain_max[1], p.domain_max[2]);
  const double h = p.smoothingLength();
  const double c = p.soundSpeed();
  // The step bound C h / (c + |v|max) with |v|max the free-fall speed over the scene's height
  // along gravity (the sand cannot go faster than falling all of it).
  const auto& g = p.gravity;
  const double gm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  double lo = 1e300, hi = -1e300;
  {
    const auto& set = scene.particles;
    const auto px = set.f64(scree::field::kPosition, 0), py = set.f64(scree::field::kPosition, 1),
               pz = set.f64(scree::field::kPosition, 2);
    for (std::size_t i = 0; i < set.size() && gm > 0; ++i) {
      const double along = (px[i] * g[0] + py[i] * g[1] + pz[i] * g[2]) / gm;
      lo = std::min(lo, along);
      hi = std::max(hi, along);
    }
  }
  const double top_speed = gm > 0 && hi > lo ? std::sqrt(2 * gm * (hi - lo)) : 0.0;
  const double dt_rest = p.cfl * h / c;
  const double dt = p.cfl * h / (c + top_speed);
  const double steps = (p.end_time - p.start_time) / dt;
  std::printf("  dp %.4g m, h %.4g m (%s, h/dp %.3g), support %.4g m\n", p.particle_spacing, h,
              std::string(nameOf(p.kernel)).c_str(), p.smoothing_ratio, p.kernelSupportRadius());
  // One stiffness: K and G, what they imply, and the waves they carry.
  const double nu = p.impliedPoissonRatio();
  std::printf(
      "  stiffness (%s): K %.4g Pa, G %.4g Pa, implied Poisson ratio %.3g (material %.3g), K0 = "
      "nu/(1 - nu) %.3g; E %.4g Pa of the material's %.4g\n",
      std::string(nameOf(p.stiffness_model)).c_str(), p.bulk_modulus, p.shear_modulus, nu,
      p.material.poisson_ratio, nu / (1 - nu),
      9 * p.bulk_modulus * p.shear_modulus / (3 * p.bulk_modulus + p.shear_modulus),
      p.material.youngs_modulus);
  if (nu < 0)
    std::printf(
        "  warning: K and G imply a negative Poisson ratio (K0 < 0: every loaded particle sits "
        "on the yield surface); stiffness.model mach or elastic keeps the material's\n");
  for (const auto& line : scree::geometry::describeInitialStress(scene, p))
    std::printf("  %s\n", line.c_str());
  const double bulk_wave = p.bulkWaveSpeed();
  std::printf(
      "  waves: P %.4g m/s (the time step's), bulk sqrt(K/rho0) %.4g m/s (the viscosity's); "
      "density within about 1 %% for flows up to %.2g m/s (Mach 0.1 on the P-wave)\n",
      c, bulk_wave, 0.1 * c);
  if (p.stress_diffusion > 0)
    std::printf(
        "  stress diffusion (Feng et al. 2021): delta %.3g on the deviatoric stress, coefficient "
        "delta h sqrt(K/rho0) %.3g m^2/s\n",
        p.stress_diffusion, p.stress_diffusion * p.smoothingLength() * bulk_wave);
  if (p.gradient_correction)
    std::printf(
        "  velocity gradient: kernel gradient correction (Bonet & Lok 1999), exact for a linear "
        "field where the support is cut\n");
  if (p.artificial_stress_epsilon > 0) {
    const std::string n = p.artificial_stress_exponent > 0
                              ? fmt("%.3g", p.artificial_stress_exponent)
                              : std::string("W(0)/W(dp) of the kernel");
    std::printf(
        "  artificial stress (Gray et al. 2001): epsilon %.3g on tensile principal stresses, "
        "exponent %s\n",
        p.artificial_stress_epsilon, n.c_str());
  }
  std::printf(
      "  time step %.3g s at rest, %.3g s at the free-fall speed %.3g m/s (CFL %.2g): about "
      "%.3g steps to t = %.3g s\n",
      dt_rest, dt, top_speed, p.cfl, steps, p.end_time);
  const std::size_t near = wallsNearSand(scene.particles, support);
  const double active = static_cast<double>(sand + near);
  auto duration = [](double t) {
    return t < 120    ? fmt("%.0f s", t)
           : t < 7200 ? fmt("%.1f min", t / 60)
                      : fmt("%.1f h", t / 3600);
  };
  std::printf(
      "  estimated cost: %.3g steps x %.0f active particles (%zu sand + %zu wall particles "
      "within the support of it at the start) = %.3g particle-steps: about %s on one thread, "
      "%s on two, of an idle machine (longer as the sand reaches more wall)\n",
      steps, active, sand, near, steps * active,
      duration(steps * active * kSecondsPerActiveParticleStep1Thread).c_str(),
      duration(steps * active * kSecondsPerActiveParticleStep2Threads).c_str());
  // A busy machine shares its cores: a run gets about cores / load of them.
  double load = 0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = 0;
    std::fclose(f);
  }
  const double cores = static_cast<double>(std::max(1u, std::thread::hardware_concurrency()));
  if (load > cores)
    std::printf(
        "  the machine is busy (load average %.3g on %.0f cores): expect about %.2g "
        "times as long\n",
        load, cores, load / cores);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "sphprep: turn a case file into a scene for sphrun.\n"
      "Reads CASE.yaml (material, pressure model, kernel, viscosity, time, gravity, fills and\n"
      "walls; every quantity with its unit), lays sand and boundary particles on the scene's\n"
      "lattice, prints a pre-flight report (particles per part, mass, domain, time step, cost)\n"
      "and writes OUT/scene.h5 (HDF5) with OUT/scene.xdmf to look at it in ParaView.\n"
      "\n"
      "Exit codes:\n"
      "   0  scene written\n"
      "   1  bad command line\n"
      "   2  bad case file: unreadable, empty or malformed YAML, unknown or missing key, wrong\n"
      "      unit, value out of range (the message names file, line and key)\n"
      "   3  any other failure, e.g. the output folder cannot be written\n"
      "\n"
      "CASE may also be a mesh or CAD file (STL, OBJ, PLY, OFF, STEP, IGES, BREP, .geo), with\n"
      "--obstacle files standing on it: sphprep makes up a case that runs to a result. It\n"
      "finds the up axis (turning it to z with rotate:). A chute (an open surface facing up)\n"
      "gets sand at its upper end, an open outflow past its lower end and a post: section\n"
      "(flow direction, surface, obstacles, regions up- and downstream of each), so that\n"
      "sphpost reports slope-flow metrics; a chute drawn level is taken as drawn in its\n"
      "slope's frame, gravity tilted 35 deg. Any other mesh stands on a catch floor with sand\n"
      "dropped onto it (the generic report). dp is the largest extent / 100 unless --set dp\n"
      "says otherwise; every choice is printed and the case is written to OUT/case.yaml."};
  // The model names a case may choose, from the one table per axis (scree/core/models.h).
  app.footer("Models, by the case key that chooses them:\n" + scree::modelReference());
  std::string case_path;
  std::string out_dir = ".";
  std::vector<std::string> overrides;
  std::vector<std::string> obstacles;
  bool quiet = false;
  app.add_option("case", case_path, "case file (YAML), e.g. cases/column_collapse_a0.9/case.yaml")
      ->required();
  app.add_option("-o,--output", out_dir, "folder for scene.h5 (default: current folder)");
  app.add_option("--set", overrides,
                 "override a case key, e.g. --set material.phi=32deg --set dp=0.01")
      ->take_all();
  app.add_option("--obstacle", obstacles,
                 "with a mesh as CASE: a mesh standing on it, in the same frame and units "
                 "(repeatable); it becomes a wall and a post.obstacles entry");
  app.add_flag("-q,--quiet", quiet, "print only errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a "success" parse error; anything else is exit status 1, as --help says.
    return app.exit(e) == 0 ? 0 : 1;
  }
  scree::log::setQuiet(quiet);

  try {
    if (!obstacles.empty() && !sphprep::isGeometryFile(case_path))
      throw scree::InputError(case_path, 0, "",
                              "--obstacle goes with a mesh file as CASE; in a case file, add "
                              "the obstacle to walls: instead");
    if (sphprep::isGeometryFile(case_path)) {
      scree::io::ensureWritableFolder(out_dir);
      std::vector<std::string> choices;
      sphprep::MeshCaseRequest request{case_path, obstacles, out_dir, std::nullopt};
      // A --set dp=... is applied to the written case like any override; the made-up sizes
      // (sand block, margins) follow it.
      for (const std::string& o : overrides)
        if (o.rfind("dp=", 0) == 0)
          request.dp = scree::CaseFile::fromString("units: SI\ndp: 1\n", "--set", {o})
                           .root()
                           .quantity("dp", scree::dim::kLength, scree::Bounds::positive());
      try {
        case_path = sphprep::writeCaseForMesh(request, choices);
      } catch (const scree::IoError&) {
        throw;
      } catch (const scree::Error& e) {
        // The reader's message starts with the path: keep it once.
        const std::string what = e.what(), prefix = case_path + ": ";
        throw scree::InputError(case_path, 0, "",
                                what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
      }
      if (!quiet) {
        std::printf("A case made up for the mesh (edit %s and rerun sphprep on it):\n",
                    case_path.c_str());
        for (const auto& c : choices) std::printf("  %s\n", c.c_str());
      }
    }
    const auto file = scree::CaseFile::load(case_path, overrides);
    const auto root = file.root();
    scree::RunParameters params = scree::parseRunParameters(root);
    auto scene = scree::geometry::buildScene(root, params);
    file.requireAllUsed();
    params.case_hash = file.hash();
    params.case_text = file.text();
    scree::resolveStiffness(params);
    scree::geometry::applyInitialStress(scene, params);
    resolutionWarnings(scene, params);
    if (!quiet) preflight(scene, params);

    scree::io::ensureWritableFolder(out_dir);
    const std::string scene_path = (std::filesystem::path(out_dir) / "scene.h5").string();
    scree::io::writeScene(scene_path, {params, scene.particles});
    scree::io::writeXdmfSeries((std::filesystem::path(out_dir) / "scene.xdmf").string(),
                               {scene_path}, {scree::io::FrameInfo{0, params.start_time, 0}},
                               {scene.particles.size()}, scene.particles.fields());
    writePrepJson(std::filesystem::path(out_dir) / "prep.json", scene, params);
    if (!quiet)
      std::printf("wrote %s (scene.xdmf for ParaView, prep.json: parts and warnings)\n",
                  scene_path.c_str());
  } catch (const scree::InputError& e) {
    std::fprintf(stderr, "sphprep: error: %s\n", e.what());
    return 2;
  } catch (const scree::Error& e) {
    std::fprintf(stderr, "sphprep: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
