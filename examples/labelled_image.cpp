// Characterise the grains of a labelled 3-D image (a micro-CT segmentation): each label becomes a closed,
// smooth surface (docs/imaging.md) and is characterised like any mesh. Without an argument it writes a
// small test image first: two touching ellipsoids (labels 1 and 2) of 18 x 12 x 9 voxels' semi-axes, on
// 10 um voxels, as MetaImage.
//   labelled_image [IMAGE (.mhd .tif .nrrd, a folder of TIFF slices)]
#include <grainshape/form/characterise.h>
#include <grainshape/imaging/image_io.h>
#include <grainshape/imaging/load_particles.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : "";
  try {
    if (path.empty()) {
      grainshape::imaging::LabelImage im;
      im.dims = {80, 30, 24};
      im.voxel_size = Eigen::Vector3d::Constant(10e-6); // metres
      im.labels.assign(static_cast<std::size_t>(im.num_voxels()), 0);
      for (std::int64_t k = 0; k < im.dims[2]; ++k)
        for (std::int64_t j = 0; j < im.dims[1]; ++j)
          for (std::int64_t i = 0; i < im.dims[0]; ++i) {
            const double y = (j - 14.5) / 12, z = (k - 11.5) / 9;
            const double x1 = (i - 21.3) / 18, x2 = (i - 56.7) / 18;
            if (x1 * x1 + y * y + z * z <= 1) im.labels.set(im.index(i, j, k), 1);
            else if (x2 * x2 + y * y + z * z <= 1) im.labels.set(im.index(i, j, k), 2);
          }
      path = "two_grains.mhd";
      grainshape::imaging::write_metaimage(path, im);
      const double a = 180e-6, b = 120e-6, c = 90e-6;
      std::printf("wrote %s: ellipsoids of volume %.4g m^3 each\n", path.c_str(), 4.0 / 3.0 * M_PI * a * b * c);
    }
    const grainshape::imaging::ParticleInput in = grainshape::imaging::load_particles(path);
    for (std::size_t i = 0; i < in.particles.size(); ++i) {
      const grainshape::imaging::ImageParticleInfo& info = *in.info[i].image;
      const grainshape::FormReport form = grainshape::characterise(in.particles[i].mesh);
      std::printf("%s: %lld voxels%s, volume %.4g (voxels %.4g), sphericity %.4f, convexity %.4f\n",
                  in.particles[i].name.c_str(), static_cast<long long>(info.statistics.voxel_count),
                  info.under_resolved ? " (under-resolved)" : "", form.mass.volume, info.voxel_volume,
                  form.sphericity_wadell, form.convexity);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
