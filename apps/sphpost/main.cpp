// SPDX-License-Identifier: Apache-2.0
// sphpost: the metrics of a finished (or running) simulation from its frames folder, compared
// with the published laws, as CSV, JSON, charts and a short summary. Thin: the metrics and the
// report live in scree::post.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "scree/core/error.h"
#include "scree/core/log.h"
#include "scree/post/frames.h"
#include "scree/post/report.h"

namespace {

namespace fs = std::filesystem;

constexpr const char* kPlotScript = "plot_column_collapse.py";

const char* kDescription =
    R"(sphpost: metrics of a granular column collapse from the solver's frames.

Reads FRAMES/frame_NNNNN.h5 (all from one case) and writes into OUTDIR:
  front.csv    time_s, front_radius_m, scaled_runout = (R - R_i)/R_i, one row per frame
  profile.csv  radius_m, height_m: the final deposit, azimuthally, on annuli of width dp
  front.png, profile.png   charts (plot_column_collapse.py with /usr/bin/python3, matplotlib)
  report.json  every metric, its reference and relative error (schema_version 1)

Definitions (sand particles only; dp = particle spacing; each particle fills a cell of dp):
  axis       vertical line through the first frame's sand centre of mass (x, y)
  R_i, H_i   initial radius: max radial distance + dp/2; height: max z + dp/2 - floor,
             floor = min z - dp/2 (first frame); aspect ratio a = H_i / R_i
  front      radius holding 99.5 % of the sand mass (counted to r + dp/2): a mass percentile,
             robust to the few grains that run ahead; runout_m = front at the last frame
  deposit_height_m   max z + dp/2 - floor over sand within R_i/4 of the axis, last frame
  stop_time_s        the earliest frame time (counted from the first frame) after which
                     the front stays within 0.5 dp of the final runout

References (Lube, Huppert, Sparks & Hallworth 2004, J. Fluid Mech. 508):
  (R_inf - R_i)/R_i = 1.24 a for a < 1.7, 1.6 a^(1/2) above
  H_inf = H_i for a < 0.74, H_inf/R_i = 0.88 a^(1/6) above (secondary sources: wider tolerance)
  motion stops after about 3 (H_i/g)^(1/2)

Exit status: 0 done, 1 bad command line, 2 an error (no frames, an unreadable frame,
frames of different cases).)";

// The folder of this executable, where the build puts the plot script.
fs::path executableFolder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "sphpost"};
  std::string frames = "frames";
  std::string outdir = ".";
  std::string scene = std::string(scree::post::kColumnCollapseScene);
  bool no_plots = false;
  bool quiet = false;
  app.add_option("FRAMES", frames, "frames folder written by sphrun")->capture_default_str();
  app.add_option("-o,--output", outdir, "folder for the CSV, JSON and charts (created)")
      ->capture_default_str();
  // Only one scene's metrics exist so far; the option names it so a second scene is an
  // addition, not a change of the command line.
  app.add_option("--scene", scene, "which scene's metrics")
      ->check(CLI::IsMember({std::string(scree::post::kColumnCollapseScene)}))
      ->capture_default_str();
  app.add_flag("--no-plots", no_plots, "write CSV and JSON only, do not run the plot script");
  app.add_flag("-q,--quiet", quiet, "print warnings and errors only");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a "success" parse error; anything else is exit status 1, as --help says.
    return app.exit(e) == 0 ? 0 : 1;
  }

  try {
    scree::log::setQuiet(quiet);
    scree::post::Progress progress;
    // A line per frame would flood a log file; the in-place line is for a terminal only.
    if (!quiet && ::isatty(STDERR_FILENO))
      progress = [](std::size_t done, std::size_t total) {
        scree::log::progress("sphpost: read frame " + std::to_string(done) + " of " +
                             std::to_string(total));
      };
    const scree::post::ColumnCollapseResult result =
        scree::post::analyseColumnCollapse(frames, progress);
    if (!quiet) scree::log::endProgress();

    std::string script;
    if (!no_plots) script = (executableFolder() / kPlotScript).string();
    const scree::post::WrittenReport written =
        scree::post::writeColumnCollapseReport(result, outdir, script);

    for (const std::string& w : written.warnings) std::cerr << "sphpost: warning: " << w << "\n";
    if (!quiet) {
      std::cout << scree::post::summaryText(result) << "  wrote into " << outdir << ":";
      for (const std::string& f : written.files) std::cout << " " << f;
      std::cout << "\n";
    }
  } catch (const scree::Error& e) {
    scree::log::endProgress();
    std::cerr << "sphpost: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
