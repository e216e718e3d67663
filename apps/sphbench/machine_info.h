// SPDX-License-Identifier: Apache-2.0
#pragma once
// What sphbench records of the machine and the process beside its figures: clocks, memory
// and the machine's description (CPU, load, compiler, build, git).
#include <nlohmann/json.hpp>
#include <string>

namespace scree::bench {

double now();     // steady clock, s
double cpuNow();  // CPU seconds of the whole process (all threads)
// kB from a line of /proc/self/status ("VmRSS:  1234 kB") in bytes, 0 if absent.
double statusBytes(const std::string& key);
double heapBytesInUse();
nlohmann::ordered_json machineInfo();

}  // namespace scree::bench
