// SPDX-License-Identifier: Apache-2.0
#include "scree/post/report.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "report_json.h"
#include "scree/post/lube2004.h"
#include "scree/post/report_page.h"

namespace scree::post {
namespace {

std::string format(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

// Enough digits that a value read back from the CSV compares equal to the double within
// 1e-10 relative, short enough to read.
std::string csvNumber(double x) { return format("%.10g", x); }

// "0.2093  (Lube et al. 2004: 0.2116, error -1.1 %)"
std::string line(MetricId id, const char* fmt, double value, double reference, const char* source) {
  char head[48];
  std::snprintf(head, sizeof head, "  %-18s", key(id).c_str());
  std::string s = head + format(fmt, value);
  if (std::isfinite(reference)) {
    s += "  (" + std::string(source) + ": " + format(fmt, reference) + ", error " +
         format("%+.1f", 100 * relativeError(value, reference)) + " %)";
  }
  return s + "\n";
}

}  // namespace

std::string frontCsv(const ColumnCollapseResult& r) {
  constexpr MetricId kColumns[] = {MetricId::front_time_s, MetricId::front_radius_m,
                                   MetricId::front_scaled_runout, MetricId::front_speed_p99_m_s};
  std::string s = csvHeader(kColumns) + "\n";
  for (std::size_t k = 0; k < r.front.size(); ++k) {
    const FrontSample& f = r.front[k];
    s += csvNumber(f.time) + "," + csvNumber(f.radius) + "," + csvNumber(r.scaledRunout(f.radius)) +
         "," + csvNumber(k < r.speeds.size() ? r.speeds[k].speed_p99 : NAN) + "\n";
  }
  return s;
}

std::string profileCsv(const ColumnCollapseResult& r) {
  constexpr MetricId kColumns[] = {MetricId::profile_radius_m, MetricId::profile_height_m};
  std::string s = csvHeader(kColumns) + "\n";
  for (const ProfileBin& b : r.profile) s += csvNumber(b.radius) + "," + csvNumber(b.height) + "\n";
  return s;
}

std::string snapshotsCsv(const ColumnCollapseResult& r) {
  using M = MetricId;
  constexpr M kColumns[] = {M::snapshot_snapshot, M::snapshot_time_s, M::snapshot_x_m,
                            M::snapshot_y_m,      M::snapshot_z_m,    M::snapshot_speed_m_s};
  std::string s = csvHeader(kColumns) + "\n";
  char buf[160];
  for (const FlowSnapshot& f : r.snapshots)
    for (const FlowPoint& p : f.points) {
      // 6 digits: a picture's worth (micrometres), as views.csv.
      std::snprintf(buf, sizeof buf, "%s,%.10g,%.6g,%.6g,%.6g,%.6g\n",
                    std::string(snapshotName(f.kind)).c_str(), f.time, p.x, p.y, p.z, p.speed);
      s += buf;
    }
  return s;
}

std::string reportJson(const ColumnCollapseResult& r, const std::vector<std::string>& files) {
  using M = MetricId;
  const double a = r.initial.aspect_ratio;
  const lube2004::HeightReference h = lube2004::depositHeight(r.initial.radius, r.initial.height);
  const auto text = [](M id) { return Json(metric(id).definition); };
  ReportObject j(ReportKind::column_collapse, Place::report);
  setReportHeader(j, ReportKind::column_collapse, r.scene_reason, r.case_name, r.case_hash);
  j.set(M::reference, lube2004::kCitation);
  j.set(M::particles_sand, r.particles_sand);
  j.set(M::total_sand_mass_kg, r.total_mass);
  j.set(M::sand_mass_removed_kg, r.removed_mass);
  j.set(M::frames, r.frames);
  j.set(M::first_frame_time_s, jsonNumber(r.front.empty() ? NAN : r.front.front().time));
  j.set(M::last_frame_time_s, jsonNumber(r.front.empty() ? NAN : r.front.back().time));
  j.set(M::particle_spacing_m, jsonNumber(r.particle_spacing));
  j.set(M::gravity_m_s2, jsonNumber(r.gravity));
  j.set(M::axis_x_m, jsonNumber(r.initial.axis.x));
  j.set(M::axis_y_m, jsonNumber(r.initial.axis.y));
  j.set(M::floor_z_m, jsonNumber(r.initial.floor_z));
  j.set(M::initial_radius_m, jsonNumber(r.initial.radius));
  j.set(M::initial_height_m, jsonNumber(r.initial.height));
  j.set(M::aspect_ratio, jsonNumber(a));
  j.set(M::initial_column_definition, text(M::initial_column_definition));
  j.set(M::column_front_definition, text(M::column_front_definition));
  j.set(M::front_mass_fraction, kFrontMassFraction);
  j.set(M::runout_m, jsonNumber(r.runout));
  j.set(M::scaled_runout, jsonNumber(r.scaledRunout(r.runout)));
  j.set(M::runout_reference_m, jsonNumber(r.runout_reference));
  j.set(M::runout_reference_law, lube2004::runoutLaw(a));
  j.set(M::runout_relative_error, jsonNumber(relativeError(r.runout, r.runout_reference)));
  j.set(M::deposit_height_m, jsonNumber(r.deposit_height));
  j.set(M::deposit_height_definition, text(M::deposit_height_definition));
  j.set(M::deposit_height_reference_m, jsonNumber(r.deposit_height_reference));
  j.set(M::deposit_height_reference_law, h.law);
  j.set(M::deposit_height_reference_secondary, r.deposit_height_reference_secondary);
  j.set(M::deposit_height_relative_error,
        jsonNumber(relativeError(r.deposit_height, r.deposit_height_reference)));
  j.set(M::stop_time_s, jsonNumber(r.stop_time));
  j.set(M::stop_time_definition, text(M::stop_time_definition));
  j.set(M::at_rest, r.at_rest);
  j.set(M::stop_time_reference_s, jsonNumber(r.stop_time_reference));
  j.set(M::stop_time_relative_error, jsonNumber(relativeError(r.stop_time, r.stop_time_reference)));
  j.set(M::final_max_sand_speed_m_s, jsonNumber(r.final_max_speed));
  j.set(M::rest_speed_m_s, jsonNumber(r.rest_speed));
  j.set(M::rest_hold_s, jsonNumber(r.rest_hold));
  j.set(M::rest_percentile, kRestPercentile);
  j.set(M::final_speed_p99_m_s, jsonNumber(r.speeds.empty() ? NAN : r.speeds.back().speed_p99));
  j.set(M::final_at_rest, r.final_max_speed < r.rest_speed);
  setPhysicsChecks(j, r.checks);
  j.set(M::profile_definition, text(M::profile_definition));
  j.set(M::files, files);
  setInputs(j, r.params);
  return j.json().dump(2) + "\n";
}

std::string summaryText(const ColumnCollapseResult& r) {
  const char* lube = "Lube et al. 2004";
  std::string s = "column collapse, case '" + r.case_name +
                  "': " + std::to_string(r.particles_sand) + " sand particles, " +
                  std::to_string(r.frames) +
                  " frames, t = " + format("%.4g", r.front.front().time) + " .. " +
                  format("%.4g", r.front.back().time) + " s\n";
  s += line(MetricId::initial_radius_m, "%.4f", r.initial.radius, NAN, lube);
  s += line(MetricId::initial_height_m, "%.4f", r.initial.height, NAN, lube);
  s += line(MetricId::aspect_ratio, "%.3f", r.initial.aspect_ratio, NAN, lube);
  s += line(MetricId::runout_m, "%.4f", r.runout, r.runout_reference, lube);
  s += line(MetricId::deposit_height_m, "%.4f", r.deposit_height, r.deposit_height_reference,
            r.deposit_height_reference_secondary ? "Lube et al. 2004, secondary sources" : lube);
  s += line(MetricId::stop_time_s, "%.3f", r.stop_time, r.stop_time_reference,
            "about 3 (H_i/g)^(1/2)");
  s += "  front = radius holding 99.5 % of the sand mass about the initial axis\n";
  return s;
}

WrittenReport writeColumnCollapseReport(const ColumnCollapseResult& r, const std::string& outdir,
                                        const std::string& plot_script, const std::string& python) {
  ReportDraft draft;
  draft.kind = ReportKind::column_collapse;
  draft.files = {
      {kFrontCsv, frontCsv(r)}, {kProfileCsv, profileCsv(r)}, {kSnapshotsCsv, snapshotsCsv(r)}};
  draft.report_json = [&r](const std::vector<std::string>& files) { return reportJson(r, files); };
  draft.charts = {Chart::front, Chart::profile, Chart::flow};
  if (!r.at_rest)
    draft.warnings.push_back(
        "the sand was not at rest at the last frame (t = " + format("%.4g", r.front.back().time) +
        " s: 99th-percentile speed " + format("%.3g", r.speeds.back().speed_p99) +
        " m/s, rest below " + format("%.3g", r.rest_speed) + " m/s for " +
        format("%.3g", r.rest_hold) +
        " s): runout, height and stop time are not final; run longer");
  return writeReport(draft, outdir, plot_script, python);
}

}  // namespace scree::post
