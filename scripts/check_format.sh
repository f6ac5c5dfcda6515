#!/usr/bin/env bash
# Fails when a C++ source of the project is not formatted by the project's .clang-format (ctest
# style.clang_format); prints each offending place. Fix with: clang-format -i FILE.
#
#   scripts/check_format.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
mapfile -t files < <(find app benchmarks distributions engine examples fuzz models motion python reports studies tests \
  -type f \( -name '*.cpp' -o -name '*.hpp' \) -not -path '*/build/*' | sort)
clang-format --dry-run -Werror "${files[@]}"
echo "check_format: ${#files[@]} files formatted"
