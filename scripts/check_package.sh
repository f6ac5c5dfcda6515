#!/usr/bin/env bash
# Builds the Debian packages from a configured and built BUILD_DIR, unpacks them into a temporary root
# (dpkg-deb -x, no installation on this machine), and checks that what a user gets works without the
# source tree: the unpacked program runs the default study from an empty folder, the man page and the
# studies are where the program's documentation says, a program that embeds the engine builds against
# the unpacked CMake package (examples/embed_engine) and reproduces the paper's MET-table centre cells, and,
# when the build has the Python module (python3-ergopop), Debian's python3 imports it from the unpacked
# dist-packages and runs a study to the program's bytes.
#
#   scripts/check_package.sh [BUILD_DIR]      default: build/release
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$(realpath "${1:-$repo/build/release}")"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() {
  echo "check_package: FAILED: $*" >&2
  exit 1
}

(cd "$build_dir" && cpack -B "$work/debs" >"$work/cpack.log") || { cat "$work/cpack.log" >&2; fail "cpack"; }
root="$work/root"
for deb in "$work"/debs/*.deb; do
  echo "$(basename "$deb"): $(dpkg-deb -f "$deb" Depends)"
  dpkg-deb -x "$deb" "$root"
done
[[ -x "$root/usr/bin/ergopop" ]] || fail "no usr/bin/ergopop in the packages"

# From a folder with nothing in it, so that no file of the source or build tree can be found.
mkdir "$work/empty"
(cd "$work/empty" && "$root/usr/bin/ergopop" run --quiet >"$work/run.md") || fail "the unpacked ergopop run exited $?"
head -n 1 "$work/run.md" | grep -q '^# ergopop .*drilling' || fail "unexpected first line: $(head -n 1 "$work/run.md")"
"$root/usr/bin/ergopop" --version | grep -Eq '^ergopop [0-9.]+ \(source commit [0-9a-f]{12}' ||
  fail "--version: $("$root/usr/bin/ergopop" --version)"

man_page="$root/usr/share/man/man1/ergopop.1.gz"
[[ -f "$man_page" ]] || fail "no man page"
for section in NAME SYNOPSIS COMMANDS "EXIT STATUS"; do
  zcat "$man_page" | grep -q "^\\.SH \"*$section" || fail "man page has no $section section"
done
for c in run validate body met-regression torques; do
  zcat "$man_page" | grep -q "^\\.SS ergopop $c" || fail "man page does not document '$c'"
done
[[ -f "$root/usr/share/ergopop/studies/drilling.yaml" ]] || fail "no shipped studies"
[[ -f "$root/usr/share/ergopop/bvh_mapping.txt" ]] || fail "no BVH mapping file"
[[ -f "$root/usr/share/doc/ergopop/copyright" ]] || fail "no copyright file"

cmake -S "$repo/examples/embed_engine" -B "$work/embed" -DCMAKE_PREFIX_PATH="$root/usr" >"$work/embed.log" ||
  { cat "$work/embed.log" >&2; fail "configuring the embedding example"; }
cmake --build "$work/embed" -j "$(nproc)" >>"$work/embed.log" || { cat "$work/embed.log" >&2; fail "building it"; }
"$work/embed/embed_engine" >"$work/embed.out" || fail "the embedding example exited $?"
# The paper's table "Maximum endurance time of shoulder and elbow joints for drilling work", m̄ row,
# S column: shoulder 176.94 s; the calibrated model gives 176.95 s (docs/sources.md, "The drilling case").
grep -Eq '^shoulder: mean worker MET 176\.9[0-9] s$' "$work/embed.out" || fail "embed_engine printed: $(cat "$work/embed.out")"
cat "$work/embed.out"

if grep -q '^ERGOPOP_PYTHON:BOOL=ON' "$build_dir/CMakeCache.txt"; then
  python_root="$root/usr/lib/python3/dist-packages"
  [[ -f "$python_root/ergopop/__init__.py" ]] || fail "no python3-ergopop module in usr/lib/python3/dist-packages"
  [[ -f "$root/usr/share/doc/python3-ergopop/copyright" ]] || fail "no python3-ergopop copyright file"
  "$root/usr/bin/ergopop" run drilling --workers 2000 --format json --quiet >"$work/run.json"
  (cd "$work/empty" && PYTHONPATH="$python_root" PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 -c '
import sys, ergopop
assert ergopop.__file__.startswith(sys.argv[1]), ergopop.__file__
result = ergopop.run("drilling", workers=2000)
assert result.json_text == open(sys.argv[2]).read(), "the module and the program differ"
print("python3-ergopop: drilling, 2000 workers, shoulder not sustaining %.4f, as the program" %
      result["population"]["shoulder"]["fraction_not_sustaining"])
' "$python_root" "$work/run.json") || fail "the unpacked Python module"
fi
echo "check_package: ok"
