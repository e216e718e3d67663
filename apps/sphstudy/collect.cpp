// SPDX-License-Identifier: Apache-2.0
#include "collect.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "scree/core/error.h"
#include "scree/io/atomic_file.h"
#include "scree/study/expression.h"
#include "scree/study/summary.h"

namespace sphstudy {
namespace {

using nlohmann::json;
using scree::study::formatNumber;

// A column of the table: where its value comes from in a run's report.json or meshes.json.
struct Metric {
  std::string name;
  std::string definition;
  bool boolean = false;
  int objective = 0;  // +1 maximised, -1 minimised on the Pareto chart, 0 not an objective
};

// The report's top-level metrics, in the table's order (only those some run has).
const Metric kTopLevel[] = {
    {"efficiency_percent", "(A1 + A2) / sand released x 100 at the last frame (sphpost)", false,
     +1},
    {"runout_m", "the 99.5 % mass front at the last frame (sphpost)"},
    {"stop_time_s",
     "time from which the 99th-percentile sand speed stays below the rest speed (sphpost)"},
    {"deposit_max_height_m", "highest cell of the deposit-height map (sphpost)"},
    {"deposit_height_m", "top of the sand near the axis (sphpost, column collapse)"},
    {"runout_relative_error", "runout against Lube et al. (2004)'s law (sphpost, column collapse)"},
    {"deposit_height_relative_error",
     "deposit height against Lube et al. (2004)'s law (sphpost, column collapse)"},
    {"total_sand_mass_kg", "sand released, the first frame's (sphpost)"},
    {"sand_mass_removed_kg", "sand that left the domain box (sphpost)"},
    {"at_rest", "below the rest speed for sphpost's rest hold up to the last frame (sphpost)",
     true},
    {"final_at_rest", "the fastest sand grain at the last frame is below the rest speed", true},
    {"unphysical", "what sphpost's physics checks found: energy gained, clumping (sphpost)"},
    {"energy_gain_relative",
     "the largest rise of the sand's kinetic plus gravitational energy, of m |g| H (sphpost)"},
    {"close_sand_pairs", "the most sand pairs closer than dp/2 in one frame (sphpost)"},
};
// Per obstacle (sphpost's obstacles[]), as NAME.key.
const Metric kPerObstacle[] = {
    {"peak_force_N", "largest force on the obstacle over all frames (sphpost)"},
    {"peak_pressure_Pa", "largest pressure on the obstacle's particles over all frames"},
    {"force_downslope_N", "downslope force at the snapshot frame (sphpost)"},
    {"vacuum_area_m2", "particle-free area in the obstacle's lee at the snapshot frame"},
    {"vacuum_length_m", "length of that vacuum along the flow"},
};

std::optional<json> readJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return std::nullopt;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csvValue(const json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number()) return formatNumber(v.get<double>());
  if (v.is_string()) return csvField(v.get<std::string>());
  return csvField(v.dump());
}

std::string unitSuffix(const scree::Dimension& d) {
  if (d == scree::dim::kNone) return "";
  const std::string u = scree::exampleUnit(d);
  std::string s = "_";
  for (char c : u) s += (c == '/' || c == ' ' || c == '^') ? '_' : c;
  return s;
}

json valueJson(const scree::study::Value& v) { return v.number ? json(*v.number) : json(v.text); }

std::string relativeToStudy(const Context& ctx, const std::string& path) {
  return fs::absolute(path)
      .lexically_normal()
      .lexically_relative(ctx.study_file.parent_path())
      .string();
}

}  // namespace

CollectSummary collectStudy(const Context& ctx, bool charts) {
  CollectSummary sum;
  const auto& runs = ctx.expansion.runs;
  std::vector<RunStatus> status;
  std::vector<std::optional<json>> reports, meshes, preps;
  for (const auto& run : runs) {
    preps.push_back(readJson(ctx.runDir(run) / "prep.json"));
    status.push_back(readStatus(ctx.runDir(run)));
    reports.push_back(status.back().state == "complete"
                          ? readJson(ctx.runDir(run) / "report" / "report.json")
                          : std::nullopt);
    meshes.push_back(readJson(ctx.runDir(run) / "meshes" / "meshes.json"));
  }

  // The columns: the report's metrics some run has, its regions and obstacles in the order
  // they first appear, then the aggregates over the obstacles and the structure's volume.
  std::vector<Metric> metrics;
  auto add = [&](const Metric& m) {
    if (std::none_of(metrics.begin(), metrics.end(),
                     [&](const Metric& x) { return x.name == m.name; }))
      metrics.push_back(m);
  };
  std::vector<std::string> regions, obstacles;
  for (const auto& r : reports) {
    if (!r) continue;
    if (r->contains("regions"))
      for (const auto& g : (*r)["regions"])
        if (std::find(regions.begin(), regions.end(), g.value("name", "")) == regions.end())
          regions.push_back(g.value("name", ""));
    if (r->contains("obstacles"))
      for (const auto& o : (*r)["obstacles"])
        if (std::find(obstacles.begin(), obstacles.end(), o.value("name", "")) == obstacles.end())
          obstacles.push_back(o.value("name", ""));
  }
  for (const auto& m : kTopLevel) {
    const bool some = std::any_of(reports.begin(), reports.end(),
                                  [&](const auto& r) { return r && r->contains(m.name); });
    if (!some) continue;
    add(m);
    if (m.name == "efficiency_percent")
      for (const auto& g : regions)
        add({g + "_mass_kg", "sand mass at rest in region " + g + " at the last frame (sphpost)"});
  }
  for (const auto& o : obstacles)
    for (const auto& m : kPerObstacle) add({o + "." + m.name, o + ": " + m.definition});
  if (!obstacles.empty()) {
    add({"peak_force_N", "the largest peak_force_N of the obstacles", false, -1});
    add({"peak_pressure_Pa", "the largest peak_pressure_Pa of the obstacles"});
  }
  const bool any_volume = std::any_of(
      meshes.begin(), meshes.end(), [](const auto& m) { return m && !(*m)["obstacles"].empty(); });
  if (any_volume) {
    add({"structure_volume_m3",
         "sum of the obstacles' enclosed mesh volumes (sphstudy, RUN/meshes/meshes.json)", false,
         -1});
    for (const auto& m : meshes)
      if (m)
        for (const auto& part : (*m)["parts"])
          if (part.value("obstacle", false))
            add({part.value("name", "") + ".volume_m3",
                 "enclosed volume of the mesh of " + part.value("name", "")});
  }

  auto valueOf = [&](std::size_t i, const Metric& m) -> json {
    const auto& r = reports[i];
    if (m.name == "structure_volume_m3")
      return meshes[i] && r ? (*meshes[i])["structure_volume_m3"] : json(nullptr);
    const auto dot = m.name.find('.');
    if (dot != std::string::npos && m.name.substr(dot) == ".volume_m3") {
      if (!meshes[i] || !r) return nullptr;
      for (const auto& part : (*meshes[i])["parts"])
        if (part.value("name", "") == m.name.substr(0, dot)) return part["volume_m3"];
      return nullptr;
    }
    if (!r) return nullptr;
    if (m.name == "peak_force_N" || m.name == "peak_pressure_Pa") {
      std::optional<double> top;
      for (const auto& o : (*r)["obstacles"])
        if (o.contains(m.name) && o[m.name].is_number())
          top = std::max(top.value_or(o[m.name].get<double>()), o[m.name].get<double>());
      return top ? json(*top) : json(nullptr);
    }
    if (dot != std::string::npos) {
      for (const auto& o : (*r)["obstacles"])
        if (o.value("name", "") == m.name.substr(0, dot))
          return o.value(m.name.substr(dot + 1), json(nullptr));
      return nullptr;
    }
    return r->value(m.name, json(nullptr));
  };

  // The runs: one row each.
  json runs_json = json::array();
  std::string table = "run,design,sample,state,stage,exit_code,guard";
  for (const auto& p : ctx.study.parameters)
    table += "," + csvField(p.name + unitSuffix(p.dimension));
  for (const auto& u : ctx.study.uncertain)
    table += "," + csvField(u.name + unitSuffix(u.dimension));
  for (const auto& m : metrics) table += "," + csvField(m.name);
  // What sphprep said of the run's scene (RUN/prep.json): whether every piece of its meshes
  // stayed a body of its own at the run's dp, and how many warnings it gave.
  table += ",geometry_resolved,prep_warnings\n";
  auto resolvedOf = [&](std::size_t i) -> json {
    return preps[i] ? preps[i]->value("geometry_resolved", json(nullptr)) : json(nullptr);
  };
  std::vector<std::vector<json>> values(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& run = runs[i];
    const RunStatus& s = status[i];
    const std::string state = s.state == "complete" || s.state == "failed" ? s.state : "not run";
    if (state == "complete")
      ++sum.complete;
    else if (state == "failed")
      ++sum.failed;
    else
      ++sum.pending;
    const bool failed = state == "failed";
    json row;
    row["run"] = run.id;
    row["design"] = run.design;
    row["sample"] = run.sample;
    row["state"] = state;
    row["stage"] = failed ? json(s.stage) : json(nullptr);
    row["exit_code"] = failed ? json(s.signal ? -s.signal : s.exit_code) : json(nullptr);
    row["guard"] = failed && !s.guard.empty() ? json(s.guard) : json(nullptr);
    table += run.id + "," + std::to_string(run.design) + "," + std::to_string(run.sample) + "," +
             state + "," + csvValue(row["stage"]) + "," + csvValue(row["exit_code"]) + "," +
             csvValue(row["guard"]);
    const auto& design = ctx.expansion.designs[static_cast<std::size_t>(run.design)];
    json params = json::object(), unc = json::object(), ms = json::object();
    for (std::size_t j = 0; j < ctx.study.parameters.size(); ++j) {
      params[ctx.study.parameters[j].name] = valueJson(design.values[j]);
      table += "," + csvValue(params[ctx.study.parameters[j].name]);
    }
    for (std::size_t j = 0; j < ctx.study.uncertain.size(); ++j) {
      unc[ctx.study.uncertain[j].name] = run.uncertain[j];
      table += "," + formatNumber(run.uncertain[j]);
    }
    for (const auto& m : metrics) {
      const json v = valueOf(i, m);
      values[i].push_back(v);
      ms[m.name] = v;
      table += "," + csvValue(v);
    }
    const json warnings = preps[i] ? preps[i]->value("warnings", json::array()) : json(nullptr);
    row["geometry_resolved"] = resolvedOf(i);
    row["prep_warnings"] = warnings;
    table += "," + csvValue(row["geometry_resolved"]) + "," +
             (warnings.is_array() ? std::to_string(warnings.size()) : std::string()) + "\n";
    row["parameters"] = params;
    row["uncertain"] = unc;
    row["metrics"] = ms;
    runs_json.push_back(row);
  }

  // The designs: median and band of each numeric metric over their complete runs.
  const std::size_t nd = ctx.expansion.designs.size();
  std::vector<std::vector<std::optional<scree::study::Band>>> bands(
      metrics.size(), std::vector<std::optional<scree::study::Band>>(nd));
  std::vector<int> complete_runs(nd, 0), all_runs(nd, 0);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    ++all_runs[static_cast<std::size_t>(runs[i].design)];
    if (status[i].state == "complete" && reports[i])
      ++complete_runs[static_cast<std::size_t>(runs[i].design)];
  }
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    if (metrics[k].boolean) continue;
    for (std::size_t d = 0; d < nd; ++d) {
      std::vector<double> xs;
      for (std::size_t i = 0; i < runs.size(); ++i)
        if (static_cast<std::size_t>(runs[i].design) == d && values[i][k].is_number())
          xs.push_back(values[i][k].get<double>());
      bands[k][d] = scree::study::bandOf(xs);
    }
  }
  // A design whose scene lost a piece of its geometry at the study's dp (sphprep: pieces of a
  // mesh joined by their particles) is not the design it names: it stays in the tables,
  // marked, and out of the Pareto front and the comparison of bands.
  std::vector<json> design_resolved(nd, json(nullptr));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const json r = resolvedOf(i);
    if (!r.is_boolean()) continue;
    json& d = design_resolved[static_cast<std::size_t>(runs[i].design)];
    d = d.is_null() ? r : json(d.get<bool>() && r.get<bool>());
  }
  auto unresolved = [&](std::size_t d) {
    return design_resolved[d].is_boolean() && !design_resolved[d].get<bool>();
  };
  // Pareto front on the medians of the objectives the table has.
  std::vector<std::size_t> objective_columns;
  std::vector<int> sense;
  for (std::size_t k = 0; k < metrics.size(); ++k)
    if (metrics[k].objective != 0 && std::any_of(bands[k].begin(), bands[k].end(),
                                                 [](const auto& b) { return b.has_value(); })) {
      objective_columns.push_back(k);
      sense.push_back(metrics[k].objective);
    }
  std::vector<std::size_t> front;
  if (objective_columns.size() >= 2) {
    std::vector<std::vector<std::optional<double>>> points(nd);
    for (std::size_t d = 0; d < nd; ++d)
      for (std::size_t k : objective_columns)
        points[d].push_back(bands[k][d] && !unresolved(d)
                                ? std::optional<double>(bands[k][d]->median)
                                : std::nullopt);
    front = scree::study::paretoFront(points, sense);
  }

  json designs_json = json::array();
  std::string designs = "design";
  for (const auto& p : ctx.study.parameters)
    designs += "," + csvField(p.name + unitSuffix(p.dimension));
  designs += ",runs,complete,geometry_resolved,pareto";
  for (std::size_t k = 0; k < metrics.size(); ++k)
    if (!metrics[k].boolean)
      designs += "," + csvField(metrics[k].name + "_median") + "," +
                 csvField(metrics[k].name + "_low") + "," + csvField(metrics[k].name + "_high");
  designs += "\n";
  for (std::size_t d = 0; d < nd; ++d) {
    const auto& design = ctx.expansion.designs[d];
    const bool on_front = std::find(front.begin(), front.end(), d) != front.end();
    json row, params = json::object(), ms = json::object();
    row["design"] = design.index;
    designs += std::to_string(design.index);
    for (std::size_t j = 0; j < ctx.study.parameters.size(); ++j) {
      params[ctx.study.parameters[j].name] = valueJson(design.values[j]);
      designs += "," + csvValue(params[ctx.study.parameters[j].name]);
    }
    json ids = json::array();
    for (const auto& run : runs)
      if (static_cast<std::size_t>(run.design) == d) ids.push_back(run.id);
    row["parameters"] = params;
    row["runs"] = ids;
    row["complete"] = complete_runs[d];
    row["pareto"] = on_front;
    row["geometry_resolved"] = design_resolved[d];
    json warned = json::array();  // the distinct warnings of its runs' sphprep
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (static_cast<std::size_t>(runs[i].design) == d && preps[i])
        for (const auto& w : preps[i]->value("warnings", json::array()))
          if (std::find(warned.begin(), warned.end(), w) == warned.end()) warned.push_back(w);
    row["prep_warnings"] = warned;
    designs += "," + std::to_string(all_runs[d]) + "," + std::to_string(complete_runs[d]) + "," +
               csvValue(design_resolved[d]) + "," + (on_front ? "true" : "false");
    for (std::size_t k = 0; k < metrics.size(); ++k) {
      if (metrics[k].boolean) continue;
      const auto& b = bands[k][d];
      ms[metrics[k].name] =
          b ? json{{"median", b->median}, {"low", b->low}, {"high", b->high}, {"count", b->count}}
            : json(nullptr);
      designs += b ? "," + formatNumber(b->median) + "," + formatNumber(b->low) + "," +
                         formatNumber(b->high)
                   : std::string(",,,");
    }
    row["metrics"] = ms;
    designs_json.push_back(row);
    designs += "\n";
  }

  // Designs whose bands do not overlap, of the designs with every sample complete; with one
  // sample per design there is no band to compare.
  json separated = json::object();
  if (ctx.study.samples >= 2) {
    for (std::size_t k = 0; k < metrics.size(); ++k) {
      if (metrics[k].boolean) continue;
      std::vector<std::optional<scree::study::Band>> full(nd);
      for (std::size_t d = 0; d < nd; ++d)
        if (complete_runs[d] == all_runs[d] && !unresolved(d)) full[d] = bands[k][d];
      json pairs = json::array();
      for (const auto& s : scree::study::separatedPairs(full))
        pairs.push_back({{"higher", s.higher}, {"lower", s.lower}});
      if (!pairs.empty()) separated[metrics[k].name] = pairs;
    }
  }

  json doc;
  doc["schema_version"] = 1;
  doc["generator"] = "sphstudy";
  doc["study"] = ctx.study.name;
  doc["base_case"] = relativeToStudy(ctx, ctx.study.base_case);
  doc["post_file"] =
      ctx.study.post_file.empty() ? json(nullptr) : json(relativeToStudy(ctx, ctx.study.post_file));
  doc["design"] = ctx.study.sampled_design ? "maximin Latin hypercube" : "full grid";
  doc["seed"] = ctx.study.seed;
  doc["samples_per_design"] = ctx.study.samples;
  json params = json::array();
  for (const auto& p : ctx.study.parameters) {
    json listed = json::array();
    for (const auto& v : p.values) listed.push_back(valueJson(v));
    params.push_back(
        {{"name", p.name},
         {"column", p.name + unitSuffix(p.dimension)},
         {"unit", p.dimension == scree::dim::kNone ? "" : scree::exampleUnit(p.dimension)},
         {"keys", p.keys},
         {"values", listed},
         {"range", p.continuous() ? json::array({*p.low, *p.high}) : json(nullptr)}});
  }
  doc["parameters"] = params;
  json unc = json::array();
  for (const auto& u : ctx.study.uncertain)
    unc.push_back(
        {{"name", u.name},
         {"column", u.name + unitSuffix(u.dimension)},
         {"unit", u.dimension == scree::dim::kNone ? "" : scree::exampleUnit(u.dimension)},
         {"keys", u.keys},
         {"distribution", u.distribution},
         {u.distribution == "uniform" ? "low" : "mean", u.a},
         {u.distribution == "uniform" ? "high" : "sd", u.b},
         {"source", u.source}});
  doc["uncertain"] = unc;
  doc["band_definition"] =
      "median and band (lowest to highest) of a design's complete runs over the samples of the "
      "uncertain inputs (the same samples for every design: a Latin hypercube of their spreads)";
  doc["separated_definition"] =
      "pairs of designs, each with every sample complete and its geometry resolved, whose "
      "bands do not overlap: higher's lowest sample lies above lower's highest";
  doc["geometry_resolved_definition"] =
      "false where sphprep found pieces of a mesh joined by their particles at the run's dp "
      "(gaps closed: not the design named; off the Pareto front and the comparison of bands), "
      "true where every piece stayed a body, null where no prep.json was written";
  json mdefs = json::array();
  for (const auto& m : metrics)
    mdefs.push_back({{"name", m.name},
                     {"definition", m.definition},
                     {"objective", m.objective > 0   ? "maximise"
                                   : m.objective < 0 ? "minimise"
                                                     : ""}});
  doc["metrics"] = mdefs;
  json objectives = json::array();
  for (std::size_t k : objective_columns) objectives.push_back(metrics[k].name);
  doc["pareto"] = {
      {"objectives", objectives},
      {"designs", front},
      {"definition",
       "designs with their geometry resolved that no other such design matches or beats on "
       "every objective (medians)"}};
  doc["designs"] = designs_json;
  doc["separated"] = separated;
  doc["runs"] = runs_json;

  scree::io::writeTextAtomically((ctx.out / "table.csv").string(), table);
  // The wall time of each run's programs (the run's status.json, summed over its resumes):
  // beside the table, which stays the same bit for bit wherever the study ran.
  std::string times = "run,sphprep_s,sphrun_s,sphpost_s\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto seconds = [&](const char* stage) {
      const auto found = status[i].seconds.find(stage);
      return found == status[i].seconds.end() ? std::string() : formatNumber(found->second);
    };
    times +=
        runs[i].id + "," + seconds("prep") + "," + seconds("run") + "," + seconds("post") + "\n";
  }
  scree::io::writeTextAtomically((ctx.out / "times.csv").string(), times);
  scree::io::writeTextAtomically((ctx.out / "designs.csv").string(), designs);
  const std::string study_json = doc.dump(2) + "\n";
  scree::io::writeTextAtomically((ctx.out / "study.json").string(), study_json);

  // Charts: plot_study.py beside the program, with Debian's matplotlib.
  std::vector<std::string> drawn;
  std::string chart_note;
  if (charts) {
    const fs::path script = ctx.self.parent_path() / "plot_study.py";
    const fs::path dir = ctx.out / "charts";
    fs::create_directories(dir);
    const fs::path log = ctx.out / "charts" / "plot.log";
    fs::remove(log);
    ChildStatus c;
    try {
      c = runChild(
          {"/usr/bin/python3", script.string(), (ctx.out / "study.json").string(), dir.string()},
          log.string());
    } catch (const scree::Error&) {
      c.exit_code = 127;
    }
    if (!c.ok()) {
      chart_note = "charts not drawn (" + c.describe() + ": " + lastErrorLine(log.string()) +
                   "); the tables are complete without them";
      sum.warnings.push_back(chart_note);
    } else {
      std::ifstream list(log);
      std::string line;
      while (std::getline(list, line))
        if (line.rfind("wrote ", 0) == 0) drawn.push_back(line.substr(6));
    }
  } else {
    chart_note = "charts not drawn (--no-charts)";
  }
  scree::io::writeTextAtomically((ctx.out / "study.html").string(),
                                 studyPage(ctx, study_json, drawn, chart_note));
  return sum;
}

}  // namespace sphstudy
