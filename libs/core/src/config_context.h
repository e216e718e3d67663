// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the readers of one case file share (ConfigNode, CaseFile), and the --set overrides
// applied to its tree (config_overrides.cpp). Private to libs/core.
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>

namespace scree {

class ConfigContext {
 public:
  std::string file;
  std::string text;
  std::set<std::string> used;        // dotted paths read by the program
  bool bare_numbers_are_si = false;  // the case declared `units: SI`
  // Dotted paths set by --set, each with its assignment as typed ("material.rho=-1").
  std::map<std::string, std::string> overrides;

  // The --set assignment that set this path or a section above it; null if none.
  const std::string* overrideFor(const std::string& path) const {
    for (const auto& [key, assignment] : overrides)
      if (path == key || (path.size() > key.size() && path.compare(0, key.size(), key) == 0 &&
                          path[key.size()] == '.'))
        return &assignment;
    return nullptr;
  }
  // "case.yaml" or "case.yaml (--set material.rho=-1)" for a value from the command line.
  std::string origin(const std::string& path) const {
    const std::string* o = overrideFor(path);
    return o ? file + " (--set " + *o + ")" : file;
  }
};

// Applies one --set KEY=VALUE to the case's tree and records it in ctx.overrides under the
// path the readers see (a list entry named by its name: becomes its index).
void applyOverride(YAML::Node root, const std::string& assignment, ConfigContext& ctx);

}  // namespace scree
