#!/usr/bin/env bash
# What the binary does with its output and its signals (docs/cli.md, "Exit codes"), end to end:
#   - a full disk (/dev/full) and a closed pipe on standard output exit 1 with a message, for every command;
#   - SIGINT and SIGTERM during a long run stop it within a second with 130 / 143, a message, and no file;
#   - of two runs started together for one --output, one publishes and the other is refused (exit 2);
#   - --force on a FIFO is refused (exit 2) and the FIFO stays; a FIFO or a folder given as a study is refused
#     at once instead of blocking.
#
#   tests/app/output_safety_test.sh ERGOPOP_BINARY
set -euo pipefail

binary="$(realpath "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() {
  echo "FAILED: $*" >&2
  failures=$((failures + 1))
}

expect_code() {  # expect_code WANT GOT WHAT
  [[ "$1" == "$2" ]] || fail "$3: exit code $2, expected $1"
}

# Standard output on a full disk.
for args in "met-regression" "body" "run --workers 2000 --quiet" "validate --cohorts 10 --quiet"; do
  code=0
  # shellcheck disable=SC2086
  "$binary" $args >/dev/full 2>"$work/stderr" || code=$?
  expect_code 1 "$code" "ergopop $args >/dev/full"
  grep -q "^ergopop: error: standard output: cannot write the result: No space left on device$" "$work/stderr" ||
    fail "ergopop $args >/dev/full: message was: $(cat "$work/stderr")"
done

# Standard output on a pipe whose reader is gone: a FIFO opened read-write (so opening does not block), then
# write-only, then the read-write end closed, leaves a write end without a reader.
mkfifo "$work/pipe"
exec 3<>"$work/pipe"
exec 4>"$work/pipe"
exec 3<&-
code=0
"$binary" met-regression >&4 2>"$work/stderr" || code=$?
exec 4>&-
expect_code 1 "$code" "ergopop met-regression into a closed pipe"
grep -q "^ergopop: error: standard output: cannot write the result: Broken pipe$" "$work/stderr" ||
  fail "closed pipe: message was: $(cat "$work/stderr")"

# --force on a FIFO, and a FIFO or a folder as the study: refused at once (timeout catches a blocked open).
code=0
timeout 10 "$binary" run --workers 1000 --quiet --force --output "$work/pipe" >/dev/null 2>"$work/stderr" || code=$?
expect_code 2 "$code" "--force --output FIFO"
[[ -p "$work/pipe" ]] || fail "--force replaced the FIFO"
code=0
timeout 10 "$binary" run "$work/pipe" --quiet >/dev/null 2>"$work/stderr" || code=$?
expect_code 2 "$code" "a FIFO as the study"
grep -q "not a regular file" "$work/stderr" || fail "FIFO study: message was: $(cat "$work/stderr")"
code=0
"$binary" run "$work" --quiet >/dev/null 2>"$work/stderr" || code=$?
expect_code 2 "$code" "a folder as the study"

# Two runs started together for one --output: both pass the check before the run, exactly one publishes
# (renameat2 RENAME_NOREPLACE), the other is refused with exit 2 and the winner's file is whole.
mkdir "$work/race"
"$binary" run --workers 300000 --quiet --output "$work/race/result.md" 2>"$work/race_a" &
pid_a=$!
"$binary" run --workers 300000 --quiet --seed 5 --output "$work/race/result.md" 2>"$work/race_b" &
pid_b=$!
code_a=0
code_b=0
wait "$pid_a" || code_a=$?
wait "$pid_b" || code_b=$?
codes="$(printf '%s\n' "$code_a" "$code_b" | sort | tr '\n' ' ')"
[[ "$codes" == "0 2 " ]] || fail "two concurrent runs: exit codes $code_a and $code_b, expected 0 and 2"
grep -q "file exists" "$work/race_a" "$work/race_b" || fail "two concurrent runs: no 'file exists' message"
[[ "$(ls -A "$work/race")" == "result.md" ]] || fail "two concurrent runs left: $(ls -A "$work/race")"
grep -q "^## Maximum endurance time" "$work/race/result.md" || fail "two concurrent runs: the file is not whole"

# A signal during a long run (10^10 workers would take hours): the run stops within a second, says so,
# exits 128 + the signal and leaves nothing in the output folder.
for signal in INT TERM; do
  out="$work/out_$signal"
  mkdir "$out"
  "$binary" run --workers 10000000000 --quiet --output "$out/result.md" 2>"$work/stderr" &
  pid=$!
  sleep 1
  kill -s "$signal" "$pid"
  start=$(date +%s%N)
  code=0
  wait "$pid" || code=$?
  elapsed_ms=$((($(date +%s%N) - start) / 1000000))
  want=130
  [[ $signal == TERM ]] && want=143
  expect_code "$want" "$code" "SIG$signal during a run"
  ((elapsed_ms < 1000)) || fail "SIG$signal: the run took $elapsed_ms ms to stop"
  grep -q "^ergopop: .*(SIG$signal); stopped, no output written$" "$work/stderr" ||
    fail "SIG$signal: message was: $(cat "$work/stderr")"
  [[ -z "$(ls -A "$out")" ]] || fail "SIG$signal left files: $(ls -A "$out")"
done

if ((failures > 0)); then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "output safety: ok"
