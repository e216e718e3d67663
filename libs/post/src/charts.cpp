// SPDX-License-Identifier: Apache-2.0
#include "scree/post/charts.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace scree::post {
namespace {

namespace fs = std::filesystem;

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// Runs argv[0] with the arguments and returns its exit status, or -1 with `why` set.
int runProgram(const std::vector<std::string>& args, std::string& why) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    why = std::strerror(rc);
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      why = std::strerror(errno);
      return -1;
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  why = "killed by signal " + std::to_string(WTERMSIG(status));
  return -1;
}

}  // namespace

ChartOutcome drawColumnCollapseCharts(const ColumnCollapseResult& r, const std::string& outdir,
                                      const std::string& script, const std::string& python) {
  return runPlotScript(
      script, python,
      {outdir, "--case", r.case_name, "--initial-radius", number(r.initial.radius),
       "--initial-height", number(r.initial.height), "--runout-reference",
       number(r.runout_reference), "--height-reference", number(r.deposit_height_reference),
       "--stop-time-reference", number(r.stop_time_reference)},
      outdir, {"front.png", "profile.png"},
      "; front.csv, profile.csv, report.json and the report page are written all the same");
}

ChartOutcome runPlotScript(const std::string& script, const std::string& python,
                           const std::vector<std::string>& args, const std::string& outdir,
                           const std::vector<std::string>& images, const std::string& still) {
  ChartOutcome out;
  if (::access(python.c_str(), X_OK) != 0) {
    out.warning = "charts not drawn: " + python +
                  " is not installed (Debian: apt-get install python3-matplotlib)" + still;
    return out;
  }
  std::error_code ec;
  if (!fs::is_regular_file(script, ec)) {
    out.warning = "charts not drawn: the plot script " + script + " is missing" + still;
    return out;
  }
  for (const std::string& name : images) fs::remove(fs::path(outdir) / name, ec);
  std::vector<std::string> argv = {python, script};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string why;
  const int status = runProgram(argv, why);
  if (status == kPlotScriptNoMatplotlib) {
    out.warning = "charts not drawn: matplotlib is not installed for " + python +
                  " (Debian: apt-get install python3-matplotlib)" + still;
    return out;
  }
  if (status != 0) {
    out.warning = "charts not drawn: " + script + " failed (" +
                  (status < 0 ? why : "exit status " + std::to_string(status)) + ")" + still;
    return out;
  }
  for (const std::string& name : images)
    if (fs::is_regular_file(fs::path(outdir) / name, ec)) out.files.push_back(name);
  if (out.files.size() != images.size())
    out.warning = "charts: " + script + " succeeded but did not write every image";
  return out;
}

}  // namespace scree::post
