#!/usr/bin/env bash
# Run the validation programs of a build tree (default build/) and draw their charts.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
mkdir -p "$here/results"
"$build/validation/mass_properties_accuracy" 1000000 > "$here/results/mass_properties_accuracy.csv"
"$build/validation/convex_hull_cost" > "$here/results/convex_hull_cost.csv"
"$build/validation/obb_benchmark" "$here/results/obb_benchmark.csv"
"$build/validation/ellipsoid_benchmark" "$here/results/ellipsoid_benchmark.csv"
"$build/validation/roughness_filter_speed" > "$here/results/roughness_filter_speed.csv"
[ -x "$build/validation/robust_filter_speed" ] && "$build/validation/robust_filter_speed" > "$here/results/robust_filter_speed.csv"
[ -x "$build/validation/roughness_agreement" ] && "$build/validation/roughness_agreement" "$here/results/roughness_agreement.csv" "$here/../../shared/data"
[ -x "$build/validation/clump_accuracy" ] && (cd "$here/results" && "$build/validation/clump_accuracy" "$here/../../shared/data")
[ -x "$build/validation/curvature_accuracy" ] && "$build/validation/curvature_accuracy" > "$here/results/curvature_accuracy.csv"
[ -x "$build/validation/roundness_speed" ] && "$build/validation/roundness_speed" "$here/results/roundness_speed.csv" "$here/../../shared/data" \
  && /usr/bin/python3 "$here/plot_roundness_speed.py"
if [ -x "$build/validation/image_surfaces" ]; then
  # Peers (skimage, VTK) mesh the same images; their meshes are measured by the same functions as ours.
  images=$(mktemp -d)
  "$build/validation/image_surfaces" /dev/null --write-images "$images" --images-only
  /usr/bin/python3 "$here/image_surfaces_peers.py" "$images"
  cp "$images/peer_times.csv" "$here/results/image_surfaces_peer_times.csv"
  "$build/validation/image_surfaces" "$here/results/image_surfaces.csv" --peers "$images" --sigmas 1,1.5,2,3
  rm -rf "$images"
fi
[ -x "$build/validation/image_noise_blur" ] && "$build/validation/image_noise_blur" "$here/results/image_noise_blur.csv"
[ -x "$build/validation/image_noise_blur" ] && "$build/validation/image_noise_blur" "$here/results/image_noise_blur_staircase.csv" --surface staircase
[ -x "$build/validation/image_noise_blur" ] && "$build/validation/image_noise_blur" "$here/results/image_noise_blur_before_staircase.csv" --noise-before-blur --surface staircase
[ -x "$build/validation/image_noise_blur" ] && "$build/validation/image_noise_blur" "$here/results/image_noise_blur_before.csv" --noise-before-blur
[ -x "$build/validation/shape_distribution_matching" ] && "$build/validation/shape_distribution_matching" "$here/../../shared/data" "$here/results"
[ -x "$build/validation/ternary_emd_speed" ] && "$build/validation/ternary_emd_speed" > "$here/results/ternary_emd_speed.csv"
[ -x "$build/validation/form_stability" ] && "$build/validation/form_stability" "$here/../examples/grains" > "$here/results/form_stability.csv"
[ -x "$build/validation/fidelity_sweep" ] && "$build/validation/fidelity_sweep" "$here/results" "$here/../../shared/data"
[ -x "$build/validation/far_from_origin" ] && "$build/validation/far_from_origin" > "$here/results/far_from_origin.csv"
[ -x "$build/validation/extreme_shapes" ] && "$build/validation/extreme_shapes" > "$here/results/extreme_shapes.csv"
[ -x "$build/validation/inscribed_sphere_speed" ] && "$build/validation/inscribed_sphere_speed" "$here/results/inscribed_sphere_speed.csv" \
  "$here/../examples/images/synthetic_sample.mhd" --limit 80 --rotations 1 \
  "$here"/../../shared/data/synthetic_grains/rock_0*.ply "$here"/../../shared/data/synthetic_grains/sh_grain_00*.ply \
  "$here"/../../shared/data/synthetic_grains/sh_grain_01*.ply
if [ -x "$build/validation/throughput" ]; then
  # Stage times against faces beside CGAL, Open3D and skimage, on generated inputs (65 MB STL, 54 MB image).
  tp=$(mktemp -d)
  "$build/validation/throughput_inputs" "$tp"
  "$build/validation/throughput" "$here/results/throughput.csv" "$tp" --image "$tp/grains_300.mhd" --shared "$here/../../shared/data"
  /usr/bin/python3 "$here/throughput_peers.py" "$here/results/throughput.csv" "$tp" --shared "$here/../../shared/data" --image "$tp/grains_300.mhd"
  /usr/bin/python3 "$here/plot_throughput.py" > /dev/null
  rm -rf "$tp"
fi
/usr/bin/python3 "$here/plot.py"
