#!/usr/bin/env bash
# Packs every npm package under web/ (each web/*/package.json) with `npm pack`, tarballs into OUTDIR.
# Usage: scripts/pack-web.sh OUTDIR
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: $0 OUTDIR" >&2
  exit 1
fi
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$1"
out="$(cd "$1" && pwd)"

shopt -s nullglob
manifests=("$root"/web/*/package.json)
if [ "${#manifests[@]}" -eq 0 ]; then
  echo "pack-web: no web/*/package.json under $root" >&2
  exit 1
fi
for manifest in "${manifests[@]}"; do
  dir="$(dirname "$manifest")"
  # --pack-destination keeps the package folders clean; --silent prints only the tarball's name.
  tarball="$(cd "$dir" && npm pack --silent --pack-destination "$out")"
  echo "pack-web: ${dir#"$root"/} -> $out/$tarball"
done
