#!/usr/bin/env bash
# Regenerates the shipped motion clips (tests/motion/generate_motion_clips.cpp):
#   tests/motion/data/reach_overhead.{bvh,csv}   the body model reaching overhead with the right arm and back
#                                                (2 s at 30 Hz), as a BVH recording on a T-pose skeleton and
#                                                as a CSV of joint angles with a 2 kg tool in the hand;
#   studies/clips/assembly_cycle.{csv,bvh}       the assembly-line cycle of studies/assembly_line.yaml (its 14 s
#                                                of work at 50 Hz, tests/motion/key_pose_clips.hpp), as joint angles with
#                                                the 5 kg part and as a BVH recording without loads;
#   studies/clips/drilling_move.csv              the 5 s move between two holes of studies/drilling_shift.yaml,
#                                                the 5 kg drill in the hands;
#   studies/clips/box_lift.csv                   the squat lift of studies/box_lift_standing.yaml (5.5 s at
#                                                50 Hz), the 10 kg box in the hands from the grasp to the release.
#
#   scripts/generate_motion_clips.sh [BUILD_DIR]     (default: build/release, configured with cmake --preset release)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build/release"}
cmake --build "$build" --target ergopop_generate_motion_clips
mkdir -p "$root/tests/motion/data" "$root/studies/clips"
"$build/tests/ergopop_generate_motion_clips" "$root/tests/motion/data" "$root/studies/clips"
echo "wrote $root/tests/motion/data/reach_overhead.{bvh,csv} and $root/studies/clips/{assembly_cycle.csv,assembly_cycle.bvh,drilling_move.csv,box_lift.csv}"
