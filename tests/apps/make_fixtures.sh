#!/usr/bin/env bash
# Makes the inputs of the app tests in OUT: a tiny valid scene and its frames (the a = 0.9
# column at dp = 20 mm for 0.02 s), a copy of the scene whose format version says 99, and a
# copy of the frames folder with one frame cut short.
#   make_fixtures.sh BIN_DIR CASE_FILE OUT
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail
bin=$1 case_file=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
"$bin/sphprep" "$case_file" --set dp=0.02 --set time.end=0.02 --set time.output_interval=0.01 \
  -o "$out/scene" -q
"$bin/sphrun" "$out/scene/scene.h5" -o "$out/frames" --threads 1 -q

mkdir -p "$out/other_version"
cp "$out/scene/scene.h5" "$out/other_version/scene.h5"
/usr/bin/python3 - "$out/other_version/scene.h5" <<'PY'
import sys
import h5py, numpy
with h5py.File(sys.argv[1], "r+") as f:
    assert "scree_format_version" in f.attrs, "the scene has no scree_format_version attribute"
    f.attrs.modify("scree_format_version", numpy.int32(99))
PY

cp -r "$out/frames" "$out/truncated_frames"
frame=$out/truncated_frames/frame_00001.h5
truncate -s $(($(stat -c %s "$frame") / 2)) "$frame"
echo "fixtures in $out"
