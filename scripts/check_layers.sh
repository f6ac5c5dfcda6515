#!/usr/bin/env bash
# The include rule of docs/architecture.md, "Layers": a layer includes only its own headers and those of the
# layers below it, never a higher one. Scans every .hpp/.cpp of the layer folders, tests/, benchmarks/ and fuzz/,
# prints each violation as `file:line: <layer> includes <other layer> (...)` and exits 1 if there is any.
#
#   scripts/check_layers.sh [SOURCE_ROOT]     (default: the folder above this script)
#
# Project includes are written from the source root ("models/joint_table.hpp"); a quoted one that exists next
# to the including file ("../engine/x.hpp") is resolved against that file's folder, as the compiler does.
# Includes that name no project folder (the standard library, generated headers such as <ergopop/version.hpp>)
# are not checked, except those of the libraries only some layers may use: yaml-cpp, fmt, nlohmann-json and
# oneTBB (only engine/ runs anything in parallel).
set -euo pipefail

root=${1:-"$(dirname "$0")/.."}
root=$(cd "$root" && pwd)
cd "$root"

# What each layer may include, besides itself (docs/architecture.md, "Layers"; CMakeLists.txt links the same).
declare -A allowed=(
  [distributions]=""
  [models]="distributions"
  [engine]=""
  [motion]="models distributions"
  [studies/input]="motion models distributions"
  [studies/pipeline]="studies/input motion models engine distributions"
  [studies/runs]="studies/pipeline studies/input motion models engine distributions"
  [reports]="studies/runs studies/pipeline studies/input motion models engine distributions"
  [app]="reports studies/runs studies/pipeline studies/input motion models engine distributions"
)
layers=(distributions models engine motion studies/input studies/pipeline studies/runs reports app)
# python/ (the Python module's bindings) stands beside app/: it may include what the program may, and no test
# or benchmark includes it.
allowed[python]=${allowed[app]}

# Tests under tests/<layer>/ may include their layer and below, the tests of those layers, and tests/support.
# tests/support serves the tests of every layer, so it may include only what all of them may: distributions.
for layer in "${layers[@]}"; do
  may=("tests/$layer" "$layer" tests/support)
  for below in ${allowed[$layer]}; do
    may+=("$below" "tests/$below")
  done
  allowed[tests/$layer]="${may[*]}"
done
allowed[tests/support]="distributions"
# engine/ needs nothing of distributions/, but its tests draw their test data from the project's streams.
allowed[tests/engine]+=" distributions"
# benchmarks/ may include anything but app/.
allowed[benchmarks]="${layers[*]/app/} tests/support"
for layer in "${layers[@]}"; do
  [[ $layer == app ]] || allowed[benchmarks]+=" tests/$layer"
done

# fuzz/ holds the parsers' libFuzzer targets: the input layers (studies/input, and motion/ for the motion
# files) and what they may include.
allowed[fuzz]="studies/input motion models distributions"

# Sets `layer` to the layer (or tests/ or benchmarks/ folder) a path from the source root lies in; "" if none
# of them. Unknown folders under a project root (studies/foo.hpp, tests/regression/...) give that folder, so
# that no whitelist holds them. (No subshell: this runs once per include line.)
layer_of() {
  local path=$1 rest
  case $path in
    distributions/* | models/* | engine/* | motion/* | reports/* | app/* | python/* | benchmarks/* | fuzz/*)
      layer=${path%%/*}
      ;;
    studies/input/* | studies/pipeline/* | studies/runs/*)
      rest=${path#studies/}
      layer=studies/${rest%%/*}
      ;;
    studies/*) layer=studies ;;
    tests/studies/input/* | tests/studies/pipeline/* | tests/studies/runs/*)
      rest=${path#tests/studies/}
      layer=tests/studies/${rest%%/*}
      ;;
    tests/*/*)
      rest=${path#tests/}
      layer=tests/${rest%%/*}
      ;;
    tests/*) layer=tests ;;
    *) layer="" ;;
  esac
}

# Which layers may include a third-party library's headers (docs/architecture.md, "may link"): each is named by
# the first folder of its include path. Tests of a layer may include what their layer may.
declare -A third_party=(
  [yaml-cpp]="studies/input tests/studies/input"
  [fmt]="reports app tests/reports tests/app"
  [nlohmann]="reports app tests/reports tests/app"
  [tbb]="engine tests/engine"
  [oneapi]="engine tests/engine"
  [pybind11]="python"
)

where='see docs/architecture.md, "Layers"'
violations=0
checked=0
report() {
  echo "$1"
  violations=$((violations + 1))
}

mapfile -t sources < <(find distributions models engine motion studies reports app python benchmarks fuzz tests \
                         -type f \( -name '*.hpp' -o -name '*.cpp' \) 2>/dev/null | LC_ALL=C sort)
declare -A known=()
for file in "${sources[@]}"; do
  layer_of "$file"
  if [[ -z ${allowed[$layer]+set} ]]; then
    report "$file:1: ${layer:-$file} is not a layer of the table (add its folder to scripts/check_layers.sh; $where)"
  else
    known[$file]=$layer
  fi
done

# One grep over every file (a process per file is slow on a loaded machine): lines are file:line:text.
while IFS= read -r hit; do
  file=${hit%%:*}
  hit=${hit#*:}
  line=${hit%%:*}
  text=${hit#*:}
  [[ -n ${known[$file]+set} ]] || continue
  from=${known[$file]}
  if [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([^\"]+)\" ]]; then
    quoted=1
  elif [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\<([^\>]+)\> ]]; then
    quoted=0
  else
    continue
  fi
  inc=${BASH_REMATCH[1]}

  if ((!quoted)); then
    lib=${inc%%/*}
    if [[ $inc == */* && -n ${third_party[$lib]+set} ]]; then
      checked=$((checked + 1))
      if [[ " ${third_party[$lib]} " != *" $from "* ]]; then
        report "$file:$line: $from includes <$inc> (not allowed: only ${third_party[$lib]// /, } may include $lib; $where)"
      fi
      continue
    fi
  fi

  # A project path: like the compiler, a quoted include is looked for next to the including file first,
  # then from the source root.
  target=$inc
  if ((quoted)) && [[ -e "${file%/*}/$inc" ]]; then
    target="${file%/*}/$inc"
  fi
  if [[ $target == *..* || $target == ./* || $target == */./* ]]; then
    target=$(realpath -m --relative-to="$root" "$root/$target")
  fi
  layer_of "$target"
  to=$layer
  [[ -n $to ]] || continue
  checked=$((checked + 1))
  if [[ $to != "$from" && " ${allowed[$from]} " != *" $to "* ]]; then
    report "$file:$line: $from includes $to (not allowed: $where)"
  fi
done < <(if ((${#sources[@]} > 0)); then grep -Hn '^[[:space:]]*#[[:space:]]*include' "${sources[@]}" || true; fi)

files=${#sources[@]}
if ((violations > 0)); then
  echo "check_layers: $violations violation(s) in $files files" >&2
  exit 1
fi
echo "check_layers: $files files, $checked project and library includes, no violation"
