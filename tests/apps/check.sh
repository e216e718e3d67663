#!/usr/bin/env bash
# Runs one program on a (bad) input and checks how it answers:
#   check.sh --code N [--match ERE]... [--stdout-match ERE]... -- PROGRAM ARGS...
# Passes when the exit status is N and stderr matches every --match (grep -E), stdout every
# --stdout-match. Prints the command, the status and both streams when it fails.
# SPDX-License-Identifier: Apache-2.0
set -uo pipefail
code=
matches=()
out_matches=()
while (($#)); do
  case $1 in
    --code) code=$2; shift 2 ;;
    --match) matches+=("$2"); shift 2 ;;
    --stdout-match) out_matches+=("$2"); shift 2 ;;
    --) shift; break ;;
    *) echo "check.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ -n $code && $# -gt 0 ]] || { echo "check.sh: need --code N -- PROGRAM ARGS" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$@" >"$tmp/out" 2>"$tmp/err"
status=$?
ok=1
if [[ $status != "$code" ]]; then
  echo "FAIL: exit status $status, expected $code"
  ok=0
fi
for m in "${matches[@]}"; do
  if ! grep -Eq -- "$m" "$tmp/err"; then
    echo "FAIL: stderr does not match: $m"
    ok=0
  fi
done
for m in "${out_matches[@]}"; do
  if ! grep -Eq -- "$m" "$tmp/out"; then
    echo "FAIL: stdout does not match: $m"
    ok=0
  fi
done
if ((ok == 0)); then
  printf 'command:'; printf ' %q' "$@"; echo
  echo "--- stderr"; cat "$tmp/err"
  echo "--- stdout (last 20 lines)"; tail -n 20 "$tmp/out"
  exit 1
fi
echo "ok: exit $status; stderr: $(head -c 400 "$tmp/err")"
