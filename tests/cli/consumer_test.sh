#!/usr/bin/env bash
# Installs the build into a temporary prefix and builds tests/consumer against it with
# find_package(ppom); the consumer loads a cooked sample.
# Usage: consumer_test.sh BUILD_DIR SOURCE_DIR PPOM_COOK
set -eu
build=$1 src=$2 cook=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src/tests/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$cook" -o "$work/sample"
"$work/consumer/consumer" "$work/sample/sphere.glb" | grep -q "prisms: 500, height maps: 1"
echo "1 passed, 0 failed"
