# The common start of a corpus's run_case.sh (tests/regression/, tests/bad_input/), sourced by it.
#
#   case_prologue "$#" "${1-}" "${2-}" REQUIRED_FILE...
#
# Checks the script's arguments ERGOPOP_BINARY CASE_DIR and that the case folder holds every required file,
# then sets binary, case_dir, case_name and repo (absolute: both arguments may be relative to the caller's
# directory, and the case runs from the repository root), args (the case's arguments, one per line of its
# `args`) and work (a scratch folder, removed at exit).
case_prologue() {
  if [[ "$1" -ne 2 ]]; then
    echo "usage: run_case.sh ERGOPOP_BINARY CASE_DIR" >&2
    exit 2
  fi
  binary="$(realpath "$2")"
  case_dir="$(realpath "$3")"
  case_name="$(basename "$case_dir")"
  repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  shift 3
  [[ -x "$binary" ]] || { echo "$case_name: no executable $binary" >&2; exit 2; }
  local f
  for f in args "$@"; do
    [[ -f "$case_dir/$f" ]] || { echo "$case_name: missing $case_dir/$f" >&2; exit 2; }
  done
  mapfile -t args <"$case_dir/args"
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
}
