#!/usr/bin/env bash
# A quarter of a symmetric scene against the whole (issue 18's test of symmetry planes): the
# a = 0.9 column at dp 20 mm to 1 s, whole and as its quarter x, y > 0 (symmetry: keep +x,
# keep +y: the solver's mirror images, sphpost's whole scene), through sphprep, sphrun and
# sphpost. Issue 18 asks the quarter's runout and deposit height within 2 % of the whole's;
# the mirror is exact (measured: 1e-11), so they must agree within 1e-6 (images made only one
# list radius deep, too few for the walls' sums, were 1e-5 off at dp 10 mm), the stop time
# within one frame and the sand mass to rounding.
#   symmetry.sh BIN_DIR WHOLE_CASE QUARTER_CASE WORK
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail
bin=$1 whole_case=$2 quarter_case=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
for part in whole quarter; do
  case_file=$whole_case
  [[ $part == quarter ]] && case_file=$quarter_case
  "$bin/sphprep" "$case_file" -o "$work/$part" --set dp=0.02 --set time.end=1.0 -q
  "$bin/sphrun" "$work/$part/scene.h5" -o "$work/$part/frames" --threads 1 -q
  "$bin/sphpost" "$work/$part/frames" -o "$work/$part/post" --no-plots --quiet || true
done
/usr/bin/python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
whole, quarter = (json.load(open(f"{work}/{p}/post/report.json")) for p in ("whole", "quarter"))
ok = True
for key, tol in (("runout_m", 1e-6), ("deposit_height_m", 1e-6), ("total_sand_mass_kg", 1e-9)):
    a, b = whole[key], quarter[key]
    rel = abs(b - a) / abs(a)
    print(f"{key}: whole {a:.6g}, quarter {b:.6g}, relative difference {rel:.2e} (within {tol:g})")
    ok &= rel <= tol
a, b = whole["stop_time_s"], quarter["stop_time_s"]
print(f"stop_time_s: whole {a}, quarter {b} (within one frame, 0.02 s)")
ok &= a is not None and b is not None and abs(a - b) <= 0.02 + 1e-9
print("sand particles simulated: the quarter's report counts the whole scene:", quarter["particles_sand"])
sys.exit(0 if ok else 1)
PY
