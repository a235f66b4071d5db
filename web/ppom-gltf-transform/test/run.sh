#!/usr/bin/env bash
# The package's tests, as CTest runs them: bash web/ppom-gltf-transform/test/run.sh <build/bin>
# Installs nothing: @gltf-transform/*, meshoptimizer, gltf-validator and fast-png come from the root
# install (scripts/install-deps.sh runs `npm install` at the repository root; Node finds them by walking
# up from the package folder). Exits non-zero when a test fails.
set -euo pipefail
package="$(cd "$(dirname "$0")/.." && pwd)"
root="$(cd "$package/../.." && pwd)"
if [ $# -ge 1 ]; then export PPOM_BIN="$(cd "$1" && pwd)"; fi
bin="${PPOM_BIN:-$root/build/bin}"
for tool in ppom-cook ppom-validate ppom-render; do
  [ -x "$bin/$tool" ] || { echo "run.sh: $bin/$tool missing (pass the build's bin folder)" >&2; exit 1; }
done
if ! (cd "$package" && node --input-type=module -e "await import('@gltf-transform/core')") 2>/dev/null; then
  echo "run.sh: @gltf-transform/core not installed; run npm install at $root" >&2
  exit 1
fi

cd "$package"
node --test --test-reporter=spec test/*.test.js

# The packed package: package.json, README.md and src/ in, tests out, and it imports on its own.
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
bash "$root/scripts/pack-web.sh" "$tmp/packs"
version="$(node -p "require('./package.json').version")"
tarball="$tmp/packs/ppom-gltf-transform-$version.tgz"
listing="$(tar -tzf "$tarball")"
for entry in package/package.json package/README.md package/src/index.js package/src/ppom-prism-shell.js; do
  grep -qx "$entry" <<<"$listing" || { echo "run.sh: $entry missing from $tarball" >&2; exit 1; }
done
if grep -q '^package/test/' <<<"$listing"; then echo "run.sh: tests packed into $tarball" >&2; exit 1; fi
mkdir "$tmp/unpacked"
tar -xzf "$tarball" -C "$tmp/unpacked"
ln -s "$root/node_modules" "$tmp/unpacked/package/node_modules"
node --input-type=module -e "
  const { PPOMPrismShell } = await import('$tmp/unpacked/package/src/index.js');
  if (PPOMPrismShell.EXTENSION_NAME !== 'PPOM_prism_shell') process.exit(1);"
echo "run.sh: $tarball holds package.json, README.md and src/, and imports"
