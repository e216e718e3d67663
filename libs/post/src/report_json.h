// SPDX-License-Identifier: Apache-2.0
#pragma once
// report.json built from the metric table: values are set by MetricId, and the text is written
// in the table's order with every key the table declares for the kind, so a key can neither
// be written without being declared nor declared and left out (an Error names it).
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "scree/core/run_parameters.h"
#include "scree/post/metric_registry.h"
#include "scree/post/physics_checks.h"

namespace scree::post {

using Json = nlohmann::ordered_json;

// A number, or null where it could not be computed (NaN, no reference).
inline Json jsonNumber(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// One object: report.json itself, or an element of one of its lists.
class ReportObject {
 public:
  ReportObject(ReportKind kind, Place place) : kind_(kind), place_(place) {}
  // Throws Error when `id` is not of this object's kind and place.
  void set(MetricId id, Json value);
  // The key of `id` for each name ("{region}_mass_kg" -> "area1_mass_kg").
  void setPerName(MetricId id, std::vector<std::pair<std::string, Json>> values);
  // A new element of the list `id` (sections, regions, obstacles); the reference holds until
  // the next add() to the same list.
  ReportObject& add(MetricId list);
  // The nested object `id` (inputs), made on the first call.
  ReportObject& child(MetricId id);
  // In table order; throws Error naming the first declared key left unset.
  Json json() const;

 private:
  ReportKind kind_;
  Place place_;
  std::map<MetricId, Json> values_;
  std::map<MetricId, std::vector<std::pair<std::string, Json>>> per_name_;
  std::map<MetricId, std::vector<ReportObject>> lists_;
};

// The place of the elements of a list key (sections, regions, obstacles) or of a nested
// object's keys (inputs); Place::report for any other key.
Place listPlace(MetricId id);
// report.json's inputs: the run's settings from its parameters (material, stiffness, kernel,
// walls, viscosity, time).
void setInputs(ReportObject& report, const RunParameters& params);
// The keys every report opens with: schema, generator, its kind, why that kind, the case.
void setReportHeader(ReportObject& report, ReportKind kind, const std::string& scene_reason,
                     const std::string& case_name, const std::string& case_hash);

// The physics checks' keys (physics_checks.h): unphysical, the energy gain and close pairs.
void setPhysicsChecks(ReportObject& report, const PhysicsCheckResult& checks);

// True for the keys that hold one nested object (inputs) rather than a list.
bool isObjectKey(MetricId id);

}  // namespace scree::post
