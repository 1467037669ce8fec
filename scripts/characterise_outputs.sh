#!/bin/sh
# Records what `info` and `characterise` write (JSON, CSV, curvature files, stderr summaries, exit codes)
# for the bundled examples, the CLI test inputs, the bad-input corpus and, when ../shared is present, a
# labelled image and a point cloud, so that a refactoring of the particle pipeline behind them can be
# checked for byte-identical output:
#
#   scripts/characterise_outputs.sh BINARY OUT_DIR        # record
#   diff -r OUT_DIR_BEFORE OUT_DIR_AFTER                  # compare two recordings
#
# Every command runs with OUT_DIR as the working directory and relative input paths.
set -u
bin=$(readlink -f "$1")
out=$2
src=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out"
mkdir -p "$out/in"
out=$(cd "$out" && pwd)
cp "$src"/examples/grains/*.stl "$src"/examples/grains/*.ply "$src"/tests/data/cli/*.obj "$src"/tests/data/cli/*.stl "$out/in/"
for f in inverted_orientation.obj nested_shells.obj non_manifold_edge.obj collinear.obj duplicated_faces.obj \
         nan_coordinate.obj single_triangle.stl empty.stl no_faces.obj; do
  cp "$src/tests/data/bad/$f" "$out/in/bad_$f"
done
shared=$src/../shared/data
[ -d "$shared" ] && cp "$shared/images/SegmentedImage.mhd" "$shared/images/SegmentedImage.zraw" \
  "$shared/pointclouds/Block_pointcloud.xyz" "$out/in/"
cd "$out" || exit 1

run() { # run NAME ARGS...: stdout, stderr and exit code of `grainshape ARGS...` into NAME.{out,err,rc}
  name=$1
  shift
  "$bin" "$@" >"$name.out" 2>"$name.err"
  echo $? >"$name.rc"
}
mkdir -p info char
run info/examples info in/*.stl in/*.ply --json info/examples.json
run info/cli info in/cube.obj in/open_cube.obj in/two_cubes.obj in/truncated.stl
run info/bad info in/bad_*
run info/bad_strict info in/bad_* --strict
run info/repair info in/two_cubes.obj in/open_cube.obj in/bad_inverted_orientation.obj in/bad_nested_shells.obj --repair
run info/exact info in/rock_000.ply --exact --density 2650 --no-self-intersections
run char/examples characterise in/*.stl in/*.ply --json char/examples.json --csv char/examples.csv
run char/cli characterise in/cube.obj in/open_cube.obj in/two_cubes.obj in/truncated.stl --csv char/cli.csv
run char/bad characterise in/bad_* --csv char/bad.csv
run char/bad_strict characterise in/bad_* --strict
run char/repair characterise in/two_cubes.obj in/bad_nested_shells.obj in/open_cube.obj --repair --csv char/repair.csv
run char/all characterise in/rock_001.ply in/Dodecahedron.stl --obb all --ellipsoid all --dims min_volume,aabb,ellipsoid_lsq,mvee \
  --curvature meyer --angularity-ellipsoid lsq --csv char/all.csv --curvature-out char/curv.ply
run char/noround characterise in/rock_002.ply in/open_cube.obj --no-roundness --no-inscribed-sphere --no-bounding-sphere \
  --no-orientation-tensor --csv char/noround.csv
run char/noinscribed characterise in/rock_003.ply --no-inscribed-sphere
run char/roughness characterise in/rock_004.ply in/open_cube.obj --roughness-patch 0.3 --roughness-lc 0.5
run char/exact characterise in/Tetrahedron.stl --exact --density 2.5 --obb-budget 0 --obb-tolerance 1e-6
run char/baddims characterise in/cube.obj --dims nowhere
if [ -f in/SegmentedImage.mhd ]; then
  run info/image info in/SegmentedImage.mhd --min-voxels 50
  run char/image characterise in/SegmentedImage.mhd --min-voxels 50 --no-roundness --csv char/image.csv
  run char/image_staircase characterise in/SegmentedImage.mhd --min-voxels 50 --surface staircase --labels 1,2,3
  run char/cloud characterise in/Block_pointcloud.xyz --no-roundness
fi
