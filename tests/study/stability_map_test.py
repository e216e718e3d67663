#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""scripts/stability_map on a made-up study whose classes are known: one kernel, cfl 0.2, 0.5,
0.7, 1.0 for two integrators, runout, at_rest and the physics checks as written below.

  pc: 0.2 at rest 0.200 m; 0.5 at rest 0.203 m (+1.5 %: stable); 0.7 not at rest with energy
      gained 3 % (energy gained outranks not at rest); 1.0 not at rest
  lf: 0.2 at rest 0.200 m; 0.5 at rest 0.210 m (+5 %: moved) with 3 close pairs (clumping);
      0.7 not run; 1.0 failed, time-step collapse
  stability_map_test.py SCRIPT WORK     (exit 0 when the classes are those, 1 otherwise)
"""
import csv
import json
import os
import subprocess
import sys

script, work = sys.argv[1], sys.argv[2]
study = os.path.join(work, "study")
os.makedirs(study, exist_ok=True)
runs = [("pc2", "0.2", "pc", "complete", "", "0.200", "true", "", "0", "0"),
        ("pc5", "0.5", "pc", "complete", "", "0.203", "true", "", "0.001", "0"),
        ("pc7", "0.7", "pc", "complete", "", "0.250", "false", "energy gained", "0.03", "0"),
        ("pc10", "1.0", "pc", "complete", "", "0.190", "false", "", "0", "0"),
        ("lf2", "0.2", "lf", "complete", "", "0.200", "true", "", "0", "0"),
        ("lf5", "0.5", "lf", "complete", "", "0.210", "true", "clumping", "0", "3"),
        ("lf10", "1.0", "lf", "failed", "time-step collapse", "", "", "", "", "")]
with open(os.path.join(study, "table.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["run", "design", "sample", "state", "stage", "exit_code", "guard", "cfl",
                "integrator", "kernel", "runout_m", "at_rest", "unphysical",
                "energy_gain_relative", "close_sand_pairs"])
    for k, (run, cfl, integ, state, guard, runout, rest, unphys, gain, pairs) in enumerate(runs):
        w.writerow([run, k, 0, state, "run" if guard else "", 12 if guard else "", guard, cfl,
                    integ, "cubic_spline", runout, rest, unphys, gain, pairs])
with open(os.path.join(study, "study.json"), "w") as f:
    json.dump({"parameters": [{"column": "cfl"}, {"column": "integrator"}, {"column": "kernel"}]}, f)
out = os.path.join(work, "map")
subprocess.run(["/usr/bin/python3", script, study, "-o", out], check=True)
got = {r["run"]: r["class"] for r in csv.DictReader(open(os.path.join(out, "classes.csv")))}
want = {"pc2": "stable", "pc5": "stable", "pc7": "energy gained", "pc10": "not at rest",
        "lf2": "stable", "lf5": "moved", "lf10": "guard"}
print("classes:", got)
md = open(os.path.join(out, "stability_map.md")).read()
ok = got == want and "guard: time-step collapse" in md and "moved (+5.0%), clumping 3" in md
ok &= "energy +3.0%" in md and "1 with clumping" in md
ok &= os.path.getsize(os.path.join(out, "stability_map.png")) > 1000
sys.exit(0 if ok else 1)
