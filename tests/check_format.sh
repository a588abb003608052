#!/usr/bin/env bash
# The format check of tests/run_all.sh: every tracked (or new, not ignored) C/C++ source is as
# clang-format (.clang-format) would write it, and no line of a source, CMake, shell or Python
# file is longer than 120 columns (what clang-format cannot fix: comments, string literals, and
# the files it does not format; needs python3). Paths matching a pattern of .clang-format-ignore are skipped.
# Usage: tests/check_format.sh           check; non-zero exit and a list of offenders if any
#        tests/check_format.sh --list    print the C/C++ sources it checks (toolchains/format.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
max_columns=120

ignored() {
  local path=$1 pattern
  [ -f .clang-format-ignore ] || return 1
  while read -r pattern; do
    [ -z "$pattern" ] || [ "${pattern:0:1}" = "#" ] && continue
    # shellcheck disable=SC2053  # the pattern is a glob on purpose (* also matches /)
    [[ $path == $pattern ]] && return 0
  done < .clang-format-ignore
  return 1
}

files_matching() {
  git ls-files --cached --others --exclude-standard -- "$@" | while read -r f; do
    [ -f "$f" ] && ! ignored "$f" && echo "$f"
  done
}

mapfile -t sources < <(files_matching '*.c' '*.cc' '*.cpp' '*.h' '*.hpp')
if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "${sources[@]}"
  exit 0
fi
if ! command -v clang-format > /dev/null; then
  echo "check_format: clang-format is not installed (toolchains/install-deps.sh)" >&2
  exit 2
fi

status=0
# A file of this run's own (mktemp): two checks at once must not read each other's findings.
findings=$(mktemp)
trap 'rm -f "$findings"' EXIT
if ! clang-format --dry-run --Werror "${sources[@]}" 2> "$findings"; then
  grep -oE '^[^:]+\.(c|cc|cpp|h|hpp)' "$findings" | sort -u | sed 's/^/not formatted: /'
  status=1
fi
mapfile -t others < <(files_matching '*CMakeLists.txt' '*.cmake' '*.sh' '*.py')
# Columns are characters, not bytes (a UTF-8 dash is one column, as clang-format counts it).
long=$(python3 - "$max_columns" "${sources[@]}" "${others[@]}" <<'PY'
import sys
limit = int(sys.argv[1])
for path in sys.argv[2:]:
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            width = len(line.rstrip("\r\n"))
            if width > limit:
                print(f"{path}:{number}: {width} columns")
PY
)
if [ -n "$long" ]; then
  echo "$long"
  status=1
fi
if [ $status -ne 0 ]; then
  echo "check_format: fix the above (toolchains/format.sh formats the C/C++ sources in place)" >&2
else
  echo "check_format: ${#sources[@]} C/C++ sources formatted, no line over $max_columns columns"
fi
exit $status
