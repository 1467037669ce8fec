#!/bin/sh
# Records what the `export`, `clump`, `roughness` and `fidelity` commands write (JSON, CSV, engine files,
# stderr summaries) for the bundled examples and a few option combinations, so that a refactoring of the
# workflows behind them can be checked for byte-identical output:
#
#   scripts/workflow_outputs.sh BINARY OUT_DIR            # record
#   diff -r OUT_DIR_BEFORE OUT_DIR_AFTER                  # compare two recordings
#
# Every command runs with OUT_DIR as the working directory and relative input paths, so the recorded
# paths do not depend on where the repository or the build lives. Exit codes are recorded too.
set -u
bin=$(readlink -f "$1")
out=$2
src=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out"
mkdir -p "$out/in"
out=$(cd "$out" && pwd)
cp "$src"/examples/grains/*.stl "$src"/examples/grains/*.ply "$src"/tests/data/cli/cube.obj "$out/in/"
cp "$src"/tests/data/roughness/grid_3x2.xyz "$src"/tests/data/roughness/small_4x3.dat "$src"/tests/data/roughness/small_4x3.x3p \
  "$src"/tests/data/roughness/nonuniform_profile.csv "$out/in/"
cd "$out" || exit 1

# Deterministic synthetic roughness inputs: a sloped, curved sinusoid map with a scratch, and a profile.
/usr/bin/python3 - <<'EOF'
import math
seed = 1
with open("in/scratch.csv", "w") as f:
    f.write("# dx=1 dy=1 units=um\n")
    for i in range(40):
        vals = []
        for j in range(120):
            seed = (seed * 1103515245 + 12345) % 2**31
            vals.append(0.1 * (seed / 2**31 - 0.5) - (3.0 if 60 <= j < 63 else 0.0) + 0.01 * j + 1e-4 * (i - 20) ** 2
                        + 0.3 * math.sin(2 * math.pi * j / 17.0))
        f.write(",".join(repr(v) for v in vals) + "\n")
with open("in/profile.csv", "w") as f:
    f.write("x,z\n")
    for j in range(400):
        f.write(repr(0.5 * j) + ",")
        seed = (seed * 1103515245 + 12345) % 2**31
        f.write(repr(0.2 * math.sin(2 * math.pi * j / 37.0) + 0.05 * (seed / 2**31 - 0.5) + 0.002 * j + (-1.0 if 200 <= j < 203 else 0.0)) + "\n")
EOF

n=0
run() { # run NAME ARGS...: stdout, stderr and exit code of `grainshape ARGS...` into NAME.{out,err,rc}
  name=$1
  shift
  "$bin" "$@" >"$name.out" 2>"$name.err"
  echo $? >"$name.rc"
  n=$((n + 1))
}

# clump: every method, defaults and a few options; CSV and JSON.
mkdir -p clump
run clump/optimised clump in/rock_000.ply --resolution 48 --out clump/optimised.csv
run clump/optimised_restarts clump in/rock_001.ply --method optimised --spheres 6 --resolution 40 --restarts 2 --kmeans-seed 3 --out clump/optimised_restarts.csv
run clump/favier clump in/rock_000.ply --method favier --spheres 4 --out clump/favier.csv
run clump/favier_mean clump in/Dodecahedron.stl --method favier --spheres 3 --distance mean --out clump/favier_mean.csv
run clump/favier_max clump in/rock_002.ply --method favier --spheres 2 --distance max --no-quality
run clump/fm clump in/rock_000.ply --method fm --out clump/fm.csv
run clump/fm_options clump in/Dodecahedron.stl --method fm --spheres 0 --dmin 0.01 --rmin 0.02 --rstep 0.005 --pmax 0.5 --seed 7 --out clump/fm_options.csv --no-quality
run clump/edt clump in/rock_000.ply --method edt --out clump/edt.csv
run clump/edt_options clump in/Tetrahedron.stl --method edt --spheres 6 --div 30 --overlap 0.4 --rmax-ratio 0.8 --rmin 0.001 --out clump/edt_options.csv
run clump/edt_voxel clump in/cube.obj --method edt --spheres 3 --voxel-size 0.05 --no-quality
run clump/favier_bad clump in/cube.obj --method favier --spheres 400

# export: every target, with its kind of input (meshes, clumps, both for vtk).
mkdir -p export
for t in yade-polyhedra yade-potential-block yade-potential-particle lmgc90 blazedem 3dec vtk; do
  run export/$t export in/rock_000.ply in/rock_001.ply in/Dodecahedron.stl --to $t --density 2650 --units mm \
    --out export/$t.file --json export/$t.json
  run export/${t}_pose export in/rock_002.ply --to $t --density 2.65e-9 --units mm --out-units mm --original-pose \
    --name rock --out export/${t}_pose.file --json export/${t}_pose.json
done
for t in yade-clumps lammps liggghts pfc edem mercurydpm vtk; do
  run export/${t}_clumps export clump/optimised.csv clump/favier.csv clump/edt.csv --to $t --density 2650 --units mm \
    --out export/${t}_clumps.file --json export/${t}_clumps.json
  run export/${t}_clumps_pose export clump/fm.csv --to $t --density 2650 --units m --original-pose --name c \
    --out export/${t}_clumps_pose.file --json export/${t}_clumps_pose.json
done
run export/vtk_both export in/rock_003.ply clump/favier.csv --to vtk --density 1000 --units mm --out export/vtk_both.vtk --json export/vtk_both.json
run export/abaqus export in/rock_000.ply in/rock_004.ply --to abaqus --density 2650 --units mm --element-size 0.3 --out export/abaqus.inp --json export/abaqus.json
run export/abaqus_c3d10 export in/Tetrahedron.stl --to abaqus --density 2.65e-9 --units mm --out-units mm --element c3d10 \
  --young 7e4 --poisson 0.25 --original-pose --out export/abaqus_c3d10.inp --json export/abaqus_c3d10.json
run export/abaqus_pose export in/cube.obj --to abaqus --density 2650 --units m --original-pose --out export/abaqus_pose.inp --json export/abaqus_pose.json
(cd export && "$bin" export ../in/rock_001.ply --to lammps --density 1 --units m --json default_out.json >default_out.out 2>default_out.err; echo $? >default_out.rc)
(cd export && "$bin" export ../clump/fm.csv --to pfc --density 1 --units m --json default_clump.json >default_clump.out 2>default_clump.err; echo $? >default_clump.rc)
(cd export && "$bin" export ../in/rock_004.ply --to 3dec --density 1 --units m >default_mesh.out 2>default_mesh.err; echo $? >default_mesh.rc)
run export/unknown export in/rock_000.ply --to nowhere --density 1 --units m
run export/mixed export in/rock_000.ply clump/fm.csv --to lammps --density 1 --units m --out export/mixed.mol --json export/mixed.json
run export/convert convert in/rock_003.ply export/convert.vtk --to vtk --density 2650 --units mm --json export/convert.json
run export/help export --help

# roughness: the test inputs and the synthetic map and profile, each chain option.
mkdir -p roughness
for f in in/grid_3x2.xyz in/small_4x3.dat in/small_4x3.x3p in/nonuniform_profile.csv; do
  b=$(basename "$f" | tr . _)
  run roughness/$b roughness "$f" --form mean
  run roughness/${b}_none roughness "$f" --form none --slope central
done
i=0
for opts in "--form plane" "--form poly2 --lc 30" "--form poly3 --lc 30 --ls 2" "--form sphere --lc 40 --periodic" \
  "--form cylinder --lc 25 --ls 1.5 --slope shape" "--form plane --lc 30 --robust" "--form plane --lc 30 --ls 2 --robust --robust-order 1" \
  "--form poly2 --lc 30 --robust --robust-order 2 --periodic --slope common" "--form none --ls 3"; do
  i=$((i + 1))
  # shellcheck disable=SC2086
  run roughness/map_$i roughness in/scratch.csv $opts
done
i=0
for opts in "--form plane" "--form poly2 --lc 40" "--form poly3 --lc 40 --ls 2 --slope seven" "--form plane --lc 40 --periodic --slope central" \
  "--form plane --lc 40 --robust" "--form poly2 --lc 40 --ls 1.5 --robust --robust-order 2" "--form sphere" "--form mean --slope shape"; do
  i=$((i + 1))
  # shellcheck disable=SC2086
  run roughness/profile_$i roughness in/profile.csv $opts
done
run roughness/batch roughness in/scratch.csv in/profile.csv in/grid_3x2.xyz --form plane --lc 30 --json roughness/batch.json

# fidelity: sweep with CSV, selection with cost saved (faces and spheres), distribution match.
mkdir -p fidelity
run fidelity/sweep fidelity in/rock_000.ply in/Dodecahedron.stl --faces 60,30,12 --spheres 3,6 --method favier,edt --csv fidelity/sweep.csv
run fidelity/select fidelity in/rock_000.ply in/rock_001.ply in/rock_002.ply --faces 60,30 --no-hausdorff --select \
  --tol volume=0.05,angelidakis.flatness=0.05 --out-dir fidelity/models
run fidelity/select_spheres fidelity in/rock_003.ply in/rock_004.ply --faces 40 --spheres 4 --method favier --no-hausdorff --select \
  --tol volume=0.2 --max-spheres 12 --fixed-faces 80 --fixed-spheres 10
run fidelity/match fidelity in/rock_000.ply in/rock_001.ply in/rock_002.ply in/rock_003.ply in/rock_004.ply --faces 40 --no-hausdorff \
  --dims min_volume --match-distribution 40 --bins 3 --match-csv fidelity/match.csv
echo "$n commands recorded in $out"
