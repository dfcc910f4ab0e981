#!/usr/bin/env bash
# Writes docs/libraries.dot: the project's libraries and executables with their direct
# links, from the build's own target graph (`cmake --graphviz`). Dotted edges are PRIVATE
# links, dashed ones INTERFACE. Render with `dot -Tsvg docs/libraries.dot` where Graphviz
# is installed.
#
#   scripts/library-graph.sh [BUILD_DIR]      # default: build
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --graphviz="$tmp/targets.dot" "$build" >/dev/null
python3 - "$tmp/targets.dot" docs/libraries.dot <<'PY'
import re, sys
s = open(sys.argv[1]).read()
labels = {m.group(1): m.group(2).split('\\n')[0]
          for m in re.finditer(r'"(node\d+)" \[ label = "([^"]+)"', s)}
external = {'box2d::box2d', 'SQLite::SQLite3', 'ZLIB::ZLIB', 'PkgConfig::ISAL', 'CLI11::CLI11',
            'PkgConfig::XXHASH'}
edges = set()
for m in re.finditer(r'"(node\d+)" -> "(node\d+)"\s*(\[ style = (\w+) \])?', s):
    a, b = labels[m.group(1)], labels[m.group(2)]
    if not a.startswith('skillscope') or a == 'skillscope_test_support':
        continue
    if a == b:  # a tool's build step that runs the tool itself (its completion, its manual page)
        continue
    if b.startswith('skillscope') or b in external:
        edges.add((a, b, m.group(4) or ''))
out = ['// From `cmake --graphviz` (scripts/library-graph.sh): the project\'s libraries and their',
       '// direct links (dotted: PRIVATE, dashed: INTERFACE). Tests and benchmarks left out.',
       'digraph "skillscope libraries" {', '  rankdir = BT;', '  node [ fontsize = 11, shape = box ];']
for a, b, style in sorted(edges):
    out.append(f'  "{a}" -> "{b}"' + (f' [ style = {style} ]' if style else '') + ';')
out.append('}')
open(sys.argv[2], 'w').write('\n'.join(out) + '\n')
PY
echo "library-graph.sh: wrote docs/libraries.dot"
