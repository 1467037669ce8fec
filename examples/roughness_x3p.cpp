// Areal roughness of an X3P file through the ISO chain (form removal -> lambda_s -> lambda_c ->
// ISO 25178-2 parameters). Without an argument it first writes a test surface: a tilted plane plus a
// sinusoid of amplitude A = 1 um and wavelength 50 um (20 whole periods on a 1 mm square), whose Sq
// after removing the plane is A / sqrt(2) = 0.7071 um to within 0.5 % (the least-squares plane also
// takes up a little of the sinusoid).
//   roughness_x3p [FILE.x3p [LAMBDA_C]]   (lambda_c in the file's length unit; default none)
#include <grainshape/roughness/roughness_chain.h>
#include <grainshape/roughness/x3p.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : "";
  try {
    if (path.empty()) {
      grainshape::roughness::HeightMap m;
      const int n = 200;
      m.dx = m.dy = 1e-3 / n; // metres: 5 um steps, 10 per wavelength
      m.z.resize(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double x = j * m.dx, y = i * m.dy;
          m.z(i, j) = 2e-3 * x + 1e-3 * y + 1e-6 * std::sin(2 * M_PI * x / 50e-6);
        }
      path = "sinusoid.x3p";
      grainshape::roughness::write_x3p(path, m);
      std::printf("wrote %s (expected Sq after plane removal: %.4g um)\n", path.c_str(), 1.0 / std::sqrt(2.0));
    }
    const grainshape::roughness::HeightMap map = grainshape::roughness::read_x3p_map(path);
    grainshape::roughness::RoughnessChainOptions o;
    o.form.type = grainshape::roughness::FormType::Plane;
    if (argc > 2) o.lambda_c = std::atof(argv[2]);
    const grainshape::roughness::ArealRoughness r = grainshape::roughness::roughness_chain(map, o);
    std::printf("%s: %lld x %lld points, Sa %.4g  Sq %.4g  Ssk %.3f  Sku %.3f  Sz %.4g %s\n", path.c_str(),
                static_cast<long long>(map.cols()), static_cast<long long>(map.rows()), r.parameters.Sa,
                r.parameters.Sq, r.parameters.Ssk, r.parameters.Sku, r.parameters.Sz, map.units.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
