#!/usr/bin/env bash
# The shipped clips (tests/motion/data/, studies/clips/) are exactly what their generator writes
# (tests/motion/generate_motion_clips.cpp): a hand edit, or a generator change without
# scripts/generate_motion_clips.sh, fails here.
#
#   tests/motion/check_shipped_clips.sh GENERATOR
set -euo pipefail
generator=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/data" "$work/clips"
"$generator" "$work/data" "$work/clips"
status=0
for f in "$work"/data/* "$work"/clips/*; do
  shipped="$root/$( [[ $f == "$work/data/"* ]] && echo tests/motion/data || echo studies/clips )/$(basename "$f")"
  if ! cmp -s "$f" "$shipped"; then
    echo "FAIL: $shipped differs from what the generator writes (run scripts/generate_motion_clips.sh)" >&2
    status=1
  fi
done
[[ $status -eq 0 ]] && echo "check_shipped_clips: $(ls "$work/data" "$work/clips" | grep -c .) clips as generated"
exit $status
