#!/usr/bin/env bash
# render-fingerprints.sh BIN_DIR OUT_DIR - renders the built-in sample in every shader variant the
# renderer builds (prism POM, classic POM, base mesh; GLSL and HLSL; shadows and AO; neighbour
# traversal; the linear march; a camera in the shell) on OpenGL, and the same views on Vulkan
# (rows named vk-*, the validation layer on; where ppom-render has no Vulkan backend or no driver,
# one line says so), and prints one SHA-256 per image.
#
# A refactoring of the shader pack that must not change what users see is checked by running this
# on the old and the new build and diffing the two listings (byte-identical colour and depth).
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BIN_DIR OUT_DIR" >&2; exit 2; }
bin=$1 out=$2
mkdir -p "$out"
"$bin/ppom-cook" -o "$out/sample" >/dev/null
render() {  # render NAME ARGS...
  local name=$1; shift
  "$bin/ppom-render" -o "$out/$name.png" --depth "$out/$name.exr" --size 192x160 "$@" >/dev/null
  (cd "$out" && sha256sum "$name.png")
  # EXR files carry the time they were written: hash the depth values themselves.
  echo "$(oiiotool --info --dumpdata "$out/$name.exr" | tail -n +2 | sha256sum | cut -d' ' -f1)  $name.exr (pixels)"
}
apis=(gl)
if "$bin/ppom-render" -i "$out/sample/sphere.glb" -o "$out/probe.png" --size 8x8 --api vulkan >/dev/null 2>&1; then
  apis+=(vulkan)
else
  echo "no Vulkan rows: ppom-render --api vulkan does not run here"
fi
for api in "${apis[@]}"; do
for lang in glsl hlsl; do
  flag=(); [ $lang = hlsl ] && flag=(--hlsl)
  prefix=$lang
  if [ "$api" = vulkan ]; then flag+=(--api vulkan --validation); prefix=vk-$lang; fi
  for file in sphere cylinder; do
    in=(-i "$out/sample/$file.glb")
    render "$prefix-$file-ppom" "${in[@]}" "${flag[@]}"
    render "$prefix-$file-ppom-sh-ao" "${in[@]}" "${flag[@]}" --shadows --ao --orbit-yaw 70 --orbit-pitch 35
    render "$prefix-$file-ppom-traverse" "${in[@]}" "${flag[@]}" --traverse 4 --orbit-pitch 5
    render "$prefix-$file-ppom-march" "${in[@]}" "${flag[@]}" --linear-march --orbit-yaw 120
    render "$prefix-$file-pom" "${in[@]}" "${flag[@]}" --method pom --shadows --ao
    render "$prefix-$file-base" "${in[@]}" "${flag[@]}" --method base --ao
  done
  render "$prefix-sphere-inside" -i "$out/sample/sphere.glb" "${flag[@]}" --eye 0,1.01,0 --target 0.3,0,0.2 --near 0.001 --far 5
done
done
