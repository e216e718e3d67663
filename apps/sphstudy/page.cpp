// SPDX-License-Identifier: Apache-2.0
// study.html: the designs with their medians and bands, where they differ by more than the
// bands, the Pareto front, the failed runs, the charts, and every run's deposit picture
// (sphpost's height_map.png) side by side, a row per design.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "collect.h"

namespace sphstudy {
namespace {

using nlohmann::json;

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

std::string num(const json& v) {
  if (v.is_null()) return "&ndash;";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (!v.is_number()) return esc(v.is_string() ? v.get<std::string>() : v.dump());
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
  return buf;
}

std::string designLabel(const json& doc, const json& design) {
  std::string s = "d" + std::to_string(design["design"].get<int>()) + ":";
  for (const auto& p : doc["parameters"]) {
    const std::string name = p["name"];
    s += " " + name + " " + num(design["parameters"][name]) +
         (p["unit"].get<std::string>().empty() ? "" : " " + p["unit"].get<std::string>());
  }
  return s;
}

// The metrics shown in the design table: the objectives and the main flow metrics.
bool headline(const std::string& m) {
  return m == "efficiency_percent" || m == "runout_m" || m == "stop_time_s" ||
         m == "peak_force_N" || m == "structure_volume_m3" ||
         (m.size() > 8 && m.compare(m.size() - 8, 8, "_mass_kg") == 0 &&
          m.find('.') == std::string::npos && m != "total_sand_mass_kg" &&
          m != "sand_mass_removed_kg");
}

}  // namespace

std::string studyPage(const Context& ctx, const std::string& study_json,
                      const std::vector<std::string>& charts, const std::string& chart_note) {
  const json doc = json::parse(study_json);
  std::string h = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Study " +
                  esc(doc["study"]) +
                  "</title>\n<style>body{font-family:sans-serif;max-width:1400px;margin:1em auto}"
                  "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;"
                  "text-align:right}th{background:#eee}td.l{text-align:left}.pics{display:flex;"
                  "flex-wrap:wrap;gap:6px}.pics figure{margin:0}.pics img{width:300px}"
                  ".band{color:#666;font-size:90%}</style></head><body>\n";
  int complete = 0, failed = 0, pending = 0;
  for (const auto& r : doc["runs"]) {
    const std::string s = r["state"];
    (s == "complete" ? complete : s == "failed" ? failed : pending)++;
  }
  h += "<h1>Study " + esc(doc["study"]) + "</h1>\n<p>Base case <code>" + esc(doc["base_case"]) +
       "</code>; " + esc(doc["design"]) + " of " + std::to_string(doc["designs"].size()) +
       " designs x " + std::to_string(doc["samples_per_design"].get<int>()) +
       " samples = " + std::to_string(doc["runs"].size()) + " runs: " + std::to_string(complete) +
       " complete, " + std::to_string(failed) + " failed, " + std::to_string(pending) +
       " not run. Every run's values: <a href=\"table.csv\">table.csv</a>, the designs': "
       "<a href=\"designs.csv\">designs.csv</a>, all of it: <a href=\"study.json\">study.json</a>."
       "</p>\n";
  if (!doc["uncertain"].empty()) {
    h += "<p>Uncertain inputs, sampled for every design:</p><ul>\n";
    for (const auto& u : doc["uncertain"]) {
      const bool uniform = u["distribution"] == "uniform";
      h += "<li><b>" + esc(u["name"]) + "</b> (" + esc(u["keys"].dump()) + "): " +
           (uniform ? "uniform " + num(u["low"]) + " to " + num(u["high"])
                    : "normal, mean " + num(u["mean"]) + ", sd " + num(u["sd"])) +
           " " + esc(u["unit"]) + ". Source: " + esc(u["source"]) + "</li>\n";
    }
    h += "</ul><p class=\"band\">" + esc(doc["band_definition"]) + ".</p>\n";
  }

  // The designs.
  std::vector<std::string> shown;
  for (const auto& m : doc["metrics"])
    if (headline(m["name"])) shown.push_back(m["name"]);
  h += "<h2>Designs</h2>\n<table><tr><th>design</th>";
  for (const auto& p : doc["parameters"])
    h += "<th>" + esc(p["name"]) +
         (p["unit"].get<std::string>().empty() ? "" : " [" + esc(p["unit"]) + "]") + "</th>";
  h += "<th>complete</th>";
  for (const auto& m : shown) h += "<th>" + esc(m) + "</th>";
  h += "<th>geometry</th><th>Pareto</th></tr>\n";
  for (const auto& d : doc["designs"]) {
    h += "<tr><td>d" + std::to_string(d["design"].get<int>()) + "</td>";
    for (const auto& p : doc["parameters"])
      h += "<td>" + num(d["parameters"][p["name"].get<std::string>()]) + "</td>";
    h += "<td>" + std::to_string(d["complete"].get<int>()) + "/" +
         std::to_string(d["runs"].size()) + "</td>";
    for (const auto& m : shown) {
      const json& b = d["metrics"][m];
      if (b.is_null()) {
        h += "<td>&ndash;</td>";
        continue;
      }
      h += "<td>" + num(b["median"]);
      if (b["count"].get<int>() > 1)
        h += " <span class=\"band\">[" + num(b["low"]) + ", " + num(b["high"]) + "]</span>";
      h += "</td>";
    }
    const json& resolved = d.value("geometry_resolved", json(nullptr));
    h +=
        std::string("<td>") +
        (resolved.is_boolean() ? (resolved.get<bool>() ? "resolved" : "<b>not resolved</b>") : "") +
        "</td>";
    h += std::string("<td>") + (d["pareto"].get<bool>() ? "yes" : "") + "</td></tr>\n";
  }
  h += "</table>\n";
  if (doc.contains("geometry_resolved_definition"))
    h += "<p class=\"band\">geometry: " + esc(doc["geometry_resolved_definition"]) + ".</p>\n";

  // What sphprep warned of, per design (the same for all its samples unless an uncertain
  // input is a geometric one).
  bool any_warned = false;
  for (const auto& d : doc["designs"])
    any_warned = any_warned || !d.value("prep_warnings", json::array()).empty();
  if (any_warned) {
    h += "<h2>sphprep's warnings</h2>\n<p>Each design's distinct warnings from its runs' "
         "sphprep (RUN/prep.json): what the particle spacing does not resolve.</p>\n";
    for (const auto& d : doc["designs"]) {
      const json warned = d.value("prep_warnings", json::array());
      if (warned.empty()) continue;
      h += "<p>" + designLabel(doc, d) + ":</p><ul>\n";
      for (const auto& w : warned) h += "<li>" + esc(w) + "</li>\n";
      h += "</ul>\n";
    }
  }

  h += "<h2>Where designs differ by more than their bands</h2>\n";
  if (doc["samples_per_design"].get<int>() < 2) {
    h += "<p>One sample per design: no bands to compare (give the study uncertain inputs).</p>\n";
  } else if (doc["separated"].empty()) {
    h += "<p>No two designs differ by more than their bands on any metric.</p>\n";
  } else {
    h += "<p class=\"band\">" + esc(doc["separated_definition"]) + ".</p><ul>\n";
    for (const auto& [metric, pairs] : doc["separated"].items()) {
      if (!headline(metric)) continue;
      h += "<li><b>" + esc(metric) + "</b>: ";
      std::string list;
      for (const auto& p : pairs)
        list += (list.empty() ? "" : ", ") + std::string("d") +
                std::to_string(p["higher"].get<int>()) + " &gt; d" +
                std::to_string(p["lower"].get<int>());
      h += list + "</li>\n";
    }
    h += "</ul><p>Every metric's pairs are in study.json (<code>separated</code>).</p>\n";
  }
  if (!doc["pareto"]["designs"].empty()) {
    h += "<h2>Pareto front</h2>\n<p>Objectives: " + esc(doc["pareto"]["objectives"].dump()) + " (" +
         esc(doc["pareto"]["definition"]) + "):</p><ul>\n";
    for (const auto& d : doc["pareto"]["designs"])
      h += "<li>" + designLabel(doc, doc["designs"][d.get<std::size_t>()]) + "</li>\n";
    h += "</ul>\n";
  }

  bool any_failed = false;
  for (const auto& r : doc["runs"]) any_failed = any_failed || r["state"] == "failed";
  if (any_failed) {
    h += "<h2>Failed runs</h2>\n<table><tr><th>run</th><th>stage</th><th>exit code</th>"
         "<th>guard</th><th class=\"l\">message</th></tr>\n";
    for (const auto& r : doc["runs"]) {
      if (r["state"] != "failed") continue;
      const std::string id = r["run"];
      const RunStatus s = readStatus(ctx.out / "runs" / id);
      h += "<tr><td>" + esc(id) + "</td><td>" + esc(r["stage"]) + "</td><td>" +
           num(r["exit_code"]) + "</td><td>" + (r["guard"].is_null() ? "" : esc(r["guard"])) +
           "</td><td class=\"l\">" + esc(s.message) + "</td></tr>\n";
    }
    h += "</table>\n";
  }

  h += "<h2>Charts</h2>\n";
  if (!chart_note.empty()) h += "<p>" + esc(chart_note) + ".</p>\n";
  for (const auto& c : charts)
    h += "<p><img src=\"charts/" + esc(c) + "\" style=\"max-width:100%\"></p>\n";

  h += "<h2>Deposits</h2>\n<p>Each run's deposit-height map at its last frame "
       "(sphpost's height_map.png), a row per design.</p>\n";
  for (const auto& d : doc["designs"]) {
    h += "<h3>" + designLabel(doc, d) + "</h3>\n<div class=\"pics\">\n";
    for (const auto& id : d["runs"]) {
      const std::string run = id;
      const fs::path pic = ctx.out / "runs" / run / "report" / "height_map.png";
      std::string caption = run;
      for (const auto& r : doc["runs"])
        if (r["run"] == run)
          for (const auto& [name, v] : r["uncertain"].items())
            caption += ", " + name + " " + num(v);
      if (fs::exists(pic))
        h += "<figure><img src=\"runs/" + esc(run) + "/report/height_map.png\"><figcaption>" +
             esc(caption) + "</figcaption></figure>\n";
      else
        h += "<figure><figcaption>" + esc(caption) +
             ": no picture (not complete, or sphpost.plots off)</figcaption></figure>\n";
    }
    h += "</div>\n";
  }
  h += "</body></html>\n";
  return h;
}

}  // namespace sphstudy
