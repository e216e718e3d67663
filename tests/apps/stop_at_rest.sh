#!/usr/bin/env bash
# time.stop_at_rest (issue 18: a deposit at rest is not stepped to time.end): the a = 0.9
# column at dp 20 mm to 1 s, once to the end and once with stop_at_rest. The second must stop
# at the first frame where sphpost's rest rule holds (the 99th-percentile sand speed below
# guards.rest_speed for time.rest_hold, 0.1 s), before 1 s; sphpost must find the deposit at
# rest there with the same stop time as the whole run, and the runout and deposit height of
# the whole run within 0.2 % (a deposit at rest creeps: measured 1e-6 and 7e-4 at dp 10 mm).
#   stop_at_rest.sh BIN_DIR CASE WORK
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail
bin=$1 case_file=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
for run in to_end stopped; do
  extra=(--set time.stop_at_rest=false)
  [[ $run == stopped ]] && extra=(--set time.stop_at_rest=true)
  "$bin/sphprep" "$case_file" -o "$work/$run" --set dp=0.02 --set time.end=1.0 "${extra[@]}" -q
  "$bin/sphrun" "$work/$run/scene.h5" -o "$work/$run/frames" --threads 1 2>&1 | tee "$work/$run/run.log" | grep -E "at rest|done:" || true
  "$bin/sphpost" "$work/$run/frames" -o "$work/$run/post" --no-plots --quiet || true
done
grep -q "(time.stop_at_rest)" "$work/stopped/run.log" || { echo "stop_at_rest: sphrun did not say it stopped at rest" >&2; exit 1; }
/usr/bin/python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
end, stopped = (json.load(open(f"{work}/{r}/post/report.json")) for r in ("to_end", "stopped"))
ok = True
last = stopped["last_frame_time_s"]
print(f"last frame: {last} s (to the end: {end['last_frame_time_s']} s); at rest: {stopped['at_rest']}")
ok &= last < end["last_frame_time_s"] - 0.05 and stopped["at_rest"] is True
ok &= stopped["stop_time_s"] == end["stop_time_s"]
print(f"stop time: {stopped['stop_time_s']} against {end['stop_time_s']} s")
for key in ("runout_m", "deposit_height_m"):
    rel = abs(stopped[key] - end[key]) / end[key]
    print(f"{key}: {stopped[key]:.6g} against {end[key]:.6g}, relative {rel:.1e} (within 2e-3)")
    ok &= rel <= 2e-3
sys.exit(0 if ok else 1)
PY
