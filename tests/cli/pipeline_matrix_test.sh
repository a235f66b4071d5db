#!/usr/bin/env bash
# The pipeline matrix as a build engineer chains it: gltfpack (plain, -c, -cc: EXT_meshopt_compression
# with a URI-less fallback buffer; quantized as gltfpack does by default, or -noq) -> ppom-cook (plain, --draco, --meshopt) -> glTF-Transform with the
# PPOM_prism_shell extension (copy, dedup) -> ppom-validate and ppom-render. Every cell renders
# the prism shell with the coverage of its gltfpack column's plain chain (quantized and float
# geometry draw slightly different outlines), or says why it does not.
# Prints one row per cell. Usage: pipeline_matrix_test.sh BIN_DIR SOURCE_DIR
set -u
bin=$1 src=$2
gltfpack=$src/node_modules/.bin/gltfpack
[ -x "$gltfpack" ] || { echo "FAIL: npm gltfpack missing (npm install in $src)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
row() { printf '%-8s %-6s %-6s %s\n' "$@"; }
ok() { passed=$((passed + 1)); row "$@"; }
ko() { failed=$((failed + 1)); row "$@"; echo "FAIL: the cell above"; }
"$bin/ppom-cook" -o "$work/sample" >/dev/null || { echo "FAIL: ppom-cook -o"; exit 1; }
coverage() { "$bin/ppom-render" -i "$1" --coverage "$2" --size 128x128 >/dev/null 2>"$2.log"; }
row gltfpack cook pass result
for pack in plain c cc noq c-noq; do
  flags=(-kv)  # keep the UVs no material samples (the height map's)
  case $pack in c | cc) flags+=(-$pack) ;; noq) flags+=(-noq) ;; c-noq) flags+=(-c -noq) ;; esac
  "$gltfpack" -i "$work/sample/sphere.source.glb" -o "$work/$pack.glb" "${flags[@]}" >/dev/null 2>&1 || { ko $pack - - "gltfpack failed"; continue; }
  for cook in plain draco meshopt; do
    cflags=(); [ $cook = plain ] || cflags=(--$cook)
    cooked=$work/$pack-$cook.glb
    if ! "$bin/ppom-cook" -i "$work/$pack.glb" --height "$work/sample/bricks.png" --height-scale 0.08 --height-offset -0.04 \
      "${cflags[@]}" -o "$cooked" >"$cooked.log" 2>&1; then ko $pack $cook - "ppom-cook: $(tail -1 "$cooked.log")"; continue; fi
    grep -q PPOM_prism_shell "$cooked" || { ko $pack $cook - "no prism shell cooked"; continue; }
    note=""
    if [ $cook = meshopt ]; then
      # Lossless: the cooked file itself renders what the plain cook of the same input renders.
      grep -q EXT_meshopt_compression "$cooked" || { ko $pack $cook - "--meshopt compressed nothing"; continue; }
      coverage "$cooked" "$cooked.png" && coverage "$work/$pack-plain.glb" "$cooked.plain.png" && cmp -s "$cooked.png" "$cooked.plain.png" ||
        { ko $pack $cook - "the --meshopt file does not render the plain cook's coverage"; continue; }
    fi
    if [ $cook = draco ] && ! grep -q KHR_draco_mesh_compression "$cooked"; then
      grep -q "not Draco-compressed" "$cooked.log" || { ko $pack $cook - "--draco compressed nothing and did not say why"; continue; }
      note=" (quantized input: ppom-cook kept it uncompressed and said so)"
    fi
    for pass in copy dedup; do
      out=$work/$pack-$cook-$pass.glb
      node "$src/tests/cli/gltf_transform_pass.mjs" "$cooked" "$out" $pass >"$out.log" 2>&1
      rc=$?
      [ $rc = 0 ] || { ko $pack $cook $pass "glTF-Transform: $(cat "$out.log")"; continue; }
      if [ $cook = meshopt ]; then
        # glTF-Transform re-encodes EXT_meshopt_compression on write with its own (quantizing)
        # settings: the extension drops the shell, naming why. Run ppom-cook --meshopt last.
        if ! grep -q PPOM_prism_shell "$out" && grep -q "EXT_meshopt_compression would compress the shell" "$out.log" &&
          "$bin/ppom-validate" "$out" >/dev/null 2>&1 && coverage "$out" "$out.png"; then
          ok $pack $cook $pass "lossless (renders as plain); after glTF-Transform: shell dropped with a warning (it re-encodes meshopt), the base validates and renders"
        else ko $pack $cook $pass "meshopt: $(cat "$out.log")"; fi
        continue
      fi
      if [ $cook = draco ] && grep -q KHR_draco_mesh_compression "$cooked"; then
        # Draco re-encodes (reorders) the base mesh on write: the extension drops the shell, naming why.
        if ! grep -q PPOM_prism_shell "$out" && grep -q "KHR_draco_mesh_compression reorders vertices" "$out.log" &&
          "$bin/ppom-validate" "$out" >/dev/null 2>&1 && coverage "$out" "$out.png"; then
          ok $pack $cook $pass "shell dropped with a warning (Draco reorders the base mesh); the base mesh validates and renders"
        else ko $pack $cook $pass "Draco: $(cat "$out.log")"; fi
        continue
      fi
      "$bin/ppom-validate" "$out" >"$out.validate" 2>&1 || { ko $pack $cook $pass "ppom-validate: $(head -1 "$out.validate")"; continue; }
      coverage "$out" "$out.png" || { ko $pack $cook $pass "ppom-render: $(cat "$out.png.log")"; continue; }
      reference=$work/reference-${pack#c-}.png  # plain, c, cc: quantized; noq, c-noq: float
      case $pack in c | cc) reference=$work/reference-plain.png ;; esac
      [ -f "$reference" ] || cp "$out.png" "$reference"
      if cmp -s "$out.png" "$reference"; then ok $pack $cook $pass "validates, renders the plain chain's coverage$note"
      else ko $pack $cook $pass "coverage differs from the plain chain's"; fi
    done
  done
done
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
