// Read a grain and print its form: volume, sphericity, convexity, the exact minimum-volume box's
// dimensions S <= I <= L and the form indices and classes computed from them.
//   form_indices [MESH]      (default: the bundled examples/grains/rock_000.ply)
#include <grainshape/core/io.h>
#include <grainshape/form/characterise.h>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : GRAINSHAPE_EXAMPLES_DIR "/grains/rock_000.ply";
  try {
    const grainshape::Mesh mesh = grainshape::read_mesh(path);
    const grainshape::FormReport form = grainshape::characterise(mesh); // default: min-volume box
    std::printf("%s: volume %.6g, Wadell sphericity %.4f, convexity %.4f\n", path.c_str(), form.mass.volume,
                form.sphericity_wadell, form.convexity);
    for (const grainshape::FormSourceResult& f : form.forms) {
      if (!f.ok()) {
        std::printf("  %s: %s\n", f.name.c_str(), f.error.c_str());
        continue;
      }
      const grainshape::FormIndices& x = *f.value;
      std::printf("  %s: S %.4g  I %.4g  L %.4g\n", f.name.c_str(), x.dimensions.S, x.dimensions.I, x.dimensions.L);
      std::printf("  Zingg %s, Sneed-Folk %s, Angelidakis %s (flatness %.3f, elongation %.3f)\n",
                  grainshape::to_string(x.zingg.shape_class).c_str(), grainshape::to_string(x.sneed_folk_class).c_str(),
                  grainshape::to_string(x.angelidakis.shape_class).c_str(), x.angelidakis.flatness,
                  x.angelidakis.elongation);
    }
  } catch (const std::exception& e) { // grainshape::Error: the message names the file
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
