#!/usr/bin/env bash
# Regenerates the figures of the manual, doc/Mesh_saliency/fig/*.png, from real outputs:
# the examples (vertex_saliency_example, segmentation_example), CGAL's SDF segmentation
# (psb_benchmark segment --method sdf) and a small helper (tools/figure_tool.cpp) that
# writes generated shapes, the saliency factors, and colours a mesh from a .seg file.
# PLY files are rendered headless with f3d under xvfb-run; tools/png_row.py puts the
# README's three pictures side by side.
#
#   doc/Mesh_saliency/make_figures.sh [BUILD_DIR]      (default: build)
#
# Needs: the package's build dependencies, f3d and xvfb (Debian: apt-get install f3d xvfb),
# and libcgal-demo for the CGAL demo meshes (/usr/share/doc/libcgal-demo/data.tar.gz).
# The meshes, .ply and .seg files stay in a temporary folder: only PNGs are written to fig/.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
fig=$here/fig
demo_data=/usr/share/doc/libcgal-demo/data.tar.gz

for tool in f3d xvfb-run cmake python3; do
  command -v "$tool" >/dev/null || { echo "error: $tool not found" >&2; exit 1; }
done

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j"${JOBS:-1}" --target vertex_saliency_example segmentation_example psb_benchmark figure_tool
vertex_saliency=$build/examples/Mesh_saliency/vertex_saliency_example
segmentation=$build/examples/Mesh_saliency/segmentation_example
psb=$build/benchmark/Mesh_saliency/psb_benchmark
figure_tool=$build/doc/Mesh_saliency/figure_tool

work=$(mktemp -d "${TMPDIR:-/tmp}/mesh_saliency_figures.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$fig"
log=$work/log.txt

# render IN.ply OUT.png [f3d options...]: vertex colours by default; pass -c for face colours.
# RESOLUTION (default 600) is the side of the square image.
render() {
  local in=$1 out=$2
  shift 2
  xvfb-run -a f3d "$in" --output="$out" --resolution="${RESOLUTION:-600},${RESOLUTION:-600}" \
    --scalars=RGBA --comp=-2 --bg-color=1,1,1 --fxaa "$@" >>"$log" 2>&1
  [ -s "$out" ] || { echo "error: f3d wrote no $out (see its output below)" >&2; cat "$log" >&2; exit 1; }
}

# figures NAME MESH [f3d camera options...]: saliency map, our segmentation, SDF segmentation
# (the last one skipped when SDF=no).
figures() {
  local name=$1 mesh=$2
  shift 2
  echo "== $name"
  "$vertex_saliency" "$mesh" "$work/$name-saliency.ply" | tee -a "$log" | grep -E 'saliency:|faces:|time:'
  render "$work/$name-saliency.ply" "$fig/saliency_$name.png" "$@"
  "$segmentation" "$mesh" "$work/$name-segmentation.ply" "$work/$name-saliency.seg" | tee -a "$log" | grep -E 'segments:|time:'
  render "$work/$name-segmentation.ply" "$fig/segmentation_$name.png" -c "$@"
  [ "${SDF:-yes}" = no ] && return
  "$psb" segment "$mesh" "$work/$name-sdf.seg" --method sdf | tee -a "$log" | sed -E 's/, "phases".*"total": \{"wall": ([0-9.]+).*/, "total wall s": \1}/'
  "$figure_tool" color-seg "$mesh" "$work/$name-sdf.seg" "$work/$name-sdf.ply" >>"$log"
  render "$work/$name-sdf.ply" "$fig/sdf_$name.png" -c "$@"
}

# 1. The embedded default mesh (what the examples use without arguments), with the three
#    normalised factors of its vertex saliency.
"$figure_tool" shape default "$work/default.off" >>"$log"
figures default "$work/default.off"
"$figure_tool" factors "$work/default.off" "$work/default-factor"
for factor in protrusion boundary size; do
  RESOLUTION=400 render "$work/default-factor-$factor.ply" "$fig/factor_${factor}_default.png"
done

# 2. Generated shapes: five fingers; weak bumps; a sphere (no protrusion at all).
for shape in starfish bumps sphere; do
  "$figure_tool" shape "$shape" "$work/$shape.off" >>"$log"
done
figures starfish "$work/starfish.off"
figures bumps "$work/bumps.off" --camera-elevation-angle=30 --camera-azimuth-angle=30
SDF=no figures sphere "$work/sphere.off"

# 3. CGAL demo meshes (not copied to the repository).
if [ -f "$demo_data" ]; then
  tar -xzf "$demo_data" -C "$work" data/meshes/elephant.off data/meshes/cow.off \
    data/meshes/hand.off data/meshes/camel.off
  m=$work/data/meshes
  figures elephant "$m/elephant.off" --camera-azimuth-angle=45
  figures cow "$m/cow.off"
  figures hand "$m/hand.off" --camera-azimuth-angle=-90
  figures camel "$m/camel.off" --camera-azimuth-angle=90
  # The README's picture: saliency, this package's segmentation and SDF's, side by side.
  for kind in saliency segmentation sdf; do
    colours=-c
    [ $kind = saliency ] && colours=
    RESOLUTION=300 render "$work/elephant-$kind.ply" "$work/overview-$kind.png" $colours --camera-azimuth-angle=45
  done
  python3 "$here/tools/png_row.py" "$fig/overview_elephant.png" \
    "$work/overview-saliency.png" "$work/overview-segmentation.png" "$work/overview-sdf.png"
else
  echo "warning: $demo_data not found (Debian: apt-get install libcgal-demo): no demo-mesh figures" >&2
fi

echo "Figures written to $fig:"
ls -l "$fig"
