#!/usr/bin/env bash
# The GPU benchmark in one short run (issue 16): builds svo in Release, prints the GPU and
# driver, then runs bench-voxelize, bench-octree, bench-cones, a full frame at 1920x1080
# (svo render) and the demo's --bench at 256^3 and 512^3, each writing JSON into the output
# folder. On a driver with working timer queries the passes are timed with GL timestamp
# queries ("clock" in each file says which clock was used); on llvmpipe with the CPU clock.
#
#   scripts/gpu-bench.sh [--tiny] [--build-dir DIR] [--no-build] [--out DIR]
#
#   --tiny        sizes that run on Mesa llvmpipe in about a minute (32^3, small images):
#                 for testing the script, not for numbers
#   --build-dir   build folder (default: build-release)
#   --no-build    use the build folder as it is (it must hold bin svo); no configure, no build
#   --out         where the JSON and logs go (default: out/gpu-bench)
#
# The demo needs a window: it runs where DISPLAY is set, else under xvfb-run if installed
# (then on Mesa's software GL, as its JSON's clock says), else it is skipped with a note.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-release"
out="$root/out/gpu-bench"
tiny=0
do_build=1
while [[ $# -gt 0 ]]; do
  case "$1" in
    --tiny) tiny=1 ;;
    --no-build) do_build=0 ;;
    --build-dir) build="$(realpath -m "$2")"; shift ;;
    --out) out="$(realpath -m "$2")"; shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "gpu-bench: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

if [[ $do_build -eq 1 ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target svo
fi
svo="$build/svo"
if [[ ! -x "$svo" ]]; then
  echo "gpu-bench: $svo not found (build it, or drop --no-build)" >&2
  exit 1
fi
mkdir -p "$out"

if [[ $tiny -eq 1 ]]; then
  depths=(5)
  cone_size=64
  frame_w=64 frame_h=36
  repeat=1
  dyn_frames=2
  demo_frames=2
else
  depths=(8 9)   # leaf resolution 256^3 and 512^3 (docs/resolution.md)
  cone_size=1024 # bench-cones' images are square: 1024^2 is 1920x1080's pixel count, about
  frame_w=1920 frame_h=1080
  repeat=3
  dyn_frames=10
  demo_frames=10
fi

start=$SECONDS
step() {
  local name="$1"
  shift
  echo "== $name: $*"
  local t0=$SECONDS
  "$@" 2>&1 | tee "$out/$name.log"
  echo "== $name: $((SECONDS - t0)) s"
}

echo "== GPU and driver"
"$svo" info | tee "$out/info.txt"

step bench-voxelize "$svo" bench-voxelize --depths "${depths[@]}" --repeat "$repeat" --no-cpu \
  --json "$out/bench-voxelize.json"
step bench-octree "$svo" bench-octree --depths "${depths[@]}" --dynamic-frames "$dyn_frames" \
  --json "$out/bench-octree.json"
step bench-cones "$svo" bench-cones --depths "${depths[@]}" --sizes "$cone_size" \
  --repeat "$repeat" --json "$out/bench-cones.json"
for d in "${depths[@]}"; do
  step "render-d$d" "$svo" render -d "$d" --width "$frame_w" --height "$frame_h" --frames 3 \
    -o "$out/render-d$d.png" --json "$out/render-d$d.json"
done

demo=("$svo")
if [[ -z "${DISPLAY:-}" ]]; then
  if command -v xvfb-run >/dev/null; then
    demo=(xvfb-run -a -s "-screen 0 ${frame_w}x${frame_h}x24" "$svo")
  else
    demo=()
    echo "== demo: skipped (no DISPLAY and no xvfb-run)" | tee "$out/demo.skipped"
  fi
fi
if [[ ${#demo[@]} -gt 0 ]]; then
  for d in "${depths[@]}"; do
    step "demo-d$d" "${demo[@]}" demo --bench -d "$d" --width "$frame_w" --height "$frame_h" \
      --bench-frames "$demo_frames" --bench-json "$out/demo-d$d.json"
  done
fi
# Every step must have written its results.
missing=0
files=(bench-voxelize.json bench-octree.json bench-cones.json)
for d in "${depths[@]}"; do
  files+=("render-d$d.json")
  [[ ${#demo[@]} -gt 0 ]] && files+=("demo-d$d.json")
done
for f in "${files[@]}"; do
  if [[ ! -s "$out/$f" ]]; then
    echo "gpu-bench: $out/$f was not written" >&2
    missing=1
  fi
done
echo "== gpu-bench: done in $((SECONDS - start)) s; results in $out"
exit $missing
