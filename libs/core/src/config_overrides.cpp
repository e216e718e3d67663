// SPDX-License-Identifier: Apache-2.0
// sphprep's --set: a dotted key walked through the case's tree (list entries by index or by
// name:), and the key helpers the study expansion shares (config.h).
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "config_context.h"
#include "scree/core/config.h"
#include "scree/core/error.h"

namespace scree {
namespace {

// The entry of a list that part names: an index ("walls.2") or the entry whose `name:` is
// part ("walls.stakes"), so that an override does not depend on the order of the list.
// `listed` is the list's dotted path, for the messages.
std::size_t listEntry(const YAML::Node& list, const std::string& part, const std::string& listed,
                      const std::string& file, const std::string& key) {
  if (isListIndex(part)) {
    const auto idx = listIndex(part);
    if (idx >= list.size())
      throw InputError(file, 0, key,
                       "--set index " + part + " is past the end of the list '" + listed + "' of " +
                           std::to_string(list.size()) + " entries (the first is 0)");
    return idx;
  }
  std::string names;
  std::optional<std::size_t> found;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    if (!entry.IsMap()) continue;
    const YAML::Node name_node = entry["name"];
    if (!name_node.IsDefined() || !name_node.IsScalar()) continue;
    const auto name = name_node.as<std::string>();
    names += (names.empty() ? "" : ", ") + name;
    if (name != part) continue;
    if (found)
      throw InputError(file, 0, key,
                       "--set: entries " + std::to_string(*found) + " and " + std::to_string(i) +
                           " of the list '" + listed + "' are both named '" + part +
                           "'; give them different names or address one by its index, e.g. " +
                           listed + "." + std::to_string(i));
    found = i;
  }
  if (!found)
    throw InputError(file, 0, key,
                     "--set: no entry of the list '" + listed + "' is named '" + part + "' (" +
                         (names.empty() ? std::string("its entries have no name:")
                                        : "its entries are named " + names) +
                         "); address an entry by its name: or by its index, e.g. " + listed + ".0");
  return *found;
}

}  // namespace

void applyOverride(YAML::Node root, const std::string& assignment, ConfigContext& ctx) {
  const std::string& file = ctx.file;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(file, 0, assignment,
                     "--set expects KEY=VALUE with a dotted key, e.g. --set material.phi=32deg");
  const std::string dotted = assignment.substr(0, eq);
  auto parts = splitDottedKey(dotted);
  for (const auto& part : parts)
    if (part.empty())
      throw InputError(file, 0, dotted,
                       "--set key has an empty part; write sections and keys joined by single "
                       "dots, e.g. --set material.phi=32deg");
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(file, 0, dotted, "--set value is not valid YAML: " + std::string(e.what()));
  }
  const auto insideAValue = [&](const std::string& walked) {
    return InputError(file, 0, dotted,
                      "--set cannot go inside '" + walked +
                          "': it is a single value, not a section; set '" + walked +
                          "' itself or check the key");
  };
  // Walk with copies of handles: yaml-cpp nodes are references into the same tree. A list's
  // entry named by its name: is replaced by its index in parts, so that the override is
  // recorded under the path the readers see (walls.2.file for walls.stakes.file).
  YAML::Node cur = root;
  std::string walked;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (cur.IsDefined() && !cur.IsNull() && !cur.IsMap() && !cur.IsSequence())
      throw insideAValue(walked);
    const bool last = k + 1 == parts.size();
    if (cur.IsSequence()) {
      const auto idx = listEntry(cur, parts[k], walked, file, dotted);
      parts[k] = std::to_string(idx);
      if (last) {
        cur[idx] = value;
      } else {
        YAML::Node next = cur[idx];
        cur.reset(next);
      }
    } else if (last) {
      cur[parts[k]] = value;
    } else {
      YAML::Node next = cur[parts[k]];
      cur.reset(next);
    }
    walked += (walked.empty() ? "" : ".") + parts[k];
  }
  ctx.overrides[walked] = assignment;
}

std::vector<std::string> splitDottedKey(std::string_view key) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : key) {
    if (c == '.') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

bool isListIndex(const std::string& part) {
  return !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
}

std::size_t listIndex(const std::string& part) {
  std::size_t idx = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), idx);
  if (ec == std::errc::result_out_of_range) return std::numeric_limits<std::size_t>::max();
  if (ec != std::errc() || end != part.data() + part.size())
    throw std::invalid_argument("not a list index: '" + part + "'");
  return idx;
}

}  // namespace scree
