#!/usr/bin/env bash
# Writes a manual page into OUT_DIR with help2man over the tool's own --help and --version:
# skillscope.1 (with every subcommand's --help in a COMMANDS section), or with --gui
# skillscope-gui.1. The build runs it after linking each tool when help2man is installed.
#
#   scripts/make-manpages.sh OUT_DIR build/app/skillscope
#   scripts/make-manpages.sh OUT_DIR --gui build/app/skillscope-gui
set -euo pipefail
usage="usage: make-manpages.sh OUT_DIR SKILLSCOPE | make-manpages.sh OUT_DIR --gui SKILLSCOPE_GUI"
out=${1:?$usage}
cli="" gui=""
if [[ ${2:-} == --gui ]]; then gui=${3:?$usage}; else cli=${2:?$usage}; fi
mkdir -p "$out"
# Called by name from PATH, so the help's usage line names the tool, not the build path.
for t in cli gui; do
  if [[ -n ${!t} ]]; then
    PATH="$(cd "$(dirname "${!t}")" && pwd):$PATH"
    printf -v "$t" '%s' "$(basename "${!t}")"
  fi
done
if [[ -n $gui ]]; then
  QT_QPA_PLATFORM=offscreen help2man --no-info --no-discard-stderr \
    --name "replay an SSL log with the skill overlays" --output "$out/skillscope-gui.1" "$gui"
  exit 0
fi
inc=$(mktemp)
trap 'rm -f "$inc"' EXIT
# help2man reads roff; a line starting with a dot or a quote would be a request.
roff() { sed -e 's/\\/\\e/g' -e 's/^\([.'"'"']\)/\\\&\1/'; }
{
  echo "[COMMANDS]"
  for c in $("$cli" --help | awk '/^Subcommands:/{s=1; next} s && /^  [a-z0-9]/{print $1}'); do
    echo ".SS skillscope $c"
    echo ".nf"
    "$cli" "$c" --help | tail -n +2 | roff
    echo ".fi"
  done
  echo "[EXIT STATUS]"
  echo "0 success (warnings allowed), 1 failure or damaged input, 2 usage error."
  echo "[SEE ALSO]"
  echo "skillscope-gui(1); the documentation in /usr/share/doc/skillscope."
} >"$inc"
help2man --no-info --no-discard-stderr --name "RoboCup SSL log analysis and skill replay" \
  --include "$inc" --output "$out/skillscope.1" "$cli"
