// SPDX-License-Identifier: Apache-2.0
#include "scree/core/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <mutex>

namespace scree::log {
namespace {
bool g_quiet = false;  // set once by the app from --quiet
bool g_progress_open = false;
std::mutex g_warnings_mutex;
std::vector<std::string> g_warnings;
spdlog::logger& logger() {
  static auto l = [] {
    auto s = spdlog::stderr_color_mt("scree");
    s->set_pattern("[%l] %v");
    return s;
  }();
  return *l;
}
void closeLine() {
  if (g_progress_open) {
    std::fputc('\n', stderr);
    g_progress_open = false;
  }
}
}  // namespace

void info(const std::string& m) {
  if (g_quiet) return;
  closeLine();
  logger().info(m);
}
void warn(const std::string& m) {
  {
    const std::lock_guard lock(g_warnings_mutex);
    g_warnings.push_back(m);
  }
  closeLine();
  logger().warn(m);
}
void error(const std::string& m) {
  closeLine();
  logger().error(m);
}
void progress(const std::string& line) {
  if (g_quiet) return;
  if (isatty(STDERR_FILENO)) {
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    g_progress_open = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}
void endProgress() { closeLine(); }
void setQuiet(bool quiet) { g_quiet = quiet; }
std::vector<std::string> warningsIssued() {
  const std::lock_guard lock(g_warnings_mutex);
  return g_warnings;
}
}  // namespace scree::log
