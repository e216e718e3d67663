// SPDX-License-Identifier: Apache-2.0
#pragma once
// Every quantity sphpost reports, declared once: the report kinds, then one row per key of
// report.json (top level, and in each element of its lists) and per column of the CSV files.
// report.json, the CSV headers, the report page, `sphpost --help` and the plot scripts (through
// metrics.json) all read these rows; metric_registry.h turns them into a table.
//
// To add a metric: one row below, and one set(MetricId::id, value) where its report is built
// (report.cpp, slope_report.cpp); tests/post/registry_test.cpp then fails until it is written
// for every kind the row names, and the page (page column), --help (roles metric and
// reference) and the plot scripts' labels (metrics.json) take it from the row. A CSV column is
// a row too: its header is csvHeader() of the writer's list of ids.
//
// Report kinds: X(name, title).
#define SCREE_REPORT_KINDS(X)                                                                  \
  X(column_collapse, "column collapse (axisymmetric; Lube, Huppert, Sparks & Hallworth 2004)") \
  X(slope_flow, "slope flow (front, deposit, regions and obstacles on a slope)")               \
  X(generic, "generic (no reference: mass, centre of mass travel and drop, spread, speed, rest)")

// The charts the plot scripts draw: X(id, file, kinds, caption).
#define SCREE_CHARTS(X)                                                                       \
  X(front, "front.png", CS, "Front position against time, the runout and stop time marked")   \
  X(profile, "profile.png", C, "Final deposit profile")                                       \
  X(height_map, "height_map.png", S,                                                          \
    "Deposit height normal to the slope, regions outlined, obstacles grey")                   \
  X(sections, "sections.png", S, "Cross-sections of the deposit")                             \
  X(views, "views.png", S, "Sand seen from above the slope, coloured by speed")               \
  X(forces, "forces.png", S,                                                                  \
    "Force on each obstacle against time (the load series), and the pressure on its face")    \
  X(flow, "flow.png", CS,                                                                     \
    "The flow from above and from the side, coloured by speed: the first or peak-load frame " \
    "and the last")                                                                           \
  X(face_pressure, "face_pressure.png", S,                                                    \
    "Pressure on each obstacle's upstream face at the frame nearest its peak force")

// When the sand is at rest (rest.h): the text of stop_time_definition.
#define SCREE_REST_DEFINITION                                                                  \
  "at rest from the earliest frame from which on the 99th-percentile sand speed (by mass) "    \
  "stays below rest_speed_m_s in every frame; stop_time_s is that frame's time (counted from " \
  "the first frame), null when the last frame is above it; at_rest when that lasted at least " \
  "rest_hold_s up to the last frame"

// Rows: X(id, kinds, place, key, unit, role, page, label, definition).
//   kinds  C column collapse, S slope flow, G generic, and their unions (CS, SG, CSG)
//   place  where the key lives (metric_registry.h: Place)
//   key    the JSON key or CSV column; "{region}" stands for each region's name
//   unit   SI symbol; "" for counts, flags, names and pure numbers
//   role   meta (what the report is of), setup (a setting the metrics used), metric (a
//          measured quantity), reference (a published value, or the error against it), text
//          (a definition or a law, as text), column (a CSV column)
//   page   no, yes (a row of the report page), computed (a row only where not null)
//   label  what a designer calls it, on the page and the charts
//   definition  one line; for role text, the text report.json holds
#define SCREE_METRICS(X)                                                                           \
  /* report.json, both kinds: what the report is of */                                             \
  X(schema_version, CSG, report, "schema_version", "", meta, no, "schema version",                 \
    "2 (2: stop_time_s from the sand's speeds, at_rest for front_settled); keys are only added: "  \
    "a renamed or removed key, or a change of meaning, bumps it")                                  \
  X(generator, CSG, report, "generator", "", meta, no, "generator", "\"sphpost\"")                 \
  X(scene, CSG, report, "scene", "", meta, no, "report kind", "the report kind (sphpost --scene)") \
  X(scene_reason, CSG, report, "scene_reason", "", meta, no, "why this report kind",               \
    "what in the case chose the report kind (post.kind, a post: section, tilted gravity, "         \
    "--scene); null when not given")                                                               \
  X(generic_reference, G, report, "reference", "", text, no, "reference",                          \
    "null: the generic report compares with no published reference")                               \
  X(case_name, CSG, report, "case_name", "", meta, no, "case", "from the frames' run parameters")  \
  X(case_hash, CSG, report, "case_hash", "", meta, no, "case hash",                                \
    "hash of the case text with its overrides, from the frames")                                   \
  X(reference, C, report, "reference", "", text, no, "reference",                                  \
    "citation of the reference laws")                                                              \
  X(particles_sand, CSG, report, "particles_sand", "", metric, yes, "sand particles",              \
    "sand particles in the first frame")                                                           \
  X(total_sand_mass_kg, C, report, "total_sand_mass_kg", "kg", metric, no, "sand mass",            \
    "the sand released: the first frame's")                                                        \
  X(sand_mass_removed_kg, C, report, "sand_mass_removed_kg", "kg", metric, no,                     \
    "sand that left the domain", "sand in the first frame and not in the last")                    \
  X(frames, CSG, report, "frames", "", meta, no, "frames", "frames read")                          \
  X(first_frame_time_s, CSG, report, "first_frame_time_s", "s", meta, no, "first frame",           \
    "time of the first frame")                                                                     \
  X(last_frame_time_s, CSG, report, "last_frame_time_s", "s", meta, no, "last frame",              \
    "time of the last frame")                                                                      \
  X(particle_spacing_m, CSG, report, "particle_spacing_m", "m", setup, no, "dp",                   \
    "particle spacing dp")                                                                         \
  X(gravity_m_s2, CSG, report, "gravity_m_s2", "m/s^2", setup, no, "gravity", "|g|")               \
  /* generic: the sand's motion, compared with nothing */                                          \
  X(centre_of_mass_start_m, G, report, "centre_of_mass_start_m", "m", metric, no,                  \
    "centre of mass, first frame", "[x, y, z] of the sand present (centre_of_mass_definition)")    \
  X(centre_of_mass_end_m, G, report, "centre_of_mass_end_m", "m", metric, no,                      \
    "centre of mass, last frame", "[x, y, z] of the sand present (centre_of_mass_definition)")     \
  X(centre_of_mass_travel_m, G, report, "centre_of_mass_travel_m", "m", metric, yes,               \
    "centre of mass travel", "|end - start| of the centre of mass")                                \
  X(centre_of_mass_drop_m, G, report, "centre_of_mass_drop_m", "m", metric, yes,                   \
    "centre of mass drop (along gravity)", "(end - start) . g / |g|: positive when it went down")  \
  X(centre_of_mass_definition, G, report, "centre_of_mass_definition", "", text, no,               \
    "centre of mass",                                                                              \
    "mass-weighted mean position of the sand present in the frame (sand that left the domain box " \
    "is not counted); travel = |end - start|, drop = (end - start) along gravity")                 \
  X(spread_start_m, G, report, "spread_start_m", "m", metric, yes, "spread at the start",          \
    "spread_definition, first frame")                                                              \
  X(spread_end_m, G, report, "spread_end_m", "m", metric, yes, "spread at the end",                \
    "spread_definition, last frame")                                                               \
  X(spread_definition, G, report, "spread_definition", "", text, no, "spread",                     \
    "mass-weighted root-mean-square distance of the sand from its centre of mass, measured "       \
    "normal to gravity")                                                                           \
  X(max_sand_speed_m_s, G, report, "max_sand_speed_m_s", "m/s", metric, yes,                       \
    "top sand speed, all frames", "max sand speed over every frame")                               \
  /* column collapse: the initial column */                                                        \
  X(axis_x_m, C, report, "axis_x_m", "m", metric, no, "axis x",                                    \
    "x of the vertical axis through the first frame's sand centre of mass")                        \
  X(axis_y_m, C, report, "axis_y_m", "m", metric, no, "axis y",                                    \
    "y of the vertical axis through the first frame's sand centre of mass")                        \
  X(floor_z_m, C, report, "floor_z_m", "m", metric, no, "floor level",                             \
    "first frame: min sand z - dp/2")                                                              \
  X(initial_radius_m, C, report, "initial_radius_m", "m", metric, yes, "initial radius R_i",       \
    "first frame: max radial sand distance from the axis + dp/2")                                  \
  X(initial_height_m, C, report, "initial_height_m", "m", metric, yes, "initial height H_i",       \
    "first frame: max sand z + dp/2 - floor")                                                      \
  X(aspect_ratio, C, report, "aspect_ratio", "", metric, yes, "aspect ratio a", "a = H_i / R_i")   \
  X(initial_column_definition, C, report, "initial_column_definition", "", text, no,               \
    "initial column",                                                                              \
    "from the first frame: R_i = max radial sand distance + dp/2; H_i = max z + dp/2 - floor, "    \
    "floor = min sand z - dp/2; a = H_i / R_i")                                                    \
  X(column_front_definition, C, report, "front_definition", "", text, no, "front",                 \
    "radius about the initial column axis (vertical line through the first frame's sand "          \
    "centre of mass) that holds 99.5 % of the sand mass, each particle counted out to its "        \
    "outer face r + dp/2")                                                                         \
  /* slope flow: the slope's frame */                                                              \
  X(origin_m, S, report, "origin_m", "m", setup, no, "origin",                                     \
    "post.origin: s = 0 there, on the surface")                                                    \
  X(flow_direction, S, report, "flow_direction", "", setup, no, "flow direction",                  \
    "unit vector downslope (s)")                                                                   \
  X(flow_direction_source, S, report, "flow_direction_source", "", setup, no,                      \
    "flow direction from", "post.flow_direction, or gravity projected on the slope")               \
  X(slope_normal, S, report, "slope_normal", "", setup, no, "slope normal",                        \
    "unit vector out of the surface into the flow (h)")                                            \
  X(slope_normal_source, S, report, "slope_normal_source", "", setup, no, "slope normal from",     \
    "post.slope_normal, or the axis nearest -g")                                                   \
  X(across_direction, S, report, "across_direction", "", setup, no, "across direction",            \
    "unit vector normal x down (t)")                                                               \
  X(slope_angle_deg, S, report, "slope_angle_deg", "deg", setup, no, "slope angle",                \
    "angle between the slope normal and -g")                                                       \
  X(slope_total_sand_mass_kg, SG, report, "total_sand_mass_kg", "kg", metric, yes, "sand mass",    \
    "the sand released: the first frame's, sand that left the domain box later included")          \
  X(slope_sand_mass_removed_kg, SG, report, "sand_mass_removed_kg", "kg", metric, yes,             \
    "sand that left the domain", "sand in the first frame and not in the last")                    \
  X(slope_front_definition, S, report, "front_definition", "", text, no, "front",                  \
    "downslope distance s from post.origin along post.flow_direction that 99.5 % of the sand "     \
    "mass does not pass, each particle counted to its downslope face s + dp/2; runout_m = this "   \
    "front at the last frame")                                                                     \
  /* the front, both kinds */                                                                      \
  X(front_mass_fraction, CS, report, "front_mass_fraction", "", setup, no, "front mass fraction",  \
    "the share of the sand mass the front holds (0.995)")                                          \
  X(moving_front_definition, S, report, "moving_front_definition", "", text, no, "moving front",   \
    "the same percentile over the moving sand only (speed above the rest speed); null in a "       \
    "frame where no sand moves")                                                                   \
  X(runout_m, CS, report, "runout_m", "m", metric, yes, "runout (99.5 % mass front)",              \
    "the front (front_definition) at the last frame")                                              \
  X(scaled_runout, C, report, "scaled_runout", "", metric, no, "scaled runout",                    \
    "(R_inf - R_i) / R_i, R_inf = runout_m")                                                       \
  X(runout_reference_m, C, report, "runout_reference_m", "m", reference, yes,                      \
    "runout, Lube et al. 2004",                                                                    \
    "(R_inf - R_i)/R_i = 1.24 a for a < 1.7, 1.6 a^(1/2) above (Lube et al. 2004)")                \
  X(runout_reference_law, C, report, "runout_reference_law", "", text, no, "runout law",           \
    "the branch of the runout law used")                                                           \
  X(runout_relative_error, C, report, "runout_relative_error", "fraction", reference, yes,         \
    "runout, relative error", "(runout_m - runout_reference_m) / runout_reference_m")              \
  X(deposit_height_m, C, report, "deposit_height_m", "m", metric, yes,                             \
    "deposit height at the centre",                                                                \
    "last frame: max z + dp/2 - floor over sand within R_i/4 of the axis")                         \
  X(deposit_height_definition, C, report, "deposit_height_definition", "", text, no,               \
    "deposit height", "last frame: max z + dp/2 - floor over sand within R_i/4 of the axis")       \
  X(deposit_height_reference_m, C, report, "deposit_height_reference_m", "m", reference, yes,      \
    "deposit height, reference",                                                                   \
    "H_inf = H_i for a < 0.74, H_inf / R_i = 0.88 a^(1/6) above (Lube et al. 2004)")               \
  X(deposit_height_reference_law, C, report, "deposit_height_reference_law", "", text, no,         \
    "deposit height law", "the branch of the height law used")                                     \
  X(deposit_height_reference_secondary, C, report, "deposit_height_reference_secondary", "",       \
    reference, no, "height law from secondary sources",                                            \
    "the 0.88 a^(1/6) branch, quoted from secondary sources: compare with a wider tolerance")      \
  X(deposit_height_relative_error, C, report, "deposit_height_relative_error", "fraction",         \
    reference, yes, "deposit height, relative error",                                              \
    "(deposit_height_m - deposit_height_reference_m) / deposit_height_reference_m")                \
  X(stop_time_s, CSG, report, "stop_time_s", "s", metric, yes, "stop time",                        \
    "counted from the first frame (stop_time_definition); null when the sand is not below the "    \
    "rest speed at the last frame")                                                                \
  X(stop_time_definition, CSG, report, "stop_time_definition", "", text, no, "stop time",          \
    SCREE_REST_DEFINITION)                                                                         \
  X(at_rest, CSG, report, "at_rest", "", metric, yes, "at rest (99 % of the sand, held)",          \
    "the 99th-percentile sand speed stayed below rest_speed_m_s for at least rest_hold_s up to "   \
    "the last frame; if not, the last frame is no deposit yet (its metrics are not final)")        \
  X(stop_time_reference_s, C, report, "stop_time_reference_s", "s", reference, yes,                \
    "stop time, reference 3 (H_i/g)^(1/2)", "motion stops after about 3 (H_i/g)^(1/2)")            \
  X(stop_time_relative_error, C, report, "stop_time_relative_error", "fraction", reference, yes,   \
    "stop time, relative error", "(stop_time_s - stop_time_reference_s) / stop_time_reference_s")  \
  X(final_max_sand_speed_m_s, CSG, report, "final_max_sand_speed_m_s", "m/s", metric, yes,         \
    "top sand speed, last frame", "max sand speed in the last frame")                              \
  X(rest_speed_m_s, CSG, report, "rest_speed_m_s", "m/s", setup, no, "rest speed",                 \
    "guards.rest_speed: sand slower than this is at rest")                                         \
  X(rest_hold_s, CSG, report, "rest_hold_s", "s", setup, no, "rest hold",                          \
    "sphpost --rest-hold (default 0.1 s): how long the speeds must stay below the rest speed")     \
  X(rest_percentile, CSG, report, "rest_percentile", "", setup, no, "rest percentile",             \
    "the share of the sand mass whose speed must be below the rest speed (0.99)")                  \
  X(final_speed_p99_m_s, CSG, report, "final_speed_p99_m_s", "m/s", metric, yes,                   \
    "99th-percentile sand speed, last frame",                                                      \
    "the speed that 99 % of the sand mass does not exceed, last frame")                            \
  X(final_at_rest, CSG, report, "final_at_rest", "", metric, yes, "at rest at the end",            \
    "final_max_sand_speed_m_s < rest_speed_m_s")                                                   \
  X(unphysical, CSG, report, "unphysical", "", metric, yes, "unphysical",                          \
    "null, or what the physics checks found over the frames (physics_checks.h): \"energy "         \
    "gained\" (energy_gain_relative above energy_gain_tolerance), \"clumping\" (close_sand_pairs " \
    "above 0), or both")                                                                           \
  X(energy_gain_relative, CSG, report, "energy_gain_relative", "", metric, yes,                    \
    "energy gained, of m |g| H",                                                                   \
    "the largest rise of the sand's kinetic plus gravitational energy over the first frame's, "    \
    "divided by its mass, |g| and its first extent along g (0 when it only fell)")                 \
  X(energy_gain_time_s, CSG, report, "energy_gain_time_s", "s", metric, no, "energy gained at",    \
    "time of the frame with the largest energy_gain_relative")                                     \
  X(energy_gain_tolerance, CSG, report, "energy_gain_tolerance", "", setup, no,                    \
    "energy gain tolerance",                                                                       \
    "0.01: the elastic energy sand can give back is about 1/400 of m |g| H at Mach 0.1")           \
  X(close_sand_pairs, CSG, report, "close_sand_pairs", "", metric, yes,                            \
    "sand pairs closer than dp/2",                                                                 \
    "the most sand pairs closer than half the particle spacing "                                   \
    "in one frame (tensile clumping)")                                                             \
  X(close_sand_pairs_time_s, CSG, report, "close_sand_pairs_time_s", "s", metric, no,              \
    "close pairs at", "time of the frame with the most close_sand_pairs")                          \
  X(final_mean_sand_speed_m_s, G, report, "final_mean_sand_speed_m_s", "m/s", metric, no,          \
    "mean sand speed, last frame", "mass-weighted mean sand speed in the last frame")              \
  X(final_moving_mass_fraction, G, report, "final_moving_mass_fraction", "fraction", metric, no,   \
    "moving sand, last frame",                                                                     \
    "mass of the sand faster than rest_speed_m_s / sand present, last frame")                      \
  X(profile_definition, C, report, "profile_definition", "", text, no, "profile",                  \
    "last frame: annuli of width dp about the axis; height = max z + dp/2 - floor of the sand "    \
    "in the annulus, 0 where empty")                                                               \
  /* slope flow: deposit, sections, regions */                                                     \
  X(height_map_definition, S, report, "height_map_definition", "", text, no, "height map",         \
    "square cells of post.height_grid on the slope plane, aligned on post.origin; height of a "    \
    "cell = max over the sand whose centre lies in it of the distance above the surface (the "     \
    "plane through post.origin normal to post.slope_normal, or where post.surface is given "       \
    "the distance to that profile, normal to the local surface) + dp/2; 0 where no sand")          \
  X(height_grid_m, S, report, "height_grid_m", "m", setup, no, "height-map cell",                  \
    "post.height_grid (default 2 dp)")                                                             \
  X(surface_sh_m, S, report, "surface_sh_m", "m", setup, no, "surface profile",                    \
    "the post.surface points as (s, h) in the slope frame; empty for the plane")                   \
  X(deposit_max_height_m, S, report, "deposit_max_height_m", "m", metric, yes,                     \
    "deepest deposit (normal to the slope)", "max cell height of the last frame's height map")     \
  X(section_definition, S, report, "section_definition", "", text, no, "cross-section",            \
    "the height-map cells of the row holding s = at, across the whole map (heights 0 where the "   \
    "row is off the map)")                                                                         \
  X(sections, S, report, "sections", "", meta, no, "cross-sections",                               \
    "one object per post.sections entry")                                                          \
  X(region_definition, S, report, "region_definition", "", text, no, "region",                     \
    "sand mass whose particle centres lie in the box min <= x < max (world frame) at the last "    \
    "frame; efficiency_percent = (area1 + area2) / total sand mass x 100")                         \
  X(regions, S, report, "regions", "", meta, no, "regions", "one object per regions[] entry")      \
  X(region_mass_kg, S, report, "{region}_mass_kg", "kg", metric, yes, "mass held in {region}",     \
    "sand mass in the region's box at the last frame")                                             \
  X(efficiency_percent, S, report, "efficiency_percent", "%", metric, computed,                    \
    "efficiency (area1 + area2) / total",                                                          \
    "(area1_mass_kg + area2_mass_kg) / total_sand_mass_kg x 100; null unless both regions exist")  \
  /* slope flow: obstacles */                                                                      \
  X(vacuum_definition, S, report, "vacuum_definition", "", text, no, "vacuum",                     \
    "the lee of the obstacle, row by row of the height map downslope from its footprint's "        \
    "rear face, in the cell column of the footprint's centre line: rows whose centre cell is "     \
    "an obstacle's (another structure right behind it) are skipped until the first row "           \
    "counted; then each row whose centre cell holds no sand particle centre and no obstacle "      \
    "particle adds the run of such empty cells across the slope through it, provided both "        \
    "ends of the run meet sand or an obstacle; the wake ends at a row whose centre holds sand "    \
    "(closed), an obstacle's cell, or a run that reaches the map's edge (no flow beside it: "      \
    "open, still open at the flow's front); area = cells x cell^2; length = rows x cell; "         \
    "vacuum_open = the wake ended open")                                                           \
  X(standoff_definition, S, report, "standoff_definition", "", text, no, "stand-off",              \
    "footprint: the obstacle's particles projected on the slope, faces at +-dp/2; strip: "         \
    "height-map cells whose across-slope centre lies within the footprint's width; depth of a "    \
    "row = mean height of its strip cells that hold sand; upstream window: rows whose centre "     \
    "is between 2a and a upslope of the front face (a = post.upstream_distance, default 3 "        \
    "footprint widths); the stand-off is the distance from the front face up to the upslope "      \
    "edge of the first row, going downslope from the window, whose depth exceeds "                 \
    "shock_factor x the upstream depth; null when no row does")                                    \
  X(upstream_definition, S, report, "upstream_definition", "", text, no, "upstream flow",          \
    "upstream depth h = mean height of the sand cells of the strip in the upstream window; "       \
    "speed u = mass-weighted mean speed of the sand particles in the window and strip; "           \
    "Fr = u / sqrt(|g| cos(theta) h), theta the slope angle")                                      \
  X(force_source, S, report, "force_source", "", setup, no, "force from",                          \
    "pair_reactions (the frames' wall_force), pressure_estimate, or null (not computed)")          \
  X(force_definition, S, report, "force_definition", "", text, no, "force",                        \
    "how the force on the obstacles was found (depends on force_source)")                          \
  X(load_series, S, report, "load_series", "", setup, no, "load series",                           \
    "sphrun's loads.csv the peak forces come from (one row per time.load_interval); null: the "    \
    "frames alone give them")                                                                      \
  X(load_interval_s, S, report, "load_interval_s", "s", setup, no, "load interval",                \
    "time.load_interval of the run: the spacing of loads.csv's rows, each the mean force over "    \
    "its interval")                                                                                \
  X(face_pressure_definition, S, report, "face_pressure_definition", "", text, no,                 \
    "face pressure",                                                                               \
    "from the frames' wall_force (the reaction of the sand's pairs on each wall particle): the "   \
    "obstacle's particles in lines along the flow, one per dp x dp patch of (t, h); a line's "     \
    "first piece (from its most upslope particle until a gap of more than 1.5 dp, the first of "   \
    "several obstacles in line) holds the face patch and the layers behind it; the patch's "       \
    "pressure = the piece's force downslope / dp^2, so the patches' pressures x dp^2 sum to the "  \
    "force downslope on the upstream faces; frontal_area_m2 = patches x dp^2")                     \
  X(overtopping_definition, S, report, "overtopping_definition", "", text, no, "overtopping",      \
    "height_m = the obstacle's top above the surface (max h + dp/2 of its particles); "            \
    "flow_depth_m = the highest sand cell of the strip in the height-map row just upslope of the " \
    "front face; mass_above_top_kg = sand whose centre lies over the footprint higher than the "   \
    "top; overtopped_mass_kg = sand (each grain once, by id) whose straight path between two "     \
    "consecutive frames crosses the footprint's mid-plane within its width above the top: with "   \
    "frames far apart a lower bound")                                                              \
  X(obstacles, S, report, "obstacles", "", meta, no, "obstacles",                                  \
    "one object per post.obstacles entry")                                                         \
  /* slope flow: dimensionless */                                                                  \
  X(scale_length_m, S, report, "scale_length_m", "m", setup, computed, "scale length D",           \
    "post.scaled_by; null when not asked for")                                                     \
  X(scale_speed_m_s, S, report, "scale_speed_m_s", "m/s", setup, no, "scale speed", "sqrt(|g| D)") \
  X(scale_time_s, S, report, "scale_time_s", "s", setup, no, "scale time", "sqrt(D / |g|)")        \
  X(runout_scaled, S, report, "runout_scaled", "", metric, computed, "runout / D", "runout_m / D") \
  X(stop_time_scaled, S, report, "stop_time_scaled", "", metric, no, "stop time / sqrt(D/g)",      \
    "stop_time_s / sqrt(D / |g|)")                                                                 \
  X(deposit_max_height_scaled, S, report, "deposit_max_height_scaled", "", metric, no,             \
    "deepest deposit / D", "deposit_max_height_m / D")                                             \
  X(files, CSG, report, "files", "", meta, no, "files",                                            \
    "every file this run wrote, relative to the report's folder, report.json included")            \
  X(inputs, CSG, report, "inputs", "", meta, no, "inputs",                                         \
    "the run's settings, from the frames' run parameters (one object)")                            \
  /* report.json sections[] */                                                                     \
  X(section_name, S, sections, "name", "", meta, no, "name", "post.sections[].name")               \
  X(section_at_m, S, sections, "at_m", "m", setup, no, "at", "downslope distance s of the row")    \
  X(section_time_s, S, sections, "time_s", "s", setup, no, "time", "of the frame cut")             \
  X(section_max_height_m, S, sections, "max_height_m", "m", metric, no, "highest cell",            \
    "max height along the section")                                                                \
  X(section_file, S, sections, "file", "", meta, no, "file", "the section's CSV file")             \
  /* report.json regions[] */                                                                      \
  X(region_name, S, regions, "name", "", meta, no, "name", "regions[].name")                       \
  X(region_min_m, S, regions, "min_m", "m", setup, no, "box min", "the box's lower corner, world") \
  X(region_max_m, S, regions, "max_m", "m", setup, no, "box max", "the box's upper corner, world") \
  X(region_item_mass_kg, S, regions, "mass_kg", "kg", metric, no, "mass",                          \
    "sand mass in the box at the last frame")                                                      \
  X(region_mass_percent, S, regions, "mass_percent", "%", metric, yes,                             \
    "share of the sand in {region}", "mass_kg / total_sand_mass_kg x 100")                         \
  X(region_outline_st_m, S, regions, "outline_st_m", "m", setup, no, "outline",                    \
    "the box's outline on the slope plane, (s, t) points counter-clockwise")                       \
  X(region_follows, S, regions, "follows", "", setup, no, "follows",                               \
    "regions[].follows: the wall whose translate: moves the box; null when it does not follow "    \
    "one")                                                                                         \
  X(region_shift_m, S, regions, "shift_m", "m", setup, no, "shift",                                \
    "that wall's translate:, by which the box was moved; 0 0 0 when it follows none")              \
  /* report.json obstacles[] */                                                                    \
  X(obstacle_name, S, obstacles, "name", "", meta, no, "name", "the wall's name")                  \
  X(obstacle_wall_id, S, obstacles, "wall_id", "", meta, no, "wall id", "the wall's id")           \
  X(obstacle_snapshot_time_s, S, obstacles, "snapshot_time_s", "s", setup, no, "snapshot",         \
    "the frame these metrics are of (post.snapshot_time, default the last)")                       \
  X(obstacle_front_face_s_m, S, obstacles, "front_face_s_m", "m", metric, no, "front face",        \
    "s of the footprint's upslope face")                                                           \
  X(obstacle_rear_face_s_m, S, obstacles, "rear_face_s_m", "m", metric, no, "rear face",           \
    "s of the footprint's downslope face")                                                         \
  X(obstacle_width_m, S, obstacles, "width_m", "m", metric, no, "width",                           \
    "the footprint's width across the slope")                                                      \
  X(obstacle_peak_force_N, S, obstacles, "peak_force_N", "N", metric, yes, "peak force",           \
    "max |F| over loads.csv's rows (peak_force_source: loads.csv), else over the frames")          \
  X(obstacle_peak_pressure_Pa, S, obstacles, "peak_pressure_Pa", "Pa", metric, yes,                \
    "peak SPH pressure of its particles",                                                          \
    "max of the SPH pressure field p over the obstacle's particles and the frames: the wall "      \
    "particles' own pressure, not the load (see peak_face_pressure_Pa)")                           \
  X(obstacle_peak_force_time_s, S, obstacles, "peak_force_time_s", "s", metric, yes,               \
    "time of the peak force", "time of the row or frame of peak_force_N")                          \
  X(obstacle_peak_force_source, S, obstacles, "peak_force_source", "", setup, no,                  \
    "peak force from", "loads.csv (the run's load series) or frames")                              \
  X(obstacle_peak_force_downslope_N, S, obstacles, "peak_force_downslope_N", "N", metric, yes,     \
    "peak force downslope", "max of F . flow_direction over the same series as peak_force_N")      \
  X(obstacle_frontal_area_m2, S, obstacles, "frontal_area_m2", "m^2", metric, no, "frontal area",  \
    "the upstream face's patches x dp^2 (face_pressure_definition)")                               \
  X(obstacle_peak_mean_pressure_Pa, S, obstacles, "peak_mean_pressure_Pa", "Pa", metric, yes,      \
    "peak mean pressure on the face", "peak_force_downslope_N / frontal_area_m2")                  \
  X(obstacle_peak_face_pressure_Pa, S, obstacles, "peak_face_pressure_Pa", "Pa", metric, yes,      \
    "peak pressure on a face patch",                                                               \
    "max over the frames and the upstream face's patches (face_pressure_definition)")              \
  X(obstacle_peak_face_pressure_time_s, S, obstacles, "peak_face_pressure_time_s", "s", metric,    \
    no, "time of the peak face pressure", "the frame of peak_face_pressure_Pa")                    \
  X(obstacle_face_pressure_time_s, S, obstacles, "face_pressure_time_s", "s", setup, no,           \
    "pressure map of",                                                                             \
    "the frame of the face pressure map (face_pressure.csv): the one nearest the peak force")      \
  X(obstacle_height_m, S, obstacles, "height_m", "m", metric, yes, "obstacle height",              \
    "its top above the surface (overtopping_definition)")                                          \
  X(obstacle_flow_depth_m, S, obstacles, "flow_depth_m", "m", metric, no,                          \
    "flow depth at the face", "at the snapshot frame (overtopping_definition)")                    \
  X(obstacle_peak_flow_depth_m, S, obstacles, "peak_flow_depth_m", "m", metric, yes,               \
    "peak flow depth at the face", "max of flow_depth_m over the frames")                          \
  X(obstacle_peak_flow_depth_time_s, S, obstacles, "peak_flow_depth_time_s", "s", metric, no,      \
    "time of the peak flow depth", "the frame of peak_flow_depth_m")                               \
  X(obstacle_mass_above_top_kg, S, obstacles, "mass_above_top_kg", "kg", metric, no,               \
    "sand above the top", "at the snapshot frame (overtopping_definition)")                        \
  X(obstacle_peak_mass_above_top_kg, S, obstacles, "peak_mass_above_top_kg", "kg", metric, yes,    \
    "most sand above the top", "max of mass_above_top_kg over the frames")                         \
  X(obstacle_overtopped_mass_kg, S, obstacles, "overtopped_mass_kg", "kg", metric, yes,            \
    "sand that passed over it", "overtopping_definition")                                          \
  X(obstacle_overtopped_percent, S, obstacles, "overtopped_percent", "%", metric, no,              \
    "share of the sand that passed over it", "overtopped_mass_kg / total_sand_mass_kg x 100")      \
  /* report.json inputs: the run's settings, from the frames' stored run parameters */             \
  X(input_material, CSG, inputs, "material", "", setup, yes, "material", "material.name")          \
  X(input_material_model, CSG, inputs, "material_model", "", setup, yes, "yield surface",          \
    "material.model")                                                                              \
  X(input_density_kg_m3, CSG, inputs, "density_kg_m3", "kg/m^3", setup, yes, "density rho0",       \
    "material.rho")                                                                                \
  X(input_friction_angle_deg, CSG, inputs, "friction_angle_deg", "deg", setup, yes,                \
    "friction angle phi", "material.phi")                                                          \
  X(input_cohesion_Pa, CSG, inputs, "cohesion_Pa", "Pa", setup, yes, "cohesion c",                 \
    "material.cohesion")                                                                           \
  X(input_youngs_modulus_Pa, CSG, inputs, "youngs_modulus_Pa", "Pa", setup, yes,                   \
    "Young's modulus E", "material.E")                                                             \
  X(input_poisson_ratio, CSG, inputs, "poisson_ratio", "", setup, yes, "Poisson's ratio nu",       \
    "material.nu")                                                                                 \
  X(input_bulk_modulus_Pa, CSG, inputs, "bulk_modulus_Pa", "Pa", setup, yes, "stiffness K",        \
    "bulk modulus of the equation of state P = K (rho/rho0 - 1), from stiffness.model")            \
  X(input_shear_modulus_Pa, CSG, inputs, "shear_modulus_Pa", "Pa", setup, yes, "shear modulus G",  \
    "from stiffness.model (mach: E lowered at nu)")                                                \
  X(input_stiffness_model, CSG, inputs, "stiffness_model", "", setup, yes, "stiffness model",      \
    "stiffness.model: how K and G are set")                                                        \
  X(input_sound_speed_m_s, CSG, inputs, "sound_speed_m_s", "m/s", setup, yes, "wave speed c",      \
    "sqrt((K + 4 G / 3) / rho0): sets the time step")                                              \
  X(input_particle_spacing_m, CSG, inputs, "particle_spacing_m", "m", setup, yes,                  \
    "particle spacing dp", "dp")                                                                   \
  X(input_kernel, CSG, inputs, "kernel", "", setup, yes, "kernel", "kernel.name")                  \
  X(input_smoothing_ratio, CSG, inputs, "smoothing_ratio", "", setup, yes, "h / dp",               \
    "kernel.h_over_dp")                                                                            \
  X(input_wall_model, CSG, inputs, "wall_model", "", setup, yes, "wall model", "boundary.model")   \
  X(input_wall_friction_angle_deg, CSG, inputs, "wall_friction_angle_deg", "deg", setup, yes,      \
    "wall friction angle", "boundary.friction_angle (coulomb walls; default phi)")                 \
  X(input_viscosity_alpha, CSG, inputs, "viscosity_alpha", "", setup, yes,                         \
    "artificial viscosity alpha", "viscosity.alpha (Monaghan)")                                    \
  X(input_viscosity_beta, CSG, inputs, "viscosity_beta", "", setup, yes,                           \
    "artificial viscosity beta", "viscosity.beta (Monaghan)")                                      \
  X(input_density_model, CSG, inputs, "density_model", "", setup, yes, "density model",            \
    "density.model")                                                                               \
  X(input_integrator, CSG, inputs, "integrator", "", setup, yes, "integrator", "time.integrator")  \
  X(input_cfl, CSG, inputs, "cfl", "", setup, yes, "CFL number", "time.cfl")                       \
  X(input_list_skin, CSG, inputs, "list_skin", "", setup, yes, "neighbour-list skin",              \
    "time.list_skin (a fraction of the kernel support)")                                           \
  X(input_end_time_s, CSG, inputs, "end_time_s", "s", setup, yes, "end time", "time.end")          \
  X(input_output_interval_s, CSG, inputs, "output_interval_s", "s", setup, yes, "frame interval",  \
    "time.output_interval")                                                                        \
  X(input_load_interval_s, CSG, inputs, "load_interval_s", "s", setup, yes, "load interval",       \
    "time.load_interval (loads.csv)")                                                              \
  X(obstacle_vacuum_area_m2, S, obstacles, "vacuum_area_m2", "m^2", metric, yes,                   \
    "vacuum area in the lee",                                                                      \
    "area of the particle-free wake behind the obstacle (vacuum_definition)")                      \
  X(obstacle_vacuum_length_m, S, obstacles, "vacuum_length_m", "m", metric, yes, "vacuum length",  \
    "downslope length of the wake (vacuum_definition)")                                            \
  X(obstacle_vacuum_regions, S, obstacles, "vacuum_regions", "", metric, no, "vacuum regions",     \
    "1 where a wake was found, else 0")                                                            \
  X(obstacle_vacuum_open, S, obstacles, "vacuum_open", "", metric, no, "vacuum open",              \
    "the wake reaches the flow's front instead of closing behind it")                              \
  X(obstacle_shock_factor, S, obstacles, "shock_factor", "", setup, no, "shock factor",            \
    "post.shock_factor")                                                                           \
  X(obstacle_standoff_m, S, obstacles, "standoff_m", "m", metric, yes, "bow shock stand-off",      \
    "distance of the bow shock ahead of the front face (standoff_definition)")                     \
  X(obstacle_upstream_window_s_m, S, obstacles, "upstream_window_s_m", "m", setup, no,             \
    "upstream window", "s range of the upstream window")                                           \
  X(obstacle_upstream_depth_m, S, obstacles, "upstream_depth_m", "m", metric, yes,                 \
    "upstream depth", "mean flow depth in the upstream window (upstream_definition)")              \
  X(obstacle_upstream_speed_m_s, S, obstacles, "upstream_speed_m_s", "m/s", metric, yes,           \
    "upstream speed",                                                                              \
    "mass-weighted mean sand speed in the upstream window (upstream_definition)")                  \
  X(obstacle_froude_number, S, obstacles, "froude_number", "", metric, yes,                        \
    "upstream Froude number",                                                                      \
    "u / sqrt(|g| cos(theta) h) of the upstream flow (upstream_definition)")                       \
  X(obstacle_force_N, S, obstacles, "force_N", "N", metric, no, "force",                           \
    "F at the snapshot frame, world frame (force_definition)")                                     \
  X(obstacle_force_downslope_N, S, obstacles, "force_downslope_N", "N", metric, no,                \
    "force downslope", "F . flow_direction at the snapshot frame")                                 \
  X(obstacle_force_normal_N, S, obstacles, "force_normal_N", "N", metric, no,                      \
    "force normal to the slope", "F . slope_normal at the snapshot frame")                         \
  X(obstacle_vacuum_area_scaled, S, obstacles, "vacuum_area_scaled", "", metric, no,               \
    "vacuum area / D^2", "vacuum_area_m2 / D^2")                                                   \
  X(obstacle_vacuum_length_scaled, S, obstacles, "vacuum_length_scaled", "", metric, no,           \
    "vacuum length / D", "vacuum_length_m / D")                                                    \
  X(obstacle_standoff_scaled, S, obstacles, "standoff_scaled", "", metric, no, "stand-off / D",    \
    "standoff_m / D")                                                                              \
  X(obstacle_upstream_depth_scaled, S, obstacles, "upstream_depth_scaled", "", metric, no,         \
    "upstream depth / D", "upstream_depth_m / D")                                                  \
  X(obstacle_upstream_speed_scaled, S, obstacles, "upstream_speed_scaled", "", metric, no,         \
    "upstream speed / sqrt(g D)", "upstream_speed_m_s / sqrt(|g| D)")                              \
  /* front.csv */                                                                                  \
  X(front_time_s, CS, front_csv, "time_s", "s", column, no, "time", "the frame's time")            \
  X(front_radius_m, C, front_csv, "front_radius_m", "m", column, no, "front radius (99.5 % mass)", \
    "front_definition, each frame")                                                                \
  X(front_scaled_runout, C, front_csv, "scaled_runout", "", column, no, "(R - R_i) / R_i",         \
    "the front radius R scaled as the runout")                                                     \
  X(front_speed_p99_m_s, CS, front_csv, "speed_p99_m_s", "m/s", column, no,                        \
    "99th-percentile sand speed", "the speed that 99 % of the sand mass does not exceed (rest)")   \
  X(front_m, S, front_csv, "front_m", "m", column, no, "front (99.5 % of the sand mass)",          \
    "front_definition, each frame: distance downslope from the origin")                            \
  X(front_moving_m, S, front_csv, "front_moving_m", "m", column, no, "front of the moving sand",   \
    "moving_front_definition; empty where no sand moves")                                          \
  X(front_moving_mass_fraction, S, front_csv, "moving_mass_fraction", "fraction", column, no,      \
    "moving sand", "mass of the sand faster than the rest speed / all sand")                       \
  X(front_time_scaled, S, front_csv, "time_scaled", "", column, no, "time / sqrt(D/g)",            \
    "(time_s - first frame) / sqrt(D / |g|); with post.scaled_by only")                            \
  X(front_scaled, S, front_csv, "front_scaled", "", column, no, "front / D",                       \
    "front_m / D; with post.scaled_by only")                                                       \
  /* profile.csv */                                                                                \
  X(profile_radius_m, C, profile_csv, "radius_m", "m", column, no, "radius",                       \
    "centre of the annulus, from the axis")                                                        \
  X(profile_height_m, C, profile_csv, "height_m", "m", column, no, "height", "profile_definition") \
  /* height_map.csv */                                                                             \
  X(map_s_m, S, height_map_csv, "s_m", "m", column, no, "s, downslope", "cell centre downslope")   \
  X(map_t_m, S, height_map_csv, "t_m", "m", column, no, "t, across the slope",                     \
    "cell centre across the slope")                                                                \
  X(map_x_m, S, height_map_csv, "x_m", "m", column, no, "x", "the cell centre on the surface")     \
  X(map_y_m, S, height_map_csv, "y_m", "m", column, no, "y", "the cell centre on the surface")     \
  X(map_z_m, S, height_map_csv, "z_m", "m", column, no, "z", "the cell centre on the surface")     \
  X(map_height_m, S, height_map_csv, "height_m", "m", column, no,                                  \
    "deposit height normal to the slope", "height_map_definition, last frame")                     \
  X(map_sand_particles, S, height_map_csv, "sand_particles", "", column, no, "sand particles",     \
    "sand particle centres in the cell")                                                           \
  X(map_obstacle, S, height_map_csv, "obstacle", "", column, no, "obstacle",                       \
    "the wall name of the cell's footprint, or empty")                                             \
  /* section_NAME.csv */                                                                           \
  X(section_t_m, S, section_csv, "t_m", "m", column, no, "t, across the slope",                    \
    "cell centre across the slope")                                                                \
  X(section_height_m, S, section_csv, "height_m", "m", column, no, "height normal to the slope",   \
    "section_definition")                                                                          \
  X(section_t_scaled, S, section_csv, "t_scaled", "", column, no, "t / D", "t_m / D")              \
  X(section_height_scaled, S, section_csv, "height_scaled", "", column, no, "height / D",          \
    "height_m / D")                                                                                \
  /* obstacles.csv: one row per frame and obstacle */                                              \
  X(obstacles_time_s, S, obstacles_csv, "time_s", "s", column, no, "time", "the frame's time")     \
  X(obstacles_obstacle, S, obstacles_csv, "obstacle", "", column, no, "obstacle", "its name")      \
  X(obstacles_vacuum_area_m2, S, obstacles_csv, "vacuum_area_m2", "m^2", column, no,               \
    "vacuum area", "vacuum_definition")                                                            \
  X(obstacles_vacuum_length_m, S, obstacles_csv, "vacuum_length_m", "m", column, no,               \
    "vacuum length", "vacuum_definition")                                                          \
  X(obstacles_vacuum_regions, S, obstacles_csv, "vacuum_regions", "", column, no,                  \
    "vacuum regions", "1 where a wake was found")                                                  \
  X(obstacles_standoff_m, S, obstacles_csv, "standoff_m", "m", column, no, "stand-off",            \
    "standoff_definition; empty without a shock")                                                  \
  X(obstacles_upstream_depth_m, S, obstacles_csv, "upstream_depth_m", "m", column, no,             \
    "upstream depth", "upstream_definition")                                                       \
  X(obstacles_upstream_speed_m_s, S, obstacles_csv, "upstream_speed_m_s", "m/s", column, no,       \
    "upstream speed", "upstream_definition")                                                       \
  X(obstacles_froude_number, S, obstacles_csv, "froude_number", "", column, no, "Froude number",   \
    "upstream_definition")                                                                         \
  X(obstacles_force_x_N, S, obstacles_csv, "force_x_N", "N", column, no, "force x", "F, world x")  \
  X(obstacles_force_y_N, S, obstacles_csv, "force_y_N", "N", column, no, "force y", "F, world y")  \
  X(obstacles_force_z_N, S, obstacles_csv, "force_z_N", "N", column, no, "force z", "F, world z")  \
  X(obstacles_force_downslope_N, S, obstacles_csv, "force_downslope_N", "N", column, no,           \
    "force downslope", "F . flow_direction")                                                       \
  X(obstacles_force_normal_N, S, obstacles_csv, "force_normal_N", "N", column, no,                 \
    "force normal to the slope", "F . slope_normal")                                               \
  X(obstacles_peak_pressure_Pa, S, obstacles_csv, "peak_pressure_Pa", "Pa", column, no,            \
    "peak pressure on the obstacle", "max p over the obstacle's particles")                        \
  X(obstacles_vacuum_open, S, obstacles_csv, "vacuum_open", "", column, no, "vacuum open",         \
    "1 where the wake reaches the flow's front")                                                   \
  X(obstacles_flow_depth_m, S, obstacles_csv, "flow_depth_m", "m", column, no,                     \
    "flow depth at the face", "overtopping_definition")                                            \
  X(obstacles_mass_above_top_kg, S, obstacles_csv, "mass_above_top_kg", "kg", column, no,          \
    "sand above the top", "overtopping_definition")                                                \
  X(obstacles_face_pressure_Pa, S, obstacles_csv, "face_pressure_Pa", "Pa", column, no,            \
    "highest face-patch pressure",                                                                 \
    "max over the upstream face's patches (face_pressure_definition); empty without wall_force")   \
  /* views.csv: the particles of the frames shown from above */                                    \
  X(views_time_s, S, views_csv, "time_s", "s", column, no, "time", "the frame's time")             \
  X(views_s_m, S, views_csv, "s_m", "m", column, no, "s, downslope", "downslope from the origin")  \
  X(views_t_m, S, views_csv, "t_m", "m", column, no, "t, across", "across the slope")              \
  X(views_h_m, S, views_csv, "h_m", "m", column, no, "height above the surface",                   \
    "normal to the surface")                                                                       \
  X(views_speed_m_s, S, views_csv, "speed_m_s", "m/s", column, no, "speed", "sand speed; 0 walls") \
  X(views_particle, S, views_csv, "particle", "", column, no, "particle",                          \
    "sand, or the obstacle's name")                                                                \
  /* motion.csv (generic): one row per frame */                                                    \
  X(motion_time_s, G, motion_csv, "time_s", "s", column, no, "time", "the frame's time")           \
  X(motion_sand_mass_kg, G, motion_csv, "sand_mass_kg", "kg", column, no, "sand mass",             \
    "sand present in the frame")                                                                   \
  X(motion_centre_x_m, G, motion_csv, "centre_x_m", "m", column, no, "centre of mass x",           \
    "centre_of_mass_definition")                                                                   \
  X(motion_centre_y_m, G, motion_csv, "centre_y_m", "m", column, no, "centre of mass y",           \
    "centre_of_mass_definition")                                                                   \
  X(motion_centre_z_m, G, motion_csv, "centre_z_m", "m", column, no, "centre of mass z",           \
    "centre_of_mass_definition")                                                                   \
  X(motion_travel_m, G, motion_csv, "travel_m", "m", column, no, "centre of mass travel",          \
    "|centre - first frame's centre|")                                                             \
  X(motion_drop_m, G, motion_csv, "drop_m", "m", column, no, "centre of mass drop",                \
    "(centre - first frame's centre) along gravity")                                               \
  X(motion_spread_m, G, motion_csv, "spread_m", "m", column, no, "spread", "spread_definition")    \
  X(motion_max_speed_m_s, G, motion_csv, "max_speed_m_s", "m/s", column, no, "top sand speed",     \
    "max sand speed in the frame")                                                                 \
  X(motion_mean_speed_m_s, G, motion_csv, "mean_speed_m_s", "m/s", column, no, "mean sand speed",  \
    "mass-weighted")                                                                               \
  X(motion_moving_mass_fraction, G, motion_csv, "moving_mass_fraction", "fraction", column, no,    \
    "moving sand", "mass faster than rest_speed_m_s / sand present")                               \
  X(motion_speed_p99_m_s, G, motion_csv, "speed_p99_m_s", "m/s", column, no,                       \
    "99th-percentile sand speed", "the speed that 99 % of the sand mass does not exceed (rest)")   \
  /* obstacle_loads.csv: one row per loads.csv row and obstacle */                                 \
  X(loads_time_s, S, obstacle_loads_csv, "time_s", "s", column, no, "time",                        \
    "end of the row's interval")                                                                   \
  X(loads_obstacle, S, obstacle_loads_csv, "obstacle", "", column, no, "obstacle", "its name")     \
  X(loads_force_x_N, S, obstacle_loads_csv, "force_x_N", "N", column, no, "force x",               \
    "F, world x: the mean over the interval")                                                      \
  X(loads_force_y_N, S, obstacle_loads_csv, "force_y_N", "N", column, no, "force y", "F, world y") \
  X(loads_force_z_N, S, obstacle_loads_csv, "force_z_N", "N", column, no, "force z", "F, world z") \
  X(loads_force_downslope_N, S, obstacle_loads_csv, "force_downslope_N", "N", column, no,          \
    "force downslope", "F . flow_direction")                                                       \
  X(loads_force_normal_N, S, obstacle_loads_csv, "force_normal_N", "N", column, no,                \
    "force normal to the slope", "F . slope_normal")                                               \
  X(loads_force_magnitude_N, S, obstacle_loads_csv, "force_magnitude_N", "N", column, no, "force", \
    "|F|")                                                                                         \
  X(loads_mean_face_pressure_Pa, S, obstacle_loads_csv, "mean_face_pressure_Pa", "Pa", column, no, \
    "mean pressure on the face",                                                                   \
    "force_downslope_N / frontal_area_m2; empty without the face map")                             \
  /* face_pressure.csv: the face map of each obstacle at face_pressure_time_s */                   \
  X(face_obstacle, S, face_pressure_csv, "obstacle", "", column, no, "obstacle", "its name")       \
  X(face_time_s, S, face_pressure_csv, "time_s", "s", column, no, "time", "the frame's time")      \
  X(face_t_m, S, face_pressure_csv, "t_m", "m", column, no, "t, across the slope", "patch centre") \
  X(face_h_m, S, face_pressure_csv, "h_m", "m", column, no, "height above the surface",            \
    "patch centre")                                                                                \
  X(face_pressure_Pa, S, face_pressure_csv, "pressure_Pa", "Pa", column, no,                       \
    "pressure on the upstream face", "face_pressure_definition")                                   \
  /* snapshots.csv: the particles of the frames in flow.png */                                     \
  X(snapshot_snapshot, CS, snapshots_csv, "snapshot", "", column, no, "frame",                     \
    "first, peak_load (nearest the largest peak force of the obstacles) or last")                  \
  X(snapshot_time_s, CS, snapshots_csv, "time_s", "s", column, no, "time", "the frame's time")     \
  X(snapshot_x_m, C, snapshots_csv, "x_m", "m", column, no, "x", "world x")                        \
  X(snapshot_y_m, C, snapshots_csv, "y_m", "m", column, no, "y", "world y")                        \
  X(snapshot_z_m, C, snapshots_csv, "z_m", "m", column, no, "z", "world z")                        \
  X(snapshot_s_m, S, snapshots_csv, "s_m", "m", column, no, "s, downslope",                        \
    "downslope from the origin")                                                                   \
  X(snapshot_t_m, S, snapshots_csv, "t_m", "m", column, no, "t, across", "across the slope")       \
  X(snapshot_n_m, S, snapshots_csv, "n_m", "m", column, no, "n, along the slope normal",           \
    "distance from the origin along post.slope_normal (not the height above a kinked surface)")    \
  X(snapshot_speed_m_s, CS, snapshots_csv, "speed_m_s", "m/s", column, no, "speed",                \
    "sand speed; 0 for walls")                                                                     \
  X(snapshot_particle, S, snapshots_csv, "particle", "", column, no, "particle",                   \
    "sand, or the obstacle's name")
