#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Checks a finished wedge_tiny study against what its runs wrote, read here independently.

    check_table.py STUDY_DIR

- every run is complete, and each table.csv cell of a metric is the value of the run's own
  report.json (top-level keys, obstacles[] as NAME.key, peak_force_N as the largest obstacle
  peak) or meshes.json (volumes), exactly (the text reads back to the same double);
- the structure's volume is the closed form of the geometry the parameters describe:
  the wedge a tetrahedron W L H / 6 with L = (W/2) / tan(half angle) (wedge.geo), the
  building a box W_b L_b H_b (building.geo): the .geo numbers reached gmsh;
- the uncertain friction angle: the same two samples in both designs, one in each half of
  its 34-42 deg spread (a Latin hypercube of two), and each run's case (the text sphprep
  stored in scene.h5, copied to case.yaml) carries the run's --set lines;
- designs.csv: with two samples the median is their mean, the band their range;
- geometry_resolved and prep_warnings are what each run's sphprep wrote to prep.json;
- times.csv holds each run's wall time per program, as its status.json has them.
"""
import csv
import json
import math
import os
import sys

d = sys.argv[1]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


rows = list(csv.DictReader(open(os.path.join(d, "table.csv"))))
check(len(rows) == 4, f"4 runs in table.csv, found {len(rows)}")
params = ("run", "design", "sample", "state", "stage", "exit_code", "guard", "flank_angle_deg",
          "phi_deg", "geometry_resolved", "prep_warnings")
W, H, W_b, L_b, H_b = 0.12, 0.05, 0.12, 0.08, 0.05  # wedge.geo and building.geo defaults


def expected(report, meshes, column):
    if column == "structure_volume_m3":
        return meshes["structure_volume_m3"]
    if column.endswith(".volume_m3"):
        return next(p["volume_m3"] for p in meshes["parts"] if p["name"] == column[:-10])
    if column in ("peak_force_N", "peak_pressure_Pa"):
        return max(o[column] for o in report["obstacles"])
    if "." in column:
        name, key = column.split(".", 1)
        return next(o[key] for o in report["obstacles"] if o["name"] == name)
    return report[column]


def same(cell, value):
    if value is None:
        return cell == ""
    if isinstance(value, bool):
        return cell == ("true" if value else "false")
    return float(cell) == value


samples = {}
for row in rows:
    run = row["run"]
    check(row["state"] == "complete", f"{run}: state {row['state']}")
    rd = os.path.join(d, "runs", run)
    report = json.load(open(os.path.join(rd, "report", "report.json")))
    meshes = json.load(open(os.path.join(rd, "meshes", "meshes.json")))
    for column, cell in row.items():
        if column in params:
            continue
        check(same(cell, expected(report, meshes, column)),
              f"{run}: {column} = {cell!r} in the table, {expected(report, meshes, column)!r} "
              "in the run's files")
    # What sphprep said (RUN/prep.json): the wedge and the building are one piece each and
    # each stays a body at the test's dp, so the geometry is resolved.
    prep = json.load(open(os.path.join(rd, "prep.json")))
    check(row["geometry_resolved"] == ("true" if prep["geometry_resolved"] else "false"),
          f"{run}: geometry_resolved {row['geometry_resolved']!r}, prep.json "
          f"{prep['geometry_resolved']}")
    check(prep["geometry_resolved"], f"{run}: sphprep found the wedge or building not resolved")
    check(row["prep_warnings"] == str(len(prep["warnings"])),
          f"{run}: prep_warnings {row['prep_warnings']!r}, prep.json has {len(prep['warnings'])}")
    solids = [part for part in prep["parts"] if part["name"] in ("wedge", "building")]
    check(len(solids) == 2, f"{run}: prep.json lists {len(solids)} of the wedge and building")
    for part in solids:
        check(part.get("mesh_pieces") == 1 and part.get("bodies") == 1,
              f"{run}: {part['name']} is {part.get('mesh_pieces')} pieces, "
              f"{part.get('bodies')} bodies")
    half = math.radians(float(row["flank_angle_deg"]))
    wedge = W * (0.5 * W / math.tan(half)) * H / 6
    building = W_b * L_b * H_b
    v = float(row["structure_volume_m3"])
    check(abs(v - (wedge + building)) <= 1e-9 * (wedge + building),
          f"{run}: structure volume {v} against W L H / 6 + W_b L_b H_b = {wedge + building}")
    check(abs(float(row["wedge.volume_m3"]) - wedge) <= 1e-9 * wedge,
          f"{run}: wedge volume {row['wedge.volume_m3']} against {wedge}")
    case = open(os.path.join(rd, "case.yaml")).read()
    angle = row["flank_angle_deg"]
    for line in (f"# --set material.phi={row['phi_deg']} deg",
                 f"# --set walls.wedge.geo_parameters.half_ang={angle} deg",
                 f"# --set walls.building.geo_parameters.half_ang={angle} deg"):
        check(line in case, f"{run}: case.yaml lacks '{line}'")
    samples.setdefault(row["design"], []).append(float(row["phi_deg"]))

check(len(set(tuple(v) for v in samples.values())) == 1,
      f"the designs got different samples of phi: {samples}")
phis = sorted(next(iter(samples.values())))
check(34 <= phis[0] < 38 <= phis[1] < 42, f"phi samples {phis}: not one in each half of 34-42")

designs = list(csv.DictReader(open(os.path.join(d, "designs.csv"))))
check(len(designs) == 2, "2 designs in designs.csv")
for dz in designs:
    mine = [float(r["peak_force_N"]) for r in rows if r["design"] == dz["design"]]
    check(float(dz["peak_force_N_median"]) == 0.5 * (mine[0] + mine[1]),
          f"design {dz['design']}: median {dz['peak_force_N_median']} is not the mean of {mine}")
    check(float(dz["peak_force_N_low"]) == min(mine) and float(dz["peak_force_N_high"]) == max(mine),
          f"design {dz['design']}: band [{dz['peak_force_N_low']}, {dz['peak_force_N_high']}]")
    check(dz["geometry_resolved"] == "true", f"design {dz['design']}: geometry not resolved")

# times.csv: a row per run, in the table's order, with each program's wall time from the run's
# status.json (positive for a complete run).
times = list(csv.DictReader(open(os.path.join(d, "times.csv"))))
check([t["run"] for t in times] == [r["run"] for r in rows], "times.csv lists the table's runs")
for t in times:
    status = json.load(open(os.path.join(d, "runs", t["run"], "status.json")))
    for stage, column in (("prep", "sphprep_s"), ("run", "sphrun_s"), ("post", "sphpost_s")):
        check(t[column] != "" and float(t[column]) > 0 and
              same(t[column], status["seconds"][stage]),
              f"{t['run']}: times.csv {column} {t[column]} is not status.json's {stage}")

for f in failures:
    print("FAILED:", f)
print(f"check_table: {len(rows)} runs, {len(rows[0]) if rows else 0} columns checked against "
      "the runs' report.json and meshes.json" + ("" if failures else ": all equal"))
sys.exit(1 if failures else 0)
