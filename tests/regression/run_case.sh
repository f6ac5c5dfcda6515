#!/usr/bin/env bash
# Golden regression check of one case: runs ergopop with the case's arguments and requires standard
# output to be byte-identical to the recorded one, and the exit code to match, so that a refactor that
# moves any output byte fails loudly. Standard error (messages, progress) is not compared.
#
#   tests/regression/run_case.sh ERGOPOP_BINARY CASE_DIR
#
# CASE_DIR holds `args` (one argument per line, paths relative to the repository root),
# `expected_stdout` and, when the expected exit code is not 0, `expected_exit_code`. The source commit is
# compared as the placeholder @SOURCE_COMMIT@ (tests/regression/mask_source_commit.sh).
# Regenerate the expected files only on purpose: scripts/regenerate_golden.sh.
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/../case_prologue.sh"
case_prologue "$#" "${1-}" "${2-}" expected_stdout
expected_code=0
if [[ -f "$case_dir/expected_exit_code" ]]; then
  expected_code="$(<"$case_dir/expected_exit_code")"
fi

# From the repository root: the arguments' paths are relative to it, and ergopop echoes a study file's
# path into its output, so any other directory would change the bytes.
cd "$repo"
code=0
"$binary" "${args[@]}" >"$work/raw_stdout" 2>"$work/stderr" </dev/null || code=$?
"$repo/tests/regression/mask_source_commit.sh" "$binary" <"$work/raw_stdout" >"$work/stdout"

failed=0
if [[ "$code" != "$expected_code" ]]; then
  echo "$case_name: exit code $code, expected $expected_code; standard error:" >&2
  head -n 20 "$work/stderr" >&2
  failed=1
fi
if ! cmp -s "$case_dir/expected_stdout" "$work/stdout"; then
  echo "$case_name: standard output differs from $case_dir/expected_stdout (head of the diff):" >&2
  # diff exits 1 when the files differ; that is the expected case here, not an error.
  diff -u --label expected_stdout --label actual_stdout "$case_dir/expected_stdout" "$work/stdout" |
    head -n 60 >&2 || true
  failed=1
fi
if [[ "$failed" -ne 0 ]]; then
  echo "$case_name: FAILED (command: ergopop ${args[*]})" >&2
  exit 1
fi
echo "$case_name: ok"
