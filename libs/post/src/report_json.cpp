// SPDX-License-Identifier: Apache-2.0
#include "report_json.h"

#include "scree/core/error.h"
#include "scree/post/report.h"

namespace scree::post {
namespace {

std::string where(ReportKind kind, Place place) {
  return std::string(placeName(place)) + " (" + std::string(nameOf(kind)) + ")";
}

}  // namespace

Place listPlace(MetricId id) {
  switch (id) {
    case MetricId::sections:
      return Place::sections;
    case MetricId::regions:
      return Place::regions;
    case MetricId::obstacles:
      return Place::obstacles;
    case MetricId::inputs:
      return Place::inputs;
    default:
      return Place::report;
  }
}

void setPhysicsChecks(ReportObject& report, const PhysicsCheckResult& c) {
  using M = MetricId;
  std::string found;
  if (c.energyGained()) found = "energy gained";
  if (c.clumped()) found += (found.empty() ? "" : ", ") + std::string("clumping");
  report.set(M::unphysical, found.empty() ? Json(nullptr) : Json(found));
  report.set(M::energy_gain_relative, jsonNumber(c.energy_gain));
  report.set(M::energy_gain_time_s, jsonNumber(c.energy_gain_time));
  report.set(M::energy_gain_tolerance, kEnergyGainTolerance);
  report.set(M::close_sand_pairs, c.close_pairs);
  report.set(M::close_sand_pairs_time_s, jsonNumber(c.close_pairs_time));
}

void setReportHeader(ReportObject& report, ReportKind kind, const std::string& scene_reason,
                     const std::string& case_name, const std::string& case_hash) {
  using M = MetricId;
  report.set(M::schema_version, kReportSchemaVersion);
  report.set(M::generator, "sphpost");
  report.set(M::scene, nameOf(kind));
  report.set(M::scene_reason, scene_reason.empty() ? Json(nullptr) : Json(scene_reason));
  report.set(M::case_name, case_name);
  report.set(M::case_hash, case_hash);
}

void setInputs(ReportObject& report, const RunParameters& p) {
  using M = MetricId;
  constexpr double kDeg = 180 / 3.14159265358979323846;
  const MaterialParameters& m = p.material;
  ReportObject& in = report.child(M::inputs);
  in.set(M::input_material, m.name);
  in.set(M::input_material_model, nameOf(m.model));
  in.set(M::input_density_kg_m3, m.density);
  in.set(M::input_friction_angle_deg, m.friction_angle * kDeg);
  in.set(M::input_cohesion_Pa, m.cohesion);
  in.set(M::input_youngs_modulus_Pa, m.youngs_modulus);
  in.set(M::input_poisson_ratio, m.poisson_ratio);
  in.set(M::input_bulk_modulus_Pa, jsonNumber(p.bulk_modulus));
  in.set(M::input_shear_modulus_Pa, jsonNumber(p.shear_modulus));
  in.set(M::input_stiffness_model, nameOf(p.stiffness_model));
  in.set(M::input_sound_speed_m_s, jsonNumber(m.density > 0 ? p.soundSpeed() : NAN));
  in.set(M::input_particle_spacing_m, p.particle_spacing);
  in.set(M::input_kernel, nameOf(p.kernel));
  in.set(M::input_smoothing_ratio, p.smoothing_ratio);
  in.set(M::input_wall_model, nameOf(p.boundary_model));
  in.set(M::input_wall_friction_angle_deg,
         (p.wall_friction_angle >= 0 ? p.wall_friction_angle : m.friction_angle) * kDeg);
  in.set(M::input_viscosity_alpha, p.viscosity_alpha);
  in.set(M::input_viscosity_beta, p.viscosity_beta);
  in.set(M::input_density_model, nameOf(p.density_model));
  in.set(M::input_integrator, nameOf(p.integrator));
  in.set(M::input_cfl, p.cfl);
  in.set(M::input_list_skin, p.list_skin);
  in.set(M::input_end_time_s, p.end_time);
  in.set(M::input_output_interval_s, p.output_interval);
  in.set(M::input_load_interval_s,
         p.load_interval >= 0 ? p.load_interval : p.output_interval / 100);
}

bool isObjectKey(MetricId id) { return id == MetricId::inputs; }

void ReportObject::set(MetricId id, Json value) {
  const Metric& m = metric(id);
  if (!m.of(kind_) || m.place != place_)
    throw Error("report.json: key '" + std::string(m.key) + "' is not declared for " +
                where(kind_, place_) + " in metric_table.h");
  values_[id] = std::move(value);
}

void ReportObject::setPerName(MetricId id, std::vector<std::pair<std::string, Json>> values) {
  set(id, nullptr);
  per_name_[id] = std::move(values);
}

ReportObject& ReportObject::add(MetricId list) {
  set(list, nullptr);
  auto& items = lists_[list];
  items.emplace_back(kind_, listPlace(list));
  return items.back();
}

ReportObject& ReportObject::child(MetricId id) {
  set(id, nullptr);
  auto& items = lists_[id];
  if (items.empty()) items.emplace_back(kind_, listPlace(id));
  return items.front();
}

Json ReportObject::json() const {
  Json j = Json::object();
  for (const Metric& m : metrics()) {
    if (!m.of(kind_) || m.place != place_) continue;
    const auto value = values_.find(m.id);
    const bool list = listPlace(m.id) != Place::report && !isObjectKey(m.id);  // may be empty
    if (value == values_.end() && !list)
      throw Error("report.json: key '" + std::string(m.key) + "', declared for " +
                  where(kind_, place_) + ", was not written");
    if (const auto names = per_name_.find(m.id); names != per_name_.end()) {
      for (const auto& [name, v] : names->second) j[m.keyFor(name)] = v;
    } else if (isObjectKey(m.id)) {
      const auto found = lists_.find(m.id);
      if (found == lists_.end())
        throw Error("report.json: object '" + std::string(m.key) + "', declared for " +
                    where(kind_, place_) + ", was not written");
      j[key(m.id)] = found->second.front().json();
    } else if (list) {
      Json items = Json::array();
      if (const auto found = lists_.find(m.id); found != lists_.end())
        for (const ReportObject& item : found->second) items.push_back(item.json());
      j[key(m.id)] = items;
    } else {
      j[key(m.id)] = value->second;
    }
  }
  return j;
}

}  // namespace scree::post
