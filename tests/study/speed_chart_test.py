#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""scripts/speed_chart on a made-up study of five runs whose answers are known:

  run  time  runout error  height error
  a    1 s   -20 %         -30 %
  b    2 s   -8 %          +4 %
  c    3 s   -9 %          -2 %      (slower and no closer on the runout than b: off its front)
  d    5 s   +3 %          -12 %
  e    8 s   +1 %          +1 %
  f    -     (failed: left out, and named)

Runout: Pareto front a, b, d, e; fastest within 5 % d, within 10 % b. Height: front a, b, c,
e; within 5 % b. Both at once: within 5 % e, within 10 % b. Exit 0 when the script writes
just that, 1 otherwise.
  speed_chart_test.py SCRIPT WORK
"""
import csv
import json
import os
import subprocess
import sys

script, work = sys.argv[1], sys.argv[2]
study = os.path.join(work, "study")
os.makedirs(study, exist_ok=True)
runs = [("a", 1, -0.20, -0.30), ("b", 2, -0.08, 0.04), ("c", 3, -0.09, -0.02),
        ("d", 5, 0.03, -0.12), ("e", 8, 0.01, 0.01)]
with open(os.path.join(study, "table.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["run", "design", "sample", "state", "stage", "exit_code", "guard", "dp_m",
                "runout_relative_error", "deposit_height_relative_error"])
    for k, (run, _, e1, e2) in enumerate(runs):
        w.writerow([run, k, 0, "complete", "", "", "", 0.01 * (k + 1), e1, e2])
    w.writerow(["f", 5, 0, "failed", "run", 12, "time-step collapse", 0.06, "", ""])
with open(os.path.join(study, "times.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["run", "sphprep_s", "sphrun_s", "sphpost_s"])
    for run, t, _, _ in runs:
        w.writerow([run, 0.1, t, 0.2])
    w.writerow(["f", 0.1, 0.5, ""])
with open(os.path.join(study, "study.json"), "w") as f:
    json.dump({"parameters": [{"column": "dp_m", "name": "dp"}]}, f)
out = os.path.join(work, "chart")
subprocess.run(["/usr/bin/python3", script, study, "-o", out], check=True)
md = open(os.path.join(out, "speed_chart.md")).read()
sections = md.split("## ")
def section(title):
    return next(s for s in sections if s.startswith(title))
def front(title):
    return [line.split("|")[1].strip() for line in section(title).splitlines()
            if line.startswith("| ") and not line.startswith("| run")]
ok = True
def expect(what, got, want):
    global ok
    print(f"{what}: {got} (want {want})")
    ok &= got == want
expect("runout front", front("runout_relative_error"), ["a", "b", "d", "e"])
expect("height front", front("deposit_height_relative_error"), ["a", "b", "c", "e"])
for title, tol, run in (("runout_relative_error", "5%", "d"), ("runout_relative_error", "10%", "b"),
                        ("deposit_height_relative_error", "5%", "b"),
                        ("every metric", "5%", "e"), ("every metric", "10%", "b")):
    line = next(l for l in section(title).splitlines() if l.startswith(f"- fastest within {tol}:"))
    expect(f"{title} within {tol}", line.split(":")[1].split()[0], run)
expect("left out", "Left out (not complete): f (failed, time-step collapse)" in md, True)
expect("points", len(list(csv.DictReader(open(os.path.join(out, "points.csv"))))), 5)
expect("chart written", os.path.getsize(os.path.join(out, "speed_chart.png")) > 1000, True)
sys.exit(0 if ok else 1)
