// SPDX-License-Identifier: Apache-2.0
#pragma once
// The column collapse report: front.csv, profile.csv, report.json and a summary for a terminal.
//
// report.json, schema_version 1. Keys are only ever added; a renamed or removed key, or a
// change of meaning or unit, bumps schema_version. Lengths in m, times in s, SI throughout;
// a quantity that cannot be computed is null.
//   schema_version                 int, 1
//   generator                      "sphpost"
//   scene                          "column_collapse"
//   case_name, case_hash           strings, from the frames' run parameters
//   reference                      citation of the reference laws (Lube et al. 2004)
//   particles_sand                 int, sand particles in the first frame
//   frames                         int, frames read
//   first_frame_time_s, last_frame_time_s
//   particle_spacing_m             dp
//   gravity_m_s2                   |g|
//   axis_x_m, axis_y_m, floor_z_m  the initial column's axis and the floor level
//   initial_radius_m, initial_height_m, aspect_ratio, initial_column_definition
//   front_definition               text; front_mass_fraction (0.995)
//   runout_m                       front radius at the last frame
//   scaled_runout                  (R_inf - R_i)/R_i
//   runout_reference_m, runout_reference_law, runout_relative_error
//   deposit_height_m, deposit_height_definition
//   deposit_height_reference_m, deposit_height_reference_law,
//   deposit_height_reference_secondary   bool: the 0.88 a^(1/6) branch, quoted from
//                                  secondary sources; compare with a wider tolerance
//   deposit_height_relative_error
//   stop_time_s, stop_time_definition, front_settled (bool: a later frame confirms the stop)
//   stop_time_reference_s          3 (H_i/g)^(1/2); stop_time_relative_error
//   final_max_sand_speed_m_s, rest_speed_m_s, final_at_rest (bool)
//   profile_definition
//   files                          names (relative to the report's folder) of every file
//                                  this run wrote, report.json included
// Relative errors are (measured - reference) / reference, as fractions.
#include <string>
#include <vector>

#include "scree/post/column_collapse.h"

namespace scree::post {

inline constexpr int kReportSchemaVersion = 1;
inline constexpr const char* kFrontCsv = "front.csv";
inline constexpr const char* kProfileCsv = "profile.csv";
inline constexpr const char* kReportJson = "report.json";

// time_s,front_radius_m,scaled_runout (the last = (R - R_i)/R_i), one row per frame.
std::string frontCsv(const ColumnCollapseResult& result);
// radius_m,height_m, one row per annulus of the final deposit.
std::string profileCsv(const ColumnCollapseResult& result);
std::string reportJson(const ColumnCollapseResult& result, const std::vector<std::string>& files);
// A few lines, each metric beside its reference and relative error.
std::string summaryText(const ColumnCollapseResult& result);

struct WrittenReport {
  std::vector<std::string> files;     // relative to the folder, in the order written
  std::vector<std::string> warnings;  // charts that could not be drawn, a front still moving
};

// Writes front.csv, profile.csv, the charts (unless plot_script is empty) and report.json,
// each atomically, into `outdir` (created if needed).
WrittenReport writeColumnCollapseReport(const ColumnCollapseResult& result,
                                        const std::string& outdir, const std::string& plot_script,
                                        const std::string& python = "/usr/bin/python3");

}  // namespace scree::post
