// Writes gwyddion-2.62-small.gwy with Gwyddion 2.62's own library (libgwyddion20-dev), so that the .gwy reader
// is tested on a file Gwyddion made. Not part of the build:
//   g++ -std=c++17 make_gwyddion_gwy.cpp -o mk -I/usr/include/gwyddion -I/usr/lib/x86_64-linux-gnu/gwyddion/include \
//       $(pkg-config --cflags --libs glib-2.0 gobject-2.0) -lgwyprocess2 -lgwyddion2 && ./mk gwyddion-2.62-small.gwy
#include <libgwyddion/gwycontainer.h>
#include <libgwyddion/gwyserializable.h>
#include <libprocess/gwyprocess.h>
#include <cmath>
#include <cstdio>
int main(int, char** argv) {
  gwy_process_type_init();
  const int nx = 16, ny = 12;
  GwyDataField* f = gwy_data_field_new(nx, ny, 16e-6, 24e-6, FALSE);
  double* d = gwy_data_field_get_data(f);
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < nx; ++j) d[i * nx + j] = 1e-8 * std::sin(0.5 * j) * std::cos(0.3 * i) + 1e-9 * i;
  gwy_data_field_set_xoffset(f, 2e-6);
  gwy_si_unit_set_from_string(gwy_data_field_get_si_unit_xy(f), "m");
  gwy_si_unit_set_from_string(gwy_data_field_get_si_unit_z(f), "m");
  GwyDataField* p = gwy_data_field_new_alike(f, TRUE);
  double* q = gwy_data_field_get_data(p);
  for (int k = 0; k < nx * ny; ++k) q[k] = 0.25 * k;
  gwy_si_unit_set_from_string(gwy_data_field_get_si_unit_z(p), "deg");
  GwyContainer* c = gwy_container_new();
  gwy_container_set_object_by_name(c, "/0/data", f);
  gwy_container_set_const_string_by_name(c, "/0/data/title", (const guchar*)"Topography");
  gwy_container_set_object_by_name(c, "/1/data", p);
  gwy_container_set_const_string_by_name(c, "/1/data/title", (const guchar*)"Phase");
  GByteArray* b = gwy_serializable_serialize(G_OBJECT(c), nullptr);
  FILE* fp = std::fopen(argv[1], "wb");
  std::fwrite("GWYP", 1, 4, fp);
  std::fwrite(b->data, 1, b->len, fp);
  std::fclose(fp);
  return 0;
}
