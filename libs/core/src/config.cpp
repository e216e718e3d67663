// SPDX-License-Identifier: Apache-2.0
#include "scree/core/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "config_context.h"
#include "scree/core/error.h"

namespace scree {

namespace {

std::string formatSi(double v, const Dimension& d) {
  std::ostringstream s;
  if (d == dim::kAngle)
    s << v * 180.0 / 3.14159265358979323846 << " deg";
  else {
    s << v;
    if (!(d == dim::kNone)) s << ' ' << exampleUnit(d);
  }
  return s.str();
}

void checkBounds(const ConfigNode& n, std::string_view key, double v, const Dimension& d,
                 const Bounds& b) {
  const bool low = b.lo_open ? !(v > b.lo) : !(v >= b.lo);
  if (low || !(v <= b.hi)) {
    std::string range;
    if (std::isfinite(b.lo) && std::isfinite(b.hi))
      range = "between " + formatSi(b.lo, d) + " and " + formatSi(b.hi, d);
    else if (std::isfinite(b.lo))
      range = std::string(b.lo_open ? "greater than " : "at least ") + formatSi(b.lo, d);
    else
      range = "at most " + formatSi(b.hi, d);
    n.fail(key, "value " + formatSi(v, d) + " is out of range: it must be " + range);
  }
}

// Every map key must be a plain word: a list or map as a key (YAML's '? ...' form) is an
// error here, before anything reads the keys as text.
void checkKeys(const YAML::Node& node, const std::string& file) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar())
        throw InputError(file, it->first.Mark().line + 1, "",
                         "a key must be a plain name (e.g. 'rho:'), not a list or map");
      checkKeys(it->second, file);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) checkKeys(node[i], file);
  }
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// Whether typed looks like a misspelling of meant: one edit for names of up to 3 letters,
// two otherwise (a swap of two letters is two: "cohesoin"). The one test behind both hints:
// a missing key that the file has misspelt, and an unknown key that is a known one misspelt.
bool looksMisspelt(const std::string& typed, const std::string& meant) {
  return typed != meant && editDistance(typed, meant) <= (meant.size() > 3 ? 2u : 1u);
}

// For a missing key: a key of the same map that looks like a misspelling of it.
std::string similarKeyHint(const YAML::Node& map, std::string_view key) {
  if (!map.IsMap()) return {};
  const std::string want(key);
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string have = it->first.as<std::string>();
    if (looksMisspelt(have, want))
      return "; this section has '" + have + "' (line " +
             std::to_string(it->first.Mark().line + 1) + "): is it misspelt '" + want + "'?";
  }
  return {};
}

// yaml-cpp's parser messages name the symptom; add where to look.
std::string yamlHint(const std::string& msg) {
  return "malformed YAML: " + msg +
         " (check the indentation on this line and the one before: nested keys are indented "
         "by spaces, never tabs, under their section, and each entry is 'key: value')";
}

void collectKeys(const YAML::Node& node, const std::string& path,
                 std::vector<std::pair<std::string, int>>& out) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      const std::string p = path.empty() ? key : path + "." + key;
      out.emplace_back(p, it->first.Mark().line + 1);
      collectKeys(it->second, p, out);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      collectKeys(node[i], path + "." + std::to_string(i), out);
  }
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<ConfigContext> ctx, std::shared_ptr<YAML::Node> node,
                       std::string path)
    : ctx_(std::move(ctx)), node_(std::move(node)), path_(std::move(path)) {}
ConfigNode::~ConfigNode() = default;
ConfigNode::ConfigNode(const ConfigNode&) = default;
ConfigNode& ConfigNode::operator=(const ConfigNode&) = default;

const std::string& ConfigNode::file() const { return ctx_->file; }

std::string ConfigNode::keyPath(std::string_view key) const {
  if (key.empty()) return path_;
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

int ConfigNode::line(std::string_view key) const {
  if (!key.empty() && node_->IsMap()) {
    for (auto it = node_->begin(); it != node_->end(); ++it)
      if (it->first.as<std::string>() == key) return it->first.Mark().line + 1;
  }
  const int l = node_->Mark().line;
  return l >= 0 ? l + 1 : 0;
}

void ConfigNode::fail(std::string_view key, const std::string& message) const {
  const std::string path = keyPath(key);
  // A value from --set has no line in the file: name the assignment instead.
  if (ctx_->overrideFor(path)) throw InputError(ctx_->origin(path), 0, path, message);
  const int l = line(key);
  throw InputError(ctx_->file + (l == 0 && !key.empty() && has(key) ? " (--set)" : ""), l, path,
                   message);
}

bool ConfigNode::has(std::string_view key) const {
  return node_->IsMap() && (*node_)[std::string(key)].IsDefined() &&
         !(*node_)[std::string(key)].IsNull();
}

std::shared_ptr<YAML::Node> ConfigNode::get(std::string_view key) const {
  if (!node_->IsMap()) {
    if (node_->IsNull() || !node_->IsDefined()) return nullptr;
    fail({}, "expected a map of keys here");
  }
  YAML::Node n = (*node_)[std::string(key)];
  ctx_->used.insert(keyPath(key));
  if (!n.IsDefined() || n.IsNull()) return nullptr;
  return std::make_shared<YAML::Node>(n);
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  if (node_->IsMap())
    for (auto it = node_->begin(); it != node_->end(); ++it)
      out.push_back(it->first.as<std::string>());
  return out;
}

ConfigNode ConfigNode::child(std::string_view key) const {
  auto n = get(key);
  if (!n) fail(key, "required section is missing" + similarKeyHint(*node_, key));
  if (!n->IsMap()) fail(key, "expected a map of keys");
  return ConfigNode(ctx_, n, keyPath(key));
}

std::optional<ConfigNode> ConfigNode::optionalChild(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<ConfigNode> ConfigNode::list(std::string_view key) const {
  auto n = get(key);
  if (!n) fail(key, "required list is missing" + similarKeyHint(*node_, key));
  if (!n->IsSequence()) fail(key, "expected a list (lines starting with '- ')");
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < n->size(); ++i) {
    auto item = std::make_shared<YAML::Node>((*n)[i]);
    ConfigNode c(ctx_, item, keyPath(key) + "." + std::to_string(i));
    if (!item->IsMap()) c.fail({}, "each list entry must be a map of keys");
    out.push_back(c);
  }
  return out;
}

std::optional<double> ConfigNode::optionalQuantity(std::string_view key, const Dimension& d,
                                                   Bounds b) const {
  auto n = get(key);
  if (!n) return std::nullopt;
  if (!n->IsScalar()) fail(key, "expected a value with a unit, e.g. '1 " + exampleUnit(d) + "'");
  const std::string text = n->as<std::string>();
  std::string reason;
  auto q = parseQuantity(text, &reason);
  if (!q) fail(key, reason);
  const bool bare_is_si = ctx_->bare_numbers_are_si || ctx_->overrideFor(keyPath(key));
  if (q->dimension == dim::kNone && bare_is_si && !(d == dim::kNone)) {
    // `units: SI` (or a value from --set) lets a bare number stand for SI, and for degrees
    // where an angle is meant.
    if (d == dim::kAngle) q->in_si *= 3.14159265358979323846 / 180.0;
    q->dimension = d;
  }
  if (!(q->dimension == d)) {
    if (q->dimension == dim::kNone)
      fail(key, "'" + text + "' needs a unit of " + d.str() + ", e.g. '" + text + " " +
                    exampleUnit(d) + "'");
    fail(key, "'" + text + "' has unit of " + q->dimension.str() + " but " + d.str() +
                  " is expected (e.g. " + exampleUnit(d) + ")");
  }
  checkBounds(*this, key, q->in_si, d, b);
  return q->in_si;
}

double ConfigNode::quantity(std::string_view key, const Dimension& d, Bounds b) const {
  auto v = optionalQuantity(key, d, b);
  if (!v)
    fail(key, "required value is missing (e.g. '" + std::string(key) + ": 1 " + exampleUnit(d) +
                  "')" + similarKeyHint(*node_, key));
  return *v;
}

double ConfigNode::quantity(std::string_view key, const Dimension& d, double si_default,
                            Bounds b) const {
  auto v = optionalQuantity(key, d, b);
  return v ? *v : si_default;
}

std::array<double, 3> ConfigNode::vector3(std::string_view key, const Dimension& d,
                                          std::array<double, 3> si_default) const {
  if (!has(key)) {
    get(key);
    return si_default;
  }
  return vector3(key, d);
}

std::array<double, 3> ConfigNode::vector3(std::string_view key, const Dimension& d) const {
  auto n = get(key);
  if (!n)
    fail(key, "required vector is missing (e.g. '0 0 -9.81 " + exampleUnit(d) + "')" +
                  similarKeyHint(*node_, key));
  std::vector<std::string> parts;
  if (n->IsSequence()) {
    for (std::size_t i = 0; i < n->size(); ++i) {
      // A nested list or map (or an empty entry) is not a component: as<std::string> would
      // throw yaml-cpp's own exception past every caller.
      if (!(*n)[i].IsScalar())
        fail(key, "component " + std::to_string(i) +
                      " is not a number; write three components, e.g. '0 0 -9.81 m/s^2'");
      parts.push_back((*n)[i].as<std::string>());
    }
  } else if (n->IsScalar()) {
    std::istringstream s(n->as<std::string>());
    std::string w;
    std::vector<std::string> words;
    while (s >> w) words.push_back(w);
    // "x y z unit": numbers then one unit for all
    std::string unit;
    if (words.size() == 4) {
      unit = words[3];
      words.pop_back();
    }
    for (auto& word : words) parts.push_back(word + (unit.empty() ? "" : " " + unit));
  }
  if (parts.size() != 3) fail(key, "expected three components, e.g. '0 0 -9.81 m/s^2'");
  // A unit written only on the last component applies to all three.
  std::string reason;
  auto last = parseQuantity(parts[2], &reason);
  if (!last) fail(key, reason);
  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c) {
    auto q = parseQuantity(parts[static_cast<std::size_t>(c)], &reason);
    if (!q) fail(key, reason);
    if (q->dimension == dim::kNone && last->dimension == dim::kNone &&
        (ctx_->bare_numbers_are_si || ctx_->overrideFor(keyPath(key)))) {
      q->dimension = d;
      if (d == dim::kAngle) q->in_si *= 3.14159265358979323846 / 180.0;
    }
    if (q->dimension == dim::kNone && !(last->dimension == dim::kNone)) {
      auto unit_only = parts[2].substr(parts[2].find_first_not_of("+-0123456789.eE"));
      q = parseQuantity(parts[static_cast<std::size_t>(c)] + " " + unit_only, &reason);
      if (!q) fail(key, reason);
    }
    if (!(q->dimension == d))
      fail(key, "component " + std::to_string(c) + " has unit of " + q->dimension.str() + " but " +
                    d.str() + " is expected (e.g. " + exampleUnit(d) + ")");
    out[static_cast<std::size_t>(c)] = q->in_si;
  }
  return out;
}

double ConfigNode::number(std::string_view key, Bounds b) const {
  auto n = get(key);
  if (!n) fail(key, "required number is missing" + similarKeyHint(*node_, key));
  double v = 0;
  try {
    v = n->as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a plain number, got '" + n->as<std::string>("?") + "'");
  }
  if (!std::isfinite(v)) fail(key, "expected a finite number");
  checkBounds(*this, key, v, dim::kNone, b);
  return v;
}

double ConfigNode::number(std::string_view key, double fallback, Bounds b) const {
  if (!has(key)) {
    get(key);
    return fallback;
  }
  return number(key, b);
}

long ConfigNode::integer(std::string_view key, long fallback, Bounds b) const {
  auto n = get(key);
  if (!n) return fallback;
  long v = 0;
  try {
    v = n->as<long>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a whole number, got '" + n->as<std::string>("?") + "'");
  }
  checkBounds(*this, key, static_cast<double>(v), dim::kNone, b);
  return v;
}

bool ConfigNode::boolean(std::string_view key, bool fallback) const {
  auto n = get(key);
  if (!n) return fallback;
  try {
    return n->as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false");
  }
}

std::string ConfigNode::string(std::string_view key) const {
  auto n = get(key);
  if (!n) fail(key, "required value is missing" + similarKeyHint(*node_, key));
  if (!n->IsScalar()) fail(key, "expected a single value");
  return n->as<std::string>();
}

std::string ConfigNode::string(std::string_view key, std::string fallback) const {
  auto n = get(key);
  if (!n) return fallback;
  if (!n->IsScalar()) fail(key, "expected a single value");
  return n->as<std::string>();
}

CaseFile CaseFile::load(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "",
                     "is a folder, not a case file; pass the case's YAML file, e.g. " +
                         (std::filesystem::path(path) / "case.yaml").string());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the case file (does it exist?)");
  std::stringstream buf;
  buf << in.rdbuf();
  return fromString(buf.str(), path, overrides);
}

CaseFile CaseFile::fromString(const std::string& text, const std::string& name,
                              const std::vector<std::string>& overrides) {
  CaseFile c;
  c.ctx_ = std::make_shared<ConfigContext>();
  c.ctx_->file = name;
  c.ctx_->text = text;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(name, e.mark.line + 1, "", yamlHint(e.msg));
  } catch (const YAML::Exception& e) {
    throw InputError(name, 0, "", std::string("malformed YAML: ") + e.what());
  }
  if (!root.IsDefined() || root.IsNull())
    throw InputError(name, 0, "", "the case file is empty; see cases/*/case.yaml for examples");
  if (!root.IsMap())
    throw InputError(name, root.Mark().line + 1, "",
                     "a case file is a map of sections (material:, time:, ...)");
  for (const auto& o : overrides) {
    applyOverride(root, o, *c.ctx_);
    c.ctx_->text += "\n# --set " + o;
  }
  checkKeys(root, name);
  c.root_ = std::make_shared<YAML::Node>(root);
  // Every case states its units: `units: SI` (bare numbers are SI, angles in degrees) or
  // `units: explicit` (every quantity carries its unit).
  c.ctx_->bare_numbers_are_si = c.root().choice<CaseUnits>("units") == CaseUnits::si;
  return c;
}

ConfigNode CaseFile::root() const { return ConfigNode(ctx_, root_, ""); }
const std::string& CaseFile::path() const { return ctx_->file; }
const std::string& CaseFile::text() const { return ctx_->text; }

std::string CaseFile::hash() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(ctx_->text)));
  return buf;
}

void CaseFile::requireAllUsed() const {
  // Top-level sections that sphprep does not read but sphpost does (README, "sphpost"): they
  // stay in the case text stored in the scene and are checked when sphpost reads them.
  static const char* const kReservedForPost[] = {"post", "regions"};
  std::vector<std::pair<std::string, int>> all;
  collectKeys(*root_, "", all);
  for (const auto& [path, line] : all) {
    if (ctx_->used.count(path)) continue;
    const std::string top = path.substr(0, path.find('.'));
    if (std::find(std::begin(kReservedForPost), std::end(kReservedForPost), top) !=
        std::end(kReservedForPost))
      continue;
    // An optional key is not missing when misspelt, so only this check sees the typo: look
    // for a key the program read (or looked for) in the same section.
    const auto dot = path.rfind('.');
    const std::string section = dot == std::string::npos ? "" : path.substr(0, dot + 1);
    const std::string name = path.substr(section.size());
    std::string hint;
    for (const auto& known : ctx_->used)
      if (known.size() > section.size() && known.compare(0, section.size(), section) == 0 &&
          known.find('.', section.size()) == std::string::npos &&
          looksMisspelt(name, known.substr(section.size()))) {
        hint = "is it misspelt '" + known.substr(section.size()) + "'? ";
        break;
      }
    throw InputError(ctx_->origin(path), ctx_->overrideFor(path) ? 0 : line, path,
                     "unknown key (misspelt, or not used by this kind of entry); " + hint +
                         "remove it or check the case file reference in README.md");
  }
}

}  // namespace scree
