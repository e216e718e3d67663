#!/usr/bin/env bash
# column_collapse.sh BIN_DIR CASE WORK DP TOLERANCE
# Runs the a = 0.9 column collapse at spacing DP (m) and asserts that the final runout
# (sphpost's 99.5 %-mass front) is within TOLERANCE (relative) of Lube et al. (2004):
# (R_inf - R_i)/R_i = 1.24 a. Also asserts that the front settled (a runout read off a
# moving front would be a lower bound, not a result).
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail
bin=$1 case_file=$2 work=$3 dp=$4 tol=$5
rm -rf "$work"
mkdir -p "$work"
"$bin/sphprep" "$case_file" --set dp="$dp" -o "$work" -q
"$bin/sphrun" "$work/scene.h5" -o "$work/frames" -q
"$bin/sphpost" "$work/frames" -o "$work/report" --no-plots -q
/usr/bin/python3 - "$work/report/report.json" "$tol" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
tol = float(sys.argv[2])
err = r["runout_relative_error"]
print(f"runout {r['runout_m']:.4f} m, Lube et al. 2004 {r['runout_reference_m']:.4f} m, "
      f"relative error {100 * err:+.1f} % (tolerance {100 * tol:.0f} %); "
      f"deposit height {r['deposit_height_m']:.4f} m (reference {r['deposit_height_reference_m']:.4f} m), "
      f"stop time {r['stop_time_s']:.3f} s, front settled: {r['front_settled']}")
ok = abs(err) <= tol and r["front_settled"]
sys.exit(0 if ok else 1)
PY
