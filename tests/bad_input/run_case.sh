#!/usr/bin/env bash
# One case of the bad-input corpus (README.md here): runs ergopop with the case's arguments from the
# repository root and requires the exact standard error, the exit code, and nothing on standard output.
#
#   tests/bad_input/run_case.sh ERGOPOP_BINARY CASE_DIR
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/../case_prologue.sh"
case_prologue "$#" "${1-}" "${2-}" expected_stderr expected_exit
expected_exit="$(<"$case_dir/expected_exit")"

cd "$repo"
code=0
"$binary" "${args[@]}" >"$work/stdout" 2>"$work/stderr" </dev/null || code=$?

failed=0
if [[ "$code" != "$expected_exit" ]]; then
  echo "$case_name: exit code $code, expected $expected_exit" >&2
  failed=1
fi
if [[ -s "$work/stdout" ]]; then
  echo "$case_name: standard output is not empty:" >&2
  head -c 400 "$work/stdout" >&2
  failed=1
fi
if ! cmp -s "$case_dir/expected_stderr" "$work/stderr"; then
  echo "$case_name: standard error differs from $case_dir/expected_stderr:" >&2
  diff -u --label expected_stderr --label actual_stderr "$case_dir/expected_stderr" "$work/stderr" >&2 || true
  failed=1
fi
if [[ "$failed" -ne 0 ]]; then
  echo "$case_name: FAILED (command: ergopop ${args[*]})" >&2
  exit 1
fi
echo "$case_name: ok"
