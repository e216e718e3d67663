// SPDX-License-Identifier: Apache-2.0
#include "scree/study/expand.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "scree/core/config.h"
#include "scree/core/error.h"
#include "scree/study/expression.h"
#include "scree/study/sampling.h"

namespace scree::study {
namespace {

// Another stream than the designs' for the uncertain inputs' samples, from the same seed.
constexpr std::uint64_t kUncertainStream = 0x5ca1ab1e0ddba11ULL;

// The name an entry of a case list goes by: its `name:`, else the default the programs give
// it (wallN, fillN: README, case keys).
std::string entryName(const YAML::Node& entry, const std::string& list, std::size_t index) {
  if (entry.IsMap() && entry["name"] && entry["name"].IsScalar())
    return entry["name"].as<std::string>();
  if (list == "walls") return "wall" + std::to_string(index);
  if (list == "fills") return "fill" + std::to_string(index);
  return {};
}

// `key` with every list entry given by name replaced by its index in `tree` (the base case
// with the study's fixed settings); throws std::invalid_argument saying what is missing.
struct ResolvedKey {
  std::string indexed;  // every list entry by its index
  std::string named;    // entries with a name: by it, the others by index
};

ResolvedKey resolveKey(const YAML::Node& tree, const std::string& key) {
  const auto parts = scree::splitDottedKey(key);
  // Handles rebound with reset(): assigning one yaml-cpp node to another writes into the tree.
  YAML::Node cur;
  cur.reset(tree);
  std::string out, named, walked;
  bool exists = true;  // below a key that is not in the case, nothing can be resolved
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::string part = parts[k];
    const YAML::Node& here = cur;  // const: a lookup must not add the key
    if (exists && here.IsSequence()) {
      if (scree::isListIndex(part)) {
        if (scree::listIndex(part) >= here.size())
          throw std::invalid_argument("'" + walked + "' has " + std::to_string(here.size()) +
                                      " entries: no index " + part);
        cur.reset(here[scree::listIndex(part)]);
      } else {
        std::string names;
        std::optional<std::size_t> found;
        for (std::size_t i = 0; i < here.size(); ++i) {
          const std::string n = entryName(here[i], k > 0 ? parts[k - 1] : std::string(), i);
          names += (names.empty() ? "" : ", ") + n;
          if (n == part && !found) found = i;
        }
        if (!found)
          throw std::invalid_argument("'" + walked + "' has no entry named '" + part +
                                      "' (its entries: " + names + ")");
        const YAML::Node entry = here[*found];
        const bool has_name = entry.IsMap() && entry["name"] && entry["name"].IsScalar();
        cur.reset(here[*found]);
        named += (named.empty() ? "" : ".") + (has_name ? part : std::to_string(*found));
        part = std::to_string(*found);
        out += (out.empty() ? "" : ".") + part;
        walked += (walked.empty() ? "" : ".") + parts[k];
        continue;
      }
    } else if (exists && here.IsMap()) {
      if (here[part])
        cur.reset(here[part]);
      else
        exists = false;
    } else if (exists && k > 0 && here.IsDefined() && !here.IsNull()) {
      throw std::invalid_argument("'" + walked + "' is a single value, not a section");
    } else {
      exists = false;
    }
    out += (out.empty() ? "" : ".") + part;
    named += (named.empty() ? "" : ".") + part;
    walked += (walked.empty() ? "" : ".") + parts[k];
  }
  return {out, named};
}

// Sets `key` (indices, as resolved) in `tree` to `value` (YAML text), as sphprep's --set does.
void applyTo(YAML::Node tree, const std::string& key, const std::string& value) {
  const auto parts = scree::splitDottedKey(key);
  YAML::Node cur = tree;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node next = cur.IsSequence() && scree::isListIndex(parts[k])
                          ? cur[scree::listIndex(parts[k])]
                          : cur[parts[k]];
    cur.reset(next);
  }
  YAML::Node v;
  try {
    v = YAML::Load(value);
  } catch (const YAML::Exception&) {
    v = YAML::Node(value);
  }
  if (cur.IsSequence() && scree::isListIndex(parts.back()))
    cur[scree::listIndex(parts.back())] = v;
  else
    cur[parts.back()] = v;
}

std::string runId(int design, int sample, int designs, int samples) {
  auto padded = [](int value, int count, std::size_t least) {
    std::string digits = std::to_string(value);
    const std::size_t width = std::max(least, std::to_string(std::max(count - 1, 0)).size());
    return std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits;
  };
  return "d" + padded(design, designs, 3) + "_s" + padded(sample, samples, 2);
}

}  // namespace

std::string valueText(const Value& v, const Dimension& d) {
  if (!v.number) return v.text;
  if (d == dim::kNone) return formatNumber(*v.number);
  if (d == dim::kAngle) return formatNumber(*v.number) + " deg";
  return formatNumber(*v.number) + " " + exampleUnit(d);
}

Expansion expandStudy(const Study& study, ListNames names) {
  std::ifstream in(study.base_case, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  YAML::Node tree;
  try {
    tree = YAML::Load(buf.str());
  } catch (const YAML::Exception& e) {
    throw InputError(study.file, study.line_of_base, "base",
                     "the base case " + study.base_case + " is not valid YAML: " + e.what() +
                         " (run sphprep on it for the details)");
  }
  if (!tree.IsMap())
    throw InputError(study.file, study.line_of_base, "base",
                     "the base case " + study.base_case + " is not a case file (a map of keys)");

  // A key as sphprep gets it and with list entries by index.
  struct Key {
    std::string sent, resolved;
  };
  auto resolve = [&](const std::string& key, int line, const std::string& where) {
    try {
      const ResolvedKey r = resolveKey(tree, key);
      return Key{names == ListNames::as_index ? r.indexed : r.named, r.indexed};
    } catch (const std::invalid_argument& e) {
      throw InputError(study.file, line, where,
                       "case key '" + key + "': " + e.what() + " in " + study.base_case);
    }
  };

  // The fixed settings, each applied to the tree so that later keys find what it made (a
  // `regions:` list set here is addressed by name below).
  std::vector<Assignment> fixed;
  for (const auto& st : study.sets) {
    const Key k = resolve(st.key, st.line, "set." + st.key);
    fixed.push_back({k.sent, st.value, st.line, st.line == 0 ? "--set" : "set", k.resolved});
    applyTo(tree, k.resolved, st.value);
  }
  std::vector<std::vector<Key>> parameter_keys, uncertain_keys;
  for (const auto& p : study.parameters) {
    parameter_keys.emplace_back();
    for (const auto& k : p.keys)
      parameter_keys.back().push_back(resolve(k, p.line, "parameters." + p.name + ".key"));
  }
  for (const auto& u : study.uncertain) {
    uncertain_keys.emplace_back();
    for (const auto& k : u.keys)
      uncertain_keys.back().push_back(resolve(k, u.line, "uncertain." + u.name + ".key"));
  }
  std::vector<Key> derived_keys;
  for (const auto& d : study.derived)
    derived_keys.push_back(resolve(d.key, d.line, "derived." + d.key));

  Expansion out;
  const std::size_t np = study.parameters.size();
  if (study.sampled_design) {
    const auto points = latinHypercube(study.design_count, static_cast<int>(np), study.seed);
    for (int i = 0; i < study.design_count; ++i) {
      DesignPoint dp{i, {}};
      for (std::size_t j = 0; j < np; ++j) {
        const Parameter& p = study.parameters[j];
        const double u = points[static_cast<std::size_t>(i)][j];
        if (p.continuous()) {
          Value v;
          v.number = *p.low + u * (*p.high - *p.low);
          v.text = valueText(v, p.dimension);
          dp.values.push_back(v);
        } else {
          const auto n = p.values.size();
          dp.values.push_back(
              p.values[std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)))]);
        }
      }
      out.designs.push_back(dp);
    }
  } else {
    // The full grid, the first parameter varying slowest.
    std::size_t total = 1;
    for (const auto& p : study.parameters) total *= p.values.size();
    if (total > 100000)
      throw InputError(study.file, study.parameters.front().line, "parameters",
                       "the grid has " + std::to_string(total) +
                           " designs; sample it instead (design: {sample: N})");
    for (std::size_t i = 0; i < total; ++i) {
      DesignPoint dp{static_cast<int>(i), {}};
      std::size_t rest = i;
      std::vector<Value> values(np);
      for (std::size_t j = np; j-- > 0;) {
        const auto n = study.parameters[j].values.size();
        values[j] = study.parameters[j].values[rest % n];
        rest /= n;
      }
      dp.values = values;
      out.designs.push_back(dp);
    }
  }

  // The uncertain inputs: the same samples for every design (common random numbers, so the
  // designs are compared on the same inputs), a Latin hypercube over their spreads; one
  // sample is the centre of each spread.
  const std::size_t nu = study.uncertain.size();
  std::vector<std::vector<double>> samples(static_cast<std::size_t>(study.samples),
                                           std::vector<double>(nu));
  if (nu > 0) {
    const auto u =
        study.samples == 1
            ? std::vector<std::vector<double>>{std::vector<double>(nu, 0.5)}
            : latinHypercube(study.samples, static_cast<int>(nu), study.seed ^ kUncertainStream);
    for (std::size_t k = 0; k < samples.size(); ++k)
      for (std::size_t j = 0; j < nu; ++j) {
        const Uncertain& x = study.uncertain[j];
        samples[k][j] = x.distribution == "uniform" ? x.a + u[k][j] * (x.b - x.a)
                                                    : x.a + x.b * normalQuantile(u[k][j]);
      }
  }

  for (const auto& design : out.designs) {
    for (int k = 0; k < study.samples; ++k) {
      Run run;
      run.index = static_cast<int>(out.runs.size());
      run.design = design.index;
      run.sample = k;
      run.id = runId(design.index, k, static_cast<int>(out.designs.size()), study.samples);
      run.uncertain = samples[static_cast<std::size_t>(k)];
      run.assignments = fixed;
      std::map<std::string, double> numbers;
      for (std::size_t j = 0; j < np; ++j) {
        const Parameter& p = study.parameters[j];
        const Value& v = design.values[j];
        if (v.number) numbers[p.name] = *v.number;
        for (const auto& key : parameter_keys[j])
          run.assignments.push_back(
              {key.sent, valueText(v, p.dimension), p.line, "parameter " + p.name, key.resolved});
      }
      for (std::size_t j = 0; j < nu; ++j) {
        const Uncertain& x = study.uncertain[j];
        numbers[x.name] = run.uncertain[j];
        Value v;
        v.number = run.uncertain[j];
        for (const auto& key : uncertain_keys[j])
          run.assignments.push_back(
              {key.sent, valueText(v, x.dimension), x.line, "uncertain " + x.name, key.resolved});
      }
      for (std::size_t j = 0; j < study.derived.size(); ++j) {
        const Setting& d = study.derived[j];
        std::string value;
        try {
          value = d.value.find('{') != std::string::npos ? substitute(d.value, numbers)
                                                         : formatNumber(evaluate(d.value, numbers));
        } catch (const std::invalid_argument& e) {
          throw InputError(
              study.file, d.line, "derived." + d.key,
              std::string(e.what()) + " (design " + std::to_string(design.index) + ")");
        }
        run.assignments.push_back(
            {derived_keys[j].sent, value, d.line, "derived", derived_keys[j].resolved});
      }
      out.runs.push_back(std::move(run));
    }
  }
  return out;
}

}  // namespace scree::study
