#!/usr/bin/env bash
# Regenerates the "Where the frame goes" section of docs/speed-vs-error.md (after scripts/build.sh):
# bench/cost_breakdown.cpp's tables replace the section, or are appended where it is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
doc="$root/docs/speed-vs-error.md"
"$root/build/bin/cost_breakdown" "$work/section.md"
# Everything before the section, the new section, then any section after it.
awk -v section="$work/section.md" '
  /^## / { if (inside) { inside = 0 } }
  /^## Where the frame goes/ { inside = 1; while ((getline line < section) > 0) print line; print ""; done = 1; next }
  !inside { print }
  END { if (!done) { print ""; while ((getline line < section) > 0) print line } }
' "$doc" >"$work/doc.md"
mv "$work/doc.md" "$doc"
echo "wrote the cost breakdown into docs/speed-vs-error.md"
