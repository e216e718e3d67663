// SPDX-License-Identifier: Apache-2.0
#pragma once
// A case file: YAML read once, overridden from the command line (--set a.b=value), then read
// through typed accessors that check units and ranges and remember which keys were used, so
// that an unknown key is an error naming file, line and key (as pbrt-v4 ReportUnused).
#include <array>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scree/core/models.h"
#include "scree/core/units.h"

namespace YAML {
class Node;
}

namespace scree {

struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // lo itself excluded
  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Bounds nonNegative() { return {0.0}; }
  static Bounds closed(double lo, double hi) { return {lo, hi, false}; }
};

class ConfigContext;

class ConfigNode {
 public:
  ConfigNode(std::shared_ptr<ConfigContext> ctx, std::shared_ptr<YAML::Node> node,
             std::string path);
  ~ConfigNode();
  ConfigNode(const ConfigNode&);
  ConfigNode& operator=(const ConfigNode&);

  bool has(std::string_view key) const;
  ConfigNode child(std::string_view key) const;  // required map
  std::optional<ConfigNode> optionalChild(std::string_view key) const;
  std::vector<ConfigNode> list(std::string_view key) const;  // required sequence of maps
  std::vector<std::string> keys() const;                     // keys of this map

  // A quantity with a unit, converted to SI; required, or with a default in SI.
  double quantity(std::string_view key, const Dimension& d, Bounds b = {}) const;
  double quantity(std::string_view key, const Dimension& d, double si_default, Bounds b) const;
  std::optional<double> optionalQuantity(std::string_view key, const Dimension& d,
                                         Bounds b = {}) const;
  // Three components with one unit: "0 0 -9.81 m/s^2" or [0, 0, -9.81 m/s^2].
  std::array<double, 3> vector3(std::string_view key, const Dimension& d) const;
  std::array<double, 3> vector3(std::string_view key, const Dimension& d,
                                std::array<double, 3> si_default) const;
  double number(std::string_view key, Bounds b = {}) const;
  double number(std::string_view key, double fallback, Bounds b) const;
  long integer(std::string_view key, long fallback, Bounds b) const;
  bool boolean(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;
  std::string string(std::string_view key, std::string fallback) const;
  // One of the names of a model axis (models.h), as its enum; an unknown name is an error
  // listing the valid ones.
  template <class E>
  E choice(std::string_view key) const {
    const std::string name = string(key);
    if (const auto value = modelNamed<E>(name)) return *value;
    fail(key, unknownModelMessage<E>(name));
  }
  template <class E>
  E choice(std::string_view key, E fallback) const {
    if (!has(key)) {
      get(key);  // marks it read
      return fallback;
    }
    return choice<E>(key);
  }

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  int line(std::string_view key = {}) const;  // 1-based, 0 where unknown (command line)
  const std::string& path() const { return path_; }
  const std::string& file() const;

 private:
  std::shared_ptr<YAML::Node> get(std::string_view key) const;  // null if absent; marks used
  std::string keyPath(std::string_view key) const;
  std::shared_ptr<ConfigContext> ctx_;
  std::shared_ptr<YAML::Node> node_;
  std::string path_;
};

// A whole case file with its overrides applied.
class CaseFile {
 public:
  // Reads and parses; an empty or malformed file is an InputError with the line.
  // Each override is "dotted.key=value" (value parsed as YAML).
  static CaseFile load(const std::string& path, const std::vector<std::string>& overrides = {});
  static CaseFile fromString(const std::string& text, const std::string& name,
                             const std::vector<std::string>& overrides = {});

  ConfigNode root() const;
  // Every key the file or the overrides set must have been read by now; throws otherwise.
  void requireAllUsed() const;
  const std::string& path() const;
  const std::string& text() const;  // the file's text followed by its overrides
  std::string hash() const;         // FNV-1a of text(), as 16 hex digits

 private:
  std::shared_ptr<ConfigContext> ctx_;
  std::shared_ptr<YAML::Node> root_;
};

// A --set key's parts ("walls.stakes.file" -> walls, stakes, file), and whether a part is a
// list index ("2") rather than an entry's name or a map key.
std::vector<std::string> splitDottedKey(std::string_view key);
bool isListIndex(const std::string& part);
// The index a list-index part names; one too large for std::size_t reads as the largest
// (past the end of any list, so the caller's range message applies, not an overflow).
std::size_t listIndex(const std::string& part);

}  // namespace scree
