#!/usr/bin/env bash
# Fails (exit 1) when a C++ file of the project differs from what clang-format makes of it
# with the project's .clang-format, and names each such file. With --fix, rewrites them.
#
#   scripts/check-format.sh            # check every tracked .cpp and .h
#   scripts/check-format.sh FILE...    # check only these
#   scripts/check-format.sh --fix      # reformat in place
set -euo pipefail
cd "$(dirname "$0")/.."

fix=0
if [[ ${1:-} == --fix ]]; then
  fix=1
  shift
fi
clang_format=${CLANG_FORMAT:-clang-format}
command -v "$clang_format" >/dev/null || { echo "check-format.sh: $clang_format not found" >&2; exit 2; }

if [[ $# -gt 0 ]]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
fi

bad=0
for f in "${files[@]}"; do
  if [[ $fix == 1 ]]; then
    "$clang_format" -i --style=file "$f"
  elif ! "$clang_format" --style=file --dry-run -Werror "$f" >/dev/null 2>&1; then
    echo "not formatted: $f"
    bad=$((bad + 1))
  fi
done
if [[ $bad -gt 0 ]]; then
  echo "check-format.sh: $bad of ${#files[@]} files need formatting (scripts/check-format.sh --fix)" >&2
  exit 1
fi
echo "check-format.sh: ${#files[@]} files formatted"
