// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shared by the libFuzzer targets: a scratch file per process for readers that take a path.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace scree::fuzz {

// A path in /dev/shm (memory) where it exists, else the temporary folder; one per process
// so that parallel fuzzing jobs (-jobs=N) do not share it. `suffix` picks the extension.
inline std::string scratchPath(const std::string& suffix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir =
      fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
  return (dir / ("scree_fuzz_" + std::to_string(::getpid()) + suffix)).string();
}

inline void writeScratch(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// The input of the case-file targets: the case text, then optionally NUL-separated
// overrides ("key=value"), at most 8.
struct CaseInput {
  std::string text;
  std::vector<std::string> overrides;
};
inline CaseInput splitCaseInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::size_t at = bytes.find('\0');
  CaseInput input{bytes.substr(0, at), {}};
  while (at != std::string::npos && input.overrides.size() < 8) {
    const std::size_t next = bytes.find('\0', at + 1);
    input.overrides.push_back(
        bytes.substr(at + 1, next == std::string::npos ? next : next - at - 1));
    at = next;
  }
  return input;
}

}  // namespace scree::fuzz
