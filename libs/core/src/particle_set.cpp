// SPDX-License-Identifier: Apache-2.0
#include "scree/core/particle_set.h"

#include <algorithm>

#include "scree/core/error.h"

namespace scree {

void ParticleSet::addField(const FieldSpec& spec) {
  if (hasField(spec.name)) throw Error("particle field '" + spec.name + "' declared twice");
  if (spec.components < 1) throw Error("particle field '" + spec.name + "' has no components");
  specs_.push_back(spec);
  const auto n = static_cast<std::size_t>(spec.components);
  if (spec.type == FieldType::Float64) {
    f64_.emplace_back(n, std::vector<double>(size_, 0.0));
    i32_.emplace_back();
  } else {
    i32_.emplace_back(n, std::vector<std::int32_t>(size_, 0));
    f64_.emplace_back();
  }
}

bool ParticleSet::hasField(std::string_view name) const {
  for (const auto& s : specs_)
    if (s.name == name) return true;
  return false;
}

std::size_t ParticleSet::indexOf(std::string_view name) const {
  for (std::size_t k = 0; k < specs_.size(); ++k)
    if (specs_[k].name == name) return k;
  throw Error("no particle field named '" + std::string(name) + "'");
}

const FieldSpec& ParticleSet::spec(std::string_view name) const { return specs_[indexOf(name)]; }

void ParticleSet::resize(std::size_t n) {
  for (auto& f : f64_)
    for (auto& c : f) c.resize(n, 0.0);
  for (auto& f : i32_)
    for (auto& c : f) c.resize(n, 0);
  size_ = n;
}

void ParticleSet::shrinkToFit() {
  for (auto& f : f64_)
    for (auto& c : f) c.shrink_to_fit();
  for (auto& f : i32_)
    for (auto& c : f) c.shrink_to_fit();
}

namespace {
template <class Storage>
auto& componentOf(Storage& storage, const FieldSpec& spec, int component, bool type_ok) {
  if (!type_ok) throw Error("particle field '" + spec.name + "' accessed with the wrong type");
  if (component < 0 || component >= spec.components)
    throw Error("particle field '" + spec.name + "' has no component " + std::to_string(component));
  return storage[static_cast<std::size_t>(component)];
}
}  // namespace

std::span<double> ParticleSet::f64(std::string_view name, int component) {
  const auto k = indexOf(name);
  return componentOf(f64_[k], specs_[k], component, specs_[k].type == FieldType::Float64);
}
std::span<const double> ParticleSet::f64(std::string_view name, int component) const {
  const auto k = indexOf(name);
  return componentOf(f64_[k], specs_[k], component, specs_[k].type == FieldType::Float64);
}
std::span<std::int32_t> ParticleSet::i32(std::string_view name, int component) {
  const auto k = indexOf(name);
  return componentOf(i32_[k], specs_[k], component, specs_[k].type == FieldType::Int32);
}
std::span<const std::int32_t> ParticleSet::i32(std::string_view name, int component) const {
  const auto k = indexOf(name);
  return componentOf(i32_[k], specs_[k], component, specs_[k].type == FieldType::Int32);
}

// Over the span [first, last) that moves (the solver's sand, behind its walls, which stay):
// new[j] = old[order[j]] gathered into one column of scratch and copied back, column by
// column; order is checked to be a permutation first, with a bit per particle of the span.
void ParticleSet::permute(std::span<const std::uint32_t> order) {
  const std::size_t n = size_;
  if (order.size() != n) throw Error("permutation size does not match the particle count");
  // [first, last): the particles that move; outside it order is the identity.
  std::size_t first = 0, last = n;
  while (first < n && order[first] == first) ++first;
  while (last > first && order[last - 1] == last - 1) --last;
  if (first == last) return;
  const std::size_t span = last - first;
  moved_.assign((span + 63) / 64, 0);
  for (std::size_t i = first; i < last; ++i) {
    const std::uint32_t k = order[i];
    if (k < first || k >= last) throw Error("particle reordering is not a permutation");
    std::uint64_t& word = moved_[(k - first) / 64];
    const std::uint64_t bit = std::uint64_t{1} << ((k - first) % 64);
    if (word & bit) throw Error("particle reordering is not a permutation");
    word |= bit;
  }
  const auto apply = [&](auto& column, auto& scratch) {
    scratch.resize(span);
    for (std::size_t i = first; i < last; ++i) scratch[i - first] = column[order[i]];
    std::copy(scratch.begin(), scratch.end(), column.begin() + static_cast<std::ptrdiff_t>(first));
  };
  std::vector<double> scratch_d;
  std::vector<std::int32_t> scratch_i;
  for (auto& f : f64_)
    for (auto& c : f) apply(c, scratch_d);
  for (auto& f : i32_)
    for (auto& c : f) apply(c, scratch_i);
}

void ParticleSet::keep(std::span<const std::uint32_t> kept) {
  if (kept.size() > size_) throw Error("more particles kept than the set holds");
  for (const std::uint32_t k : kept)
    if (k >= size_) throw Error("kept particle index out of range");
  const std::size_t n = kept.size();
  const bool ascending = std::adjacent_find(kept.begin(), kept.end(),
                                            [](auto a, auto b) { return a >= b; }) == kept.end();
  if (ascending) {  // in place, from the first particle that goes
    std::size_t first = 0;
    while (first < n && kept[first] == first) ++first;
    keepFirstAnd(first, kept.subspan(first));
    return;
  }
  std::vector<double> tmp_d(n);
  std::vector<std::int32_t> tmp_i(n);
  for (auto& f : f64_)
    for (auto& c : f) {
      tmp_d.resize(n);  // after a swap it holds the old column, of the old size
      for (std::size_t i = 0; i < n; ++i) tmp_d[i] = c[kept[i]];
      c.swap(tmp_d);
    }
  for (auto& f : i32_)
    for (auto& c : f) {
      tmp_i.resize(n);
      for (std::size_t i = 0; i < n; ++i) tmp_i[i] = c[kept[i]];
      c.swap(tmp_i);
    }
  size_ = n;
}

void ParticleSet::keepFirstAnd(std::size_t first, std::span<const std::uint32_t> kept_after) {
  if (first > size_) throw Error("more particles kept than the set holds");
  std::uint32_t previous = 0;
  for (std::size_t i = 0; i < kept_after.size(); ++i) {
    const std::uint32_t k = kept_after[i];
    if (k < first || k >= size_ || (i > 0 && k <= previous))
      throw Error("kept particles after the first must be ascending and in range");
    previous = k;
  }
  const std::size_t n = first + kept_after.size();
  // kept_after[i] >= first + i: a forward copy reads nothing it wrote.
  const auto compact = [&](auto& c) {
    for (std::size_t i = 0; i < kept_after.size(); ++i) c[first + i] = c[kept_after[i]];
    c.resize(n);
  };
  for (auto& f : f64_)
    for (auto& c : f) compact(c);
  for (auto& f : i32_)
    for (auto& c : f) compact(c);
  size_ = n;
}

void ParticleSet::append(const ParticleSet& other) {
  const std::size_t old = size_;
  resize(old + other.size());
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    if (!other.hasField(specs_[k].name)) continue;
    for (int c = 0; c < specs_[k].components; ++c) {
      if (specs_[k].type == FieldType::Float64) {
        auto src = other.f64(specs_[k].name, c);
        std::copy(src.begin(), src.end(), f64_[k][static_cast<std::size_t>(c)].begin() + old);
      } else {
        auto src = other.i32(specs_[k].name, c);
        std::copy(src.begin(), src.end(), i32_[k][static_cast<std::size_t>(c)].begin() + old);
      }
    }
  }
}

void addStandardFields(ParticleSet& set) {
  using T = FieldType;
  const FieldSpec standard[] = {
      {std::string(field::kPosition), T::Float64, 3, "m", true, true},
      {std::string(field::kVelocity), T::Float64, 3, "m/s", true, true},
      {std::string(field::kDensity), T::Float64, 1, "kg/m^3", true, true},
      {std::string(field::kMass), T::Float64, 1, "kg", true, true},
      {std::string(field::kDeviatoricStress), T::Float64, 6, "Pa", true, true},
      {std::string(field::kPressure), T::Float64, 1, "Pa", true, false},
      {std::string(field::kKind), T::Int32, 1, "", true, true},
      {std::string(field::kWallId), T::Int32, 1, "", true, true},
      {std::string(field::kNormal), T::Float64, 3, "", false, true},
      {std::string(field::kId), T::Int32, 1, "", true, true},
  };
  for (const auto& s : standard)
    if (!set.hasField(s.name)) set.addField(s);
}

}  // namespace scree
