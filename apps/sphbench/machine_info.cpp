// SPDX-License-Identifier: Apache-2.0
#include "machine_info.h"

#include <malloc.h>
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

#include "openmp_wait.h"

namespace scree::bench {
namespace {

using json = nlohmann::ordered_json;

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\n");
  const auto e = s.find_last_not_of(" \t\n");
  return b == std::string::npos ? std::string{} : s.substr(b, e - b + 1);
}

// The first "key : value" line of /proc/cpuinfo with this key, or "".
std::string cpuinfo(const std::string& key) {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon != std::string::npos && trim(line.substr(0, colon)) == key)
      return trim(line.substr(colon + 1));
  }
  return {};
}

std::string firstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return trim(line);
}

std::string gitDescribe() {
  const std::string cmd =
      "git -C '" SCREE_SOURCE_DIR "' describe --always --dirty --tags 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return trim(out);
}

}  // namespace

double now() {
  using C = std::chrono::steady_clock;
  return std::chrono::duration<double>(C::now().time_since_epoch()).count();
}

// CPU seconds of the whole process (all threads): on a shared machine the work done, which
// the wall time is not when other jobs take turns on the cores.
double cpuNow() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// kB from a line of /proc/self/status ("VmRSS:  1234 kB"), 0 if absent.
double statusBytes(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0) return 1024.0 * std::atof(line.c_str() + key.size() + 1);
  return 0;
}

// Bytes the heap has handed out and not taken back (glibc's count: small blocks plus mmapped
// ones), whatever pages the allocator keeps resident: how much memory the program holds.
double heapBytesInUse() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd);
}

json machineInfo() {
  json m;
  m["nproc"] = sysconf(_SC_NPROCESSORS_ONLN);
  m["cpu_model"] = cpuinfo("model name");
  m["cpu_mhz"] = cpuinfo("cpu MHz");
  m["cache_size"] = cpuinfo("cache size");
  m["loadavg_at_start"] = firstLine("/proc/loadavg");
  m["omp_max_threads_default"] = omp_get_max_threads();
  m["omp_wait_policy"] = scree::app::openMpWaitPolicy();
  m["compiler"] = __VERSION__;
  m["build_type"] = SCREE_BUILD_TYPE;
  m["solver_march_native"] = static_cast<bool>(SCREE_NATIVE_BUILD);
  m["git_describe"] = gitDescribe();
  return m;
}

}  // namespace scree::bench
