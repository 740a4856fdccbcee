#!/usr/bin/env bash
# Every C++ file of the project is formatted by .clang-format (clang-format 14, Debian 12's).
# Prints the files that differ and fails; fix with:
#   find components gateway tests -name '*.[ch]pp' | xargs clang-format-14 -i
set -euo pipefail
cd "$(dirname "$0")/../.."
# The committed and staged files when this is a git checkout (work in progress is the author's),
# else every file of the tree.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- 'components/*.[ch]pp' 'gateway/*.[ch]pp' 'tests/*.[ch]pp')
else
  mapfile -t files < <(find components gateway tests -name '*.cpp' -o -name '*.hpp' | sort)
fi
unformatted=()
for file in "${files[@]}"; do
  clang-format-14 --dry-run -Werror "$file" >/dev/null 2>&1 || unformatted+=("$file")
done
if [[ ${#unformatted[@]} -gt 0 ]]; then
  printf 'not clang-formatted: %s\n' "${unformatted[@]}" >&2
  exit 1
fi
echo "clang-format: ${#files[@]} files formatted"
