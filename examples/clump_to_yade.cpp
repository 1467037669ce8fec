// Build a multi-sphere clump of a grain and write it for YADE: the optimised generator, its exact
// union volume against the grain's, and a textClumps file (metre, density 2650 kg/m^3).
//   clump_to_yade [MESH [OUT.txt [SPHERES]]]   (default: examples/grains/rock_001.ply, rock_001_yade.txt, 10)
#include <grainshape/clump/generate_clump.h>
#include <grainshape/clump/union_properties.h>
#include <grainshape/core/io.h>
#include <grainshape/core/mass_properties.h>
#include <grainshape/export/targets.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : GRAINSHAPE_EXAMPLES_DIR "/grains/rock_001.ply";
  const std::string out = argc > 2 ? argv[2] : "rock_001_yade.txt";
  const int spheres = argc > 3 ? std::atoi(argv[3]) : 10;
  try {
    grainshape::Particle grain{path, "rock_001", grainshape::read_mesh(path)};
    const grainshape::Clump clump = grainshape::generate_clump(grain.mesh, grainshape::ClumpMethod::Optimised, spheres);
    const double v_mesh = grainshape::signed_volume(grain.mesh);
    const double v_clump = grainshape::union_properties(clump).volume; // exact, overlaps counted once
    std::printf("%s: %lld spheres, clump volume %.6g = %.2f %% of the grain's %.6g\n", path.c_str(),
                static_cast<long long>(clump.size()), v_clump, 100 * v_clump / v_mesh, v_mesh);

    grainshape::ExportOptions options;
    options.input_unit = grainshape::LengthUnit::Metre; // the mesh's coordinates are metres here
    options.density = 2650;
    const grainshape::ExportReport report = grainshape::write_export("yade-clumps", {}, {clump}, out, options);
    for (const std::string& f : report.files) std::printf("wrote %s\n", f.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
