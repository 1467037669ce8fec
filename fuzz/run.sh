#!/usr/bin/env bash
# Runs one harness (gltf, 3mf, ply, obj, xyz; height data: surface_<ext> for ext in al3d plu sur nms frt di
# mi opd opdx gwy tmd hfm txt x3p dat) for SECONDS (default 300) at lowest priority, seeded with the matching files
# of tests/data/readers, tests/data/bad, examples/grains, tests/data/roughness(/formats) and
# ../shared/data/roughness(/formats) (copied into build-fuzz/corpus/<format>, which keeps growing across runs).
# Findings land in build-fuzz/artifacts/<format>/.
#   fuzz/run.sh ply 300 [extra libFuzzer flags...]
#   fuzz/run.sh surface_al3d 120
set -euo pipefail
cd "$(dirname "$0")/.."
fmt=$1
seconds=${2:-300}
shift $(( $# >= 2 ? 2 : 1 ))
dir=${GRAINSHAPE_FUZZ_DIR:-build-fuzz}
corpus=$dir/corpus/$fmt
mkdir -p "$corpus" "$dir/artifacts/$fmt"
case $fmt in
  gltf) globs="*.gltf *.glb" ;;
  3mf) globs="*.3mf" ;;
  ply) globs="*.ply" ;;
  obj) globs="*.obj" ;;
  xyz) globs="*.xyz *.pwn" ;;
  surface_*) globs="*.${fmt#surface_}" ;;
  *) echo "unknown format $fmt" >&2; exit 2 ;;
esac
for d in tests/data/readers tests/data/bad examples/grains tests/data/roughness tests/data/roughness/formats \
  ../shared/data/roughness ../shared/data/roughness/formats; do
  for g in $globs; do
    for f in "$d"/$g; do [ -f "$f" ] && cp "$f" "$corpus/seed_$(basename "$f" | tr ' ' _)"; done
  done
done
if [ "$fmt" = 3mf ]; then
  # The model XML of each 3MF seed as a seed of its own (the harness stores non-zip input as the model part).
  /usr/bin/python3 - "$corpus" tests/data/readers/*.3mf tests/data/bad/*.3mf <<'PY'
import sys, zipfile, pathlib
out = pathlib.Path(sys.argv[1])
for f in sys.argv[2:]:
    try:
        with zipfile.ZipFile(f) as z:
            for n in z.namelist():
                if n.endswith(".model"):
                    (out / ("seedxml_" + pathlib.Path(f).stem + ".model")).write_bytes(z.read(n))
    except zipfile.BadZipFile:
        pass
PY
fi
exec nice -n 19 "$dir/fuzz_$fmt" -rss_limit_mb=2048 -timeout=10 -max_total_time="$seconds" -print_final_stats=1 \
  -artifact_prefix="$dir/artifacts/$fmt/" "$@" "$corpus"
