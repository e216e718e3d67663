# Sourced by tests/apps/failures.sh and guards.sh: the checks on one sphrun run, whose exit
# status is in $status and whose stderr is in $work/err; fail() is the caller's.
# SPDX-License-Identifier: Apache-2.0
expect_status() { [[ $status == "$1" ]] || { cat "$work/err" >&2; fail "exit $status, expected $1"; }; }
expect_err() {
  grep -Eq -- "$1" "$work/err" || { cat "$work/err" >&2; fail "stderr does not match: $1"; }
  ! grep -Eq 'AddressSanitizer|runtime error|terminate called|Segmentation' "$work/err" ||
    fail "a crash or sanitizer report"
}
