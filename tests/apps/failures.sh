#!/usr/bin/env bash
# Output failures and damaged checkpoints (issue 5), on the a = 0.9 column at dp = 20 mm:
#   failures.sh BIN_DIR CASE_FILE WORK MODE
# MODE is one of
#   read_only_folder  the output folder (holding frames of an earlier run) is made read-only,
#                     then sphrun runs into it; and again read-only mid-run: exit 3, the
#                     message names the folder or the file, every frame already there stays
#                     byte-identical and readable (sphpost reads them all);
#   folder_removed    the output folder is deleted (rm -rf) mid-run: exit 3 within seconds
#                     (no crash, no hang), the message names the missing folder;
#   full_disk         a resumed run whose file size limit (RLIMIT_FSIZE through prlimit, with
#                     SIGXFSZ ignored, so a write fails with EFBIG as on a full disk) is below
#                     a frame's size: exit 3, the message names the frame file, the earlier
#                     frames and the checkpoint stay readable, and a --resume without the
#                     limit then finishes the run;
#   bad_checkpoint    a truncated and a bit-flipped checkpoint.h5 given to sphrun --resume:
#                     exit 2, the message names the checkpoint, and the frames are unchanged.
# As root, permission bits do not stop writes: sphrun then runs without CAP_DAC_OVERRIDE
# (setpriv), or the read-only test is skipped (exit 77) where that is not allowed.
# SPDX-License-Identifier: Apache-2.0
set -uo pipefail
bin=$1 case_file=$2 work=$3 mode=$4
fail() { echo "FAIL ($mode): $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
cleanup() { chmod -R u+w "$work" 2>/dev/null || true; }
trap cleanup EXIT
"$bin/sphprep" "$case_file" --set dp=0.02 --set time.end=0.1 --set time.output_interval=0.01 \
  -o "$work" -q || fail "sphprep failed"
scene=$work/scene.h5

# run [PREFIX...] -- ARGS: sphrun with stdout/stderr to $work/out, $work/err; sets $status.
run() {
  local prefix=()
  while [[ $1 != -- ]]; do prefix+=("$1"); shift; done
  shift
  "${prefix[@]}" "$bin/sphrun" "$scene" --threads 1 -q "$@" >"$work/out" 2>"$work/err"
  status=$?
  echo "sphrun $* -> exit $status: $(head -c 600 "$work/err")"
}
source "$(dirname "${BASH_SOURCE[0]}")/expect.sh"
# The frames of a folder must all read (sphpost reads every frame_*.h5 and checks them).
frames_readable() {
  "$bin/sphpost" "$1" -o "$work/post" --no-plots -q >"$work/post.log" 2>&1 ||
    { cat "$work/post.log" >&2; fail "the frames in $1 do not all read"; }
}
sums() { (cd "$1" && md5sum frame_*.h5 checkpoint.h5 2>/dev/null); }
# Waits (up to 120 s) until file $1 exists while process $2 runs.
wait_for() {
  for _ in $(seq 1 12000); do
    [[ -e $1 ]] && return 0
    kill -0 "$2" 2>/dev/null || return 1
    sleep 0.01
  done
  return 1
}
# Waits up to $2 seconds for process $1; kills it and fails on a hang.
wait_or_fail() {
  local pid=$1 limit=$2
  for _ in $(seq 1 $((limit * 10))); do
    kill -0 "$pid" 2>/dev/null || { wait "$pid"; status=$?; return 0; }
    sleep 0.1
  done
  kill -9 "$pid"
  fail "sphrun still running $limit s after the failure: it hangs"
}

unprivileged=()
if [[ $(id -u) == 0 ]]; then
  caps=(--bounding-set=-dac_override,-dac_read_search --inh-caps=-dac_override,-dac_read_search)
  unprivileged=(setpriv "${caps[@]}")
fi

case $mode in
  read_only_folder)
    if ((${#unprivileged[@]})) && ! "${unprivileged[@]}" true 2>/dev/null; then
      echo "skipped: root and setpriv cannot drop CAP_DAC_OVERRIDE here"
      exit 77
    fi
    out=$work/frames
    run -- -o "$out" --max-steps 40
    expect_status 0
    before=$(sums "$out")
    chmod a-w "$out"
    run "${unprivileged[@]}" -- -o "$out"
    expect_status 3
    expect_err "frames: the folder is not writable: Permission denied"
    expect_err "choose another output folder or fix its permissions"
    [[ $(sums "$out") == "$before" ]] || fail "the frames already written changed"
    frames_readable "$out"
    chmod u+w "$out"

    # Read-only while running: the next frame cannot be written.
    out=$work/frames_mid
    "${unprivileged[@]}" "$bin/sphrun" "$scene" -o "$out" --threads 1 -q >"$work/out" 2>"$work/err" &
    pid=$!
    wait_for "$out/frame_00002.h5" $pid || fail "the run ended before its third frame"
    chmod a-w "$out"
    before=$(sums "$out")
    wait_or_fail $pid 120
    echo "read-only mid-run -> exit $status: $(head -c 600 "$work/err")"
    expect_status 3
    expect_err "frames_mid/(frame_[0-9]{5}\\.h5|checkpoint\\.h5|frames\\.xdmf): .*Permission denied"
    # (A temporary created just before the chmod cannot be removed from a read-only folder.)
    [[ $(sums "$out") == "$before" ]] || fail "the frames already written changed"
    frames_readable "$out"
    ;;
  folder_removed)
    # A run far longer (200 s simulated) than the removal takes, on any machine speed: 2 s,
    # some 10 s of wall time when written, took under a second once the solver got faster,
    # and the run could end before the removal. It ends at the first write after it.
    "$bin/sphprep" "$case_file" --set dp=0.02 --set time.end=200 --set time.output_interval=0.01 \
      -o "$work/long" -q || fail "sphprep failed"
    out=$work/frames
    "$bin/sphrun" "$work/long/scene.h5" -o "$out" --threads 1 -q >"$work/out" 2>"$work/err" &
    pid=$!
    wait_for "$out/frame_00002.h5" $pid || fail "the run ended before its third frame"
    # rm -rf empties the folder, then removes it; a frame written in between makes the
    # rmdir fail ("Directory not empty") and the run rightly goes on. Remove until gone.
    for _ in $(seq 1 100); do
      rm -rf "$out" 2>/dev/null
      [[ -e $out ]] || break
      sleep 0.01
    done
    [[ ! -e $out ]] || fail "the output folder could not be removed while sphrun wrote to it"
    wait_or_fail $pid 120
    echo "folder removed mid-run -> exit $status: $(head -c 600 "$work/err")"
    expect_status 3
    # rm -rf empties the folder before removing it: the write that fails may find it gone
    # (the usual message) or still there but losing its files (the checkpoint's temporary
    # vanished under HDF5); either message names the folder.
    expect_err "frames(: the output folder does not exist \\(was it deleted while running\\?\\)|/checkpoint.h5: .*check the folder exists)"
    [[ ! -e $out ]] || fail "sphrun re-created the output folder"
    ;;
  full_disk)
    out=$work/frames
    run -- -o "$out" --max-steps 40
    expect_status 0
    before=$(sums "$out")
    size=$(stat -c %s "$out/frame_00000.h5")
    next=$(printf 'frame_%05d.h5' "$(ls "$out" | grep -c '^frame_')")
    # Ignored signals stay ignored across exec: a write past the limit fails with EFBIG.
    trap '' XFSZ
    run prlimit --fsize=$((size / 2)) -- -o "$out" --resume
    trap - XFSZ
    expect_status 3
    expect_err "frames/$next: .*File too large"
    expect_err "the previous file, if any, is unchanged"
    [[ $(sums "$out") == "$before" ]] || fail "the frames or the checkpoint already written changed"
    ! ls "$out" | grep -q '\.tmp\.' || fail "a temporary file was left behind"
    frames_readable "$out"
    run -- -o "$out" --resume
    expect_status 0
    frames_readable "$out"
    ;;
  bad_checkpoint)
    out=$work/frames
    run -- -o "$out" --max-steps 40
    expect_status 0
    cp "$out/checkpoint.h5" "$work/good_checkpoint.h5"
    size=$(stat -c %s "$out/checkpoint.h5")
    before=$(cd "$out" && md5sum frame_*.h5)

    truncate -s $((size / 2)) "$out/checkpoint.h5"
    run -- -o "$out" --resume
    expect_status 2
    expect_err "frames/checkpoint\\.h5: not an HDF5 file or truncated"
    expect_err "re-create it"
    expect_err "run without --resume to start over"

    # One bit flipped in the particle data (the last quarter of the file), then one in the
    # file's metadata (its first 2 KiB): both must be refused.
    for at in $((size * 3 / 4)) 1500; do
      cp "$work/good_checkpoint.h5" "$out/checkpoint.h5"
      /usr/bin/python3 -c "
import sys
p, at = sys.argv[1], int(sys.argv[2])
b = bytearray(open(p, 'rb').read()); b[at] ^= 0x10; open(p, 'wb').write(b)" "$out/checkpoint.h5" "$at"
      run -- -o "$out" --resume
      expect_status 2
      expect_err "frames/checkpoint\\.h5: "
      expect_err "damaged|truncated|re-create it"
      expect_err "run without --resume to start over"
    done
    [[ $(cd "$out" && md5sum frame_*.h5) == "$before" ]] || fail "the frames changed"
    frames_readable "$out"
    ;;
  *) fail "unknown mode" ;;
esac
echo "ok: $mode"
