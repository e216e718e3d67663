#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""scripts/stability_map on a made-up study whose classes are known: one kernel, cfl 0.2, 0.5,
1.0 for two integrators, runout and at_rest as written below.

  pc: 0.2 at rest 0.200 m; 0.5 at rest 0.203 m (+1.5 %: stable); 1.0 not at rest
  lf: 0.2 at rest 0.200 m; 0.5 at rest 0.210 m (+5 %: moved); 1.0 failed, time-step collapse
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
runs = [("pc2", "0.2", "pc", "complete", "", "0.200", "true"),
        ("pc5", "0.5", "pc", "complete", "", "0.203", "true"),
        ("pc10", "1.0", "pc", "complete", "", "0.190", "false"),
        ("lf2", "0.2", "lf", "complete", "", "0.200", "true"),
        ("lf5", "0.5", "lf", "complete", "", "0.210", "true"),
        ("lf10", "1.0", "lf", "failed", "time-step collapse", "", "")]
with open(os.path.join(study, "table.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["run", "design", "sample", "state", "stage", "exit_code", "guard", "cfl",
                "integrator", "kernel", "runout_m", "at_rest"])
    for k, (run, cfl, integ, state, guard, runout, rest) in enumerate(runs):
        w.writerow([run, k, 0, state, "run" if guard else "", 12 if guard else "", guard, cfl,
                    integ, "cubic_spline", runout, rest])
with open(os.path.join(study, "study.json"), "w") as f:
    json.dump({"parameters": [{"column": "cfl"}, {"column": "integrator"}, {"column": "kernel"}]}, f)
out = os.path.join(work, "map")
subprocess.run(["/usr/bin/python3", script, study, "-o", out], check=True)
got = {r["run"]: r["class"] for r in csv.DictReader(open(os.path.join(out, "classes.csv")))}
want = {"pc2": "stable", "pc5": "stable", "pc10": "not at rest", "lf2": "stable",
        "lf5": "moved", "lf10": "guard"}
print("classes:", got)
md = open(os.path.join(out, "stability_map.md")).read()
ok = got == want and "guard: time-step collapse" in md and "moved (+5.0%)" in md
ok &= os.path.getsize(os.path.join(out, "stability_map.png")) > 1000
sys.exit(0 if ok else 1)
