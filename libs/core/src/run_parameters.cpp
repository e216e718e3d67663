// SPDX-License-Identifier: Apache-2.0
#include "scree/core/run_parameters.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scree/core/config.h"
#include "scree/core/error.h"

namespace scree {

double RunParameters::kernelSupportRadius() const {
  return kernelSupportOverH(kernel) * smoothingLength();
}

double RunParameters::soundSpeed() const {
  return std::sqrt((bulk_modulus + 4.0 * shear_modulus / 3.0) / material.density);
}

double RunParameters::bulkWaveSpeed() const { return std::sqrt(bulk_modulus / material.density); }

RunParameters parseRunParameters(const ConfigNode& root) {
  RunParameters p;
  p.case_name = root.string("name");
  p.particle_spacing = root.quantity("dp", dim::kLength, Bounds::positive());

  const ConfigNode m = root.child("material");
  auto& mat = p.material;
  mat.name = m.string("name", "sand");
  mat.density = m.quantity("rho", dim::kDensity, Bounds::positive());
  mat.youngs_modulus = m.quantity("E", dim::kPressure, Bounds::positive());
  mat.poisson_ratio = m.number("nu", Bounds{-1.0, 0.5, true});
  if (mat.poisson_ratio >= 0.5) m.fail("nu", "must be below 0.5");
  mat.friction_angle = m.quantity("phi", dim::kAngle, Bounds{0.0, 1.5533430342749532});  // 89 deg
  mat.cohesion = m.quantity("cohesion", dim::kPressure, 0.0, Bounds::nonNegative());
  mat.dilatancy_angle = m.quantity("dilatancy", dim::kAngle, 0.0, Bounds::closed(0.0, 0.0));
  mat.model = m.choice("model", mat.model);

  if (root.has("pressure"))
    root.fail("pressure",
              "the pressure: section is now stiffness: (model mach, elastic or lithostatic, with "
              "speed, mach and factor as before); mach now lowers E, so that K and G keep the "
              "material's Poisson ratio: rename the section");
  if (auto st = root.optionalChild("stiffness")) {
    p.stiffness_model = st->choice("model", p.stiffness_model);
    // Each read under every model, so that --set stiffness.model=... works on any case.
    p.stiffness_speed = st->quantity("speed", dim::kSpeed, 0.0, Bounds::nonNegative());
    p.stiffness_mach = st->number("mach", p.stiffness_mach, Bounds::closed(0.01, 1.0));
    p.stiffness_factor = st->number("factor", p.stiffness_factor, Bounds::positive());
  }
  if (auto k = root.optionalChild("kernel")) {
    p.kernel = k->choice("name", p.kernel);
    p.smoothing_ratio = k->number("h_over_dp", p.smoothing_ratio, Bounds::closed(0.8, 3.0));
  }
  if (auto v = root.optionalChild("viscosity")) {
    p.viscosity_alpha = v->number("alpha", p.viscosity_alpha, Bounds::closed(0, 10));
    p.viscosity_beta = v->number("beta", p.viscosity_beta, Bounds::closed(0, 10));
  }
  if (auto b = root.optionalChild("boundary")) {
    p.boundary_model = b->choice("model", p.boundary_model);
    p.wall_friction_angle = b->quantity("friction_angle", dim::kAngle, mat.friction_angle,
                                        Bounds::closed(0.0, 1.5533430342749532));
  }
  if (p.wall_friction_angle < 0) p.wall_friction_angle = mat.friction_angle;
  if (auto d = root.optionalChild("density")) {
    p.density_model = d->choice("model", p.density_model);
    p.density_min_ratio = d->number("min_ratio", p.density_min_ratio, Bounds::closed(0.5, 1.0));
    p.density_lift_on_tension = d->boolean("lift_on_tension", p.density_lift_on_tension);
    p.density_diffusion = d->number("diffusion", p.density_diffusion, Bounds::closed(0.0, 1.0));
  }
  if (auto st = root.optionalChild("stress")) {
    p.stress_diffusion = st->number("diffusion", p.stress_diffusion, Bounds::closed(0.0, 1.0));
    p.gradient_correction = st->boolean("gradient_correction", p.gradient_correction);
  }
  if (auto a = root.optionalChild("artificial_stress")) {
    p.artificial_stress_epsilon =
        a->number("epsilon", p.artificial_stress_epsilon, Bounds::closed(0.0, 1.0));
    p.artificial_stress_exponent =
        a->number("exponent", p.artificial_stress_exponent, Bounds::closed(1.0, 10.0));
  }
  const ConfigNode t = root.child("time");
  p.integrator = t.choice("integrator", p.integrator);
  p.cfl = t.number("cfl", p.cfl, Bounds{0.0, 1.0, true});
  p.force_cfl = t.number("force_cfl", p.force_cfl, Bounds{0.0, 1.0, true});
  p.list_skin = t.number("list_skin", p.list_skin, Bounds::closed(0.05, 1.0));
  p.start_time = t.quantity("start", dim::kTime, 0.0, Bounds::nonNegative());
  p.end_time = t.quantity("end", dim::kTime, Bounds::positive());
  if (!(p.end_time > p.start_time)) {
    std::ostringstream msg;
    msg << "the end time " << p.end_time << " s must come after the start time " << p.start_time
        << " s: raise time.end or lower time.start";
    t.fail("end", msg.str());
  }
  p.output_interval = t.quantity("output_interval", dim::kTime, Bounds::positive());
  p.load_interval =
      t.quantity("load_interval", dim::kTime, p.output_interval / 100, Bounds::nonNegative());
  p.stop_at_rest = t.boolean("stop_at_rest", p.stop_at_rest);
  p.rest_hold = t.quantity("rest_hold", dim::kTime, p.rest_hold, Bounds::nonNegative());
  p.sleep_speed = t.quantity("sleep_speed", dim::kSpeed, p.sleep_speed, Bounds::nonNegative());
  p.sleep_hold = t.quantity("sleep_hold", dim::kTime, p.sleep_hold, Bounds::nonNegative());
  p.gravity = root.vector3("gravity", dim::kAcceleration, p.gravity);
  const bool no_gravity = !(
      p.gravity[0] * p.gravity[0] + p.gravity[1] * p.gravity[1] + p.gravity[2] * p.gravity[2] > 0);
  if (p.stiffness_model == StiffnessModel::mach && no_gravity && !(p.stiffness_speed > 0)) {
    root.fail("stiffness",
              "model 'mach' takes the flow's top speed as the free-fall speed over the scene's "
              "drop, and gravity is zero: give 'stiffness.speed' (e.g. 3 m/s) or set "
              "'stiffness: {model: elastic}'");
  }
  if (p.stiffness_model == StiffnessModel::lithostatic && no_gravity) {
    root.fail("gravity",
              "is zero, but stiffness model 'lithostatic' takes K from rho0 |g| H_max; give "
              "gravity, or set 'stiffness: {model: elastic}' (K = E / (3 (1 - 2 nu)))");
  }

  if (auto g = root.optionalChild("guards")) {
    p.density_band = g->number("density_band", p.density_band, Bounds{0.0, 10.0, true});
    p.min_time_step = g->quantity("min_time_step", dim::kTime, p.min_time_step, Bounds::positive());
    p.rest_speed = g->quantity("rest_speed", dim::kSpeed, p.rest_speed, Bounds::positive());
    p.guard_action = g->choice("action", p.guard_action);
  }
  return p;
}

void resolveStiffness(RunParameters& p) {
  const MaterialParameters& m = p.material;
  const double nu = m.poisson_ratio;
  const double g = std::sqrt(p.gravity[0] * p.gravity[0] + p.gravity[1] * p.gravity[1] +
                             p.gravity[2] * p.gravity[2]);
  double E = m.youngs_modulus;
  switch (p.stiffness_model) {
    case StiffnessModel::mach: {
      // The P-wave modulus M = K + 4G/3 = E (1 - nu) / ((1 + nu)(1 - 2 nu)) = rho0 c^2.
      const double speed =
          p.stiffness_speed > 0 ? p.stiffness_speed : std::sqrt(2 * g * p.drop_height);
      if (!(speed > 0))
        throw Error(
            "stiffness model 'mach' needs the flow's top speed: give stiffness.speed "
            "(no gravity or no drop height to take the free-fall speed from)");
      const double c = speed / p.stiffness_mach;
      const double reduced = m.density * c * c * (1 + nu) * (1 - 2 * nu) / (1 - nu);
      E = std::min(E, reduced);
      break;
    }
    case StiffnessModel::elastic:
      break;
    case StiffnessModel::lithostatic:
      if (!(p.max_height > 0) || !(g > 0))
        throw Error("stiffness model 'lithostatic' needs gravity and a fill of positive height");
      p.bulk_modulus = p.stiffness_factor * m.density * g * p.max_height;
      p.shear_modulus = m.shearModulus();
      return;
  }
  p.bulk_modulus = E / (3.0 * (1.0 - 2.0 * nu));
  p.shear_modulus = E / (2.0 * (1.0 + nu));
}

double RunParameters::impliedPoissonRatio() const {
  return (3 * bulk_modulus - 2 * shear_modulus) / (2 * (3 * bulk_modulus + shear_modulus));
}

namespace {
using nlohmann::json;

// A model name of a scene's run parameters, as its enum; an unknown one (a scene written by
// another build) is a format error naming the key.
template <class E>
E modelFromJson(const json& j, const char* key, const std::string& file) {
  const std::string name = j.at(key).get<std::string>();
  if (const auto value = modelNamed<E>(name)) return *value;
  throw FormatError(file,
                    std::string("run parameters: ") + key + ": " + unknownModelMessage<E>(name));
}
template <class E>
E modelFromJson(const json& j, const char* key, E fallback, const std::string& file) {
  return j.contains(key) ? modelFromJson<E>(j, key, file) : fallback;
}
}  // namespace

std::string toJson(const RunParameters& p) {
  const auto& m = p.material;
  json j = {
      {"case_name", p.case_name},
      {"case_hash", p.case_hash},
      {"case_text", p.case_text},
      {"particle_spacing", p.particle_spacing},
      {"kernel", nameOf(p.kernel)},
      {"smoothing_ratio", p.smoothing_ratio},
      {"material",
       {{"name", m.name},
        {"density", m.density},
        {"youngs_modulus", m.youngs_modulus},
        {"poisson_ratio", m.poisson_ratio},
        {"friction_angle", m.friction_angle},
        {"cohesion", m.cohesion},
        {"dilatancy_angle", m.dilatancy_angle},
        {"model", nameOf(m.model)}}},
      {"stiffness_model", nameOf(p.stiffness_model)},
      {"stiffness_factor", p.stiffness_factor},
      {"stiffness_speed", p.stiffness_speed},
      {"stiffness_mach", p.stiffness_mach},
      {"max_height", p.max_height},
      {"drop_height", p.drop_height},
      {"bulk_modulus", p.bulk_modulus},
      {"shear_modulus", p.shear_modulus},
      {"viscosity_alpha", p.viscosity_alpha},
      {"viscosity_beta", p.viscosity_beta},
      {"viscosity_epsilon", p.viscosity_epsilon},
      {"boundary_model", nameOf(p.boundary_model)},
      {"wall_friction_angle", p.wall_friction_angle},
      {"density_model", nameOf(p.density_model)},
      {"density_min_ratio", p.density_min_ratio},
      {"density_lift_on_tension", p.density_lift_on_tension},
      {"density_diffusion", p.density_diffusion},
      {"stress_diffusion", p.stress_diffusion},
      {"gradient_correction", p.gradient_correction},
      {"artificial_stress_epsilon", p.artificial_stress_epsilon},
      {"artificial_stress_exponent", p.artificial_stress_exponent},
      {"integrator", nameOf(p.integrator)},
      {"cfl", p.cfl},
      {"force_cfl", p.force_cfl},
      {"list_skin", p.list_skin},
      {"start_time", p.start_time},
      {"end_time", p.end_time},
      {"output_interval", p.output_interval},
      {"load_interval", p.load_interval},
      {"gravity", p.gravity},
      {"domain_min", p.domain_min},
      {"domain_max", p.domain_max},
      {"domain_outflow", nameOf(p.domain_outflow)},
      {"density_band", p.density_band},
      {"min_time_step", p.min_time_step},
      {"rest_speed", p.rest_speed},
      {"stop_at_rest", p.stop_at_rest},
      {"rest_hold", p.rest_hold},
      {"guard_action", nameOf(p.guard_action)},
      {"wall_names", p.wall_names},
      {"wall_friction_angles", p.wall_friction_angles},
  };
  if (p.sleep_speed > 0) {  // only where on: a run without it stores what it always did
    j["sleep_speed"] = p.sleep_speed;
    j["sleep_hold"] = p.sleep_hold;
  }
  if (!p.symmetry_planes.empty()) {
    json planes = json::array();
    for (const auto& s : p.symmetry_planes)
      planes.push_back({{"axis", s.axis}, {"position", s.position}, {"side", s.side}});
    j["symmetry_planes"] = planes;
  }
  return j.dump(1);
}

RunParameters runParametersFromJson(const std::string& text, const std::string& file) {
  RunParameters p;
  try {
    const json j = json::parse(text);
    const auto& m = j.at("material");
    p.case_name = j.at("case_name");
    p.case_hash = j.at("case_hash");
    p.case_text = j.at("case_text");
    p.particle_spacing = j.at("particle_spacing");
    p.kernel = modelFromJson<KernelKind>(j, "kernel", file);
    p.smoothing_ratio = j.at("smoothing_ratio");
    p.material.name = m.at("name");
    p.material.density = m.at("density");
    p.material.youngs_modulus = m.at("youngs_modulus");
    p.material.poisson_ratio = m.at("poisson_ratio");
    p.material.friction_angle = m.at("friction_angle");
    p.material.cohesion = m.at("cohesion");
    p.material.dilatancy_angle = m.at("dilatancy_angle");
    p.material.model = modelFromJson<YieldModel>(m, "model", file);
    if (j.contains("stiffness_model")) {
      p.stiffness_model = modelFromJson<StiffnessModel>(j, "stiffness_model", file);
      p.stiffness_factor = j.at("stiffness_factor");
      p.stiffness_speed = j.at("stiffness_speed");
      p.stiffness_mach = j.at("stiffness_mach");
      p.drop_height = j.at("drop_height");
    } else {
      // A scene of the pressure: section (lithostatic, elastic or mach: K alone): its K as
      // resolved then, and G from E, as it ran.
      p.stiffness_model = modelNamed<StiffnessModel>(j.at("pressure_model").get<std::string>())
                              .value_or(StiffnessModel::lithostatic);
      p.stiffness_factor = j.value("pressure_factor", 50.0);
    }
    p.max_height = j.at("max_height");
    p.bulk_modulus = j.at("bulk_modulus");
    p.shear_modulus = j.value("shear_modulus", p.material.shearModulus());
    p.viscosity_alpha = j.at("viscosity_alpha");
    p.viscosity_beta = j.at("viscosity_beta");
    p.viscosity_epsilon = j.at("viscosity_epsilon");
    p.boundary_model = modelFromJson<WallModel>(j, "boundary_model", file);
    p.wall_friction_angle = j.value("wall_friction_angle", p.material.friction_angle);
    p.density_model =
        modelFromJson<DensityModel>(j, "density_model", DensityModel::continuity, file);
    p.density_min_ratio = j.value("density_min_ratio", 0.0);
    p.density_lift_on_tension = j.value("density_lift_on_tension", true);
    p.density_diffusion = j.value("density_diffusion", 0.0);
    p.stress_diffusion = j.value("stress_diffusion", 0.0);
    p.gradient_correction = j.value("gradient_correction", false);
    p.artificial_stress_epsilon = j.value("artificial_stress_epsilon", 0.0);
    p.artificial_stress_exponent = j.value("artificial_stress_exponent", 0.0);
    p.integrator = modelFromJson<Integrator>(j, "integrator", file);
    p.list_skin = j.value("list_skin", kNeighbourListSkin);
    p.cfl = j.at("cfl");
    p.force_cfl = j.at("force_cfl");
    p.start_time = j.at("start_time");
    p.end_time = j.at("end_time");
    p.output_interval = j.at("output_interval");
    p.load_interval = j.value("load_interval", p.output_interval / 100);
    p.gravity = j.at("gravity");
    p.domain_min = j.at("domain_min");
    p.domain_max = j.at("domain_max");
    p.domain_outflow = modelFromJson<Outflow>(j, "domain_outflow", Outflow::guard, file);
    p.density_band = j.at("density_band");
    p.min_time_step = j.at("min_time_step");
    p.rest_speed = j.at("rest_speed");
    p.stop_at_rest = j.value("stop_at_rest", false);
    p.rest_hold = j.value("rest_hold", 0.1);
    p.sleep_speed = j.value("sleep_speed", 0.0);
    p.sleep_hold = j.value("sleep_hold", 0.1);
    // Scenes written before these keys existed: the defaults.
    p.guard_action = modelFromJson<GuardAction>(j, "guard_action", GuardAction::stop, file);
    p.wall_names = j.at("wall_names").get<std::vector<std::string>>();
    p.wall_friction_angles = j.value("wall_friction_angles", std::vector<double>{});
    if (!p.wall_friction_angles.empty() && p.wall_friction_angles.size() != p.wall_names.size())
      throw FormatError(file, "run parameters: wall_friction_angles has " +
                                  std::to_string(p.wall_friction_angles.size()) + " entries for " +
                                  std::to_string(p.wall_names.size()) + " walls");
    if (j.contains("symmetry_planes"))
      for (const auto& s : j.at("symmetry_planes")) {
        SymmetryPlane plane{s.at("axis").get<int>(), s.at("position").get<double>(),
                            s.at("side").get<int>()};
        if (plane.axis < 0 || plane.axis > 2 || (plane.side != 1 && plane.side != -1))
          throw FormatError(file, "run parameters: a symmetry plane has axis " +
                                      std::to_string(plane.axis) + " and side " +
                                      std::to_string(plane.side) + " (axis 0-2, side +1 or -1)");
        p.symmetry_planes.push_back(plane);
      }
  } catch (const json::exception& e) {
    throw FormatError(file, std::string("run parameters are unreadable: ") + e.what());
  }
  return p;
}

}  // namespace scree
