// Agreement table of the roughness module against published reference values :
// ISO 25178-2 areal parameters of the shared instrument files against Gwyddion 2.62's processing library
// (gwy_data_field_get_stats, _get_min_max, _get_surface_slope, _get_surface_area; no levelling, no filter)
// and SurfaceTopography's own tests, SHAPE's published Texture values, and closed forms on synthetic
// surfaces. Every reference value is copied as printed in ../shared/data/SOURCES.md (or derived in closed
// form here), so each row also carries the reference's printed precision: half a unit in its last printed
// digit, relative to the value. Ours agrees "to the printed digits" when |relative difference| ≤ that.
//
// Where Gwyddion's processing library is installed (Debian libgwyddion20-dev; found by validation/CMakeLists),
// the program also calls it live on the same maps and on synthetic square maps ("Gwyddion 2.62 (live)":
// gwy_data_field_get_stats, _get_min_max, _get_surface_slope, _get_surface_area, and the Gaussian filter
// gwy_data_field_filter_gaussian with σ = αλc/√(2π) against ours away from the borders).
//
// The instrument-format readers (../shared/data/roughness/formats, SurfaceTopography's example files) are compared
// with the grid sizes, physical sizes and RMS heights SurfaceTopography's tests (test/IO/test_<format>.py) state
// for those files. Gwyddion cannot take part there: Debian's libgwyddion20 has the processing library but not
// Gwyddion's file modules (they come with the gwyddion application package), so no live read is possible.
//
// Usage: roughness_agreement OUT.csv [SHARED_DATA_DIR]  (default: the ../shared/data beside the source
// tree). When the shared files are absent the shared rows are skipped with a note on stderr; the
// synthetic rows are always written.
// CSV: surface,source,parameter,ours,reference,relative_difference,tolerance,within_tolerance,processing
// (relative_difference = (ours − reference)/|reference|; the absolute difference where the reference is 0.
// tolerance: half a unit of the reference's last printed digit; 1e-12 for closed forms and live Gwyddion
// values, the rounding allowance of double computations summed in different orders (for Sdr, 1e-12 of the
// area ratio 1 + Sdr it is computed from); 1e-5 for the filter against Gwyddion's truncated kernel.)
#include <grainshape/roughness/areal_parameters.h>
#include <grainshape/roughness/form_removal.h>
#include <grainshape/roughness/gaussian_filter.h>
#include <grainshape/roughness/grid_text.h>
#include <grainshape/roughness/metropro.h>
#include <grainshape/roughness/profile_parameters.h>
#include <grainshape/roughness/profile_text.h>
#include <grainshape/roughness/surface_io.h>
#include <grainshape/roughness/x3p.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>

#ifdef GRAINSHAPE_HAVE_GWYDDION
#include <libgwyddion/gwycontainer.h>
#include <libgwyddion/gwyserializable.h>
#include <libprocess/gwyprocess.h>
#endif

using namespace grainshape::roughness;

namespace {

std::FILE* out = nullptr;
int rows_written = 0, rows_outside = 0;

/// Half a unit of the last printed digit of `printed`, relative to its value.
double printed_precision(const std::string& printed) {
  if (printed == "exact") return 0;
  const std::size_t e = printed.find_first_of("eE");
  const std::string mant = printed.substr(0, e);
  const int exp10 = e == std::string::npos ? 0 : std::atoi(printed.c_str() + e + 1);
  const std::size_t dot = mant.find('.');
  const int decimals = dot == std::string::npos ? 0 : int(mant.size() - dot - 1);
  return 0.5 * std::pow(10.0, exp10 - decimals) / std::abs(std::stod(printed));
}

/// `printed`: the reference as printed, or "exact" for `exact_value` (a closed form or a live library value,
/// compared within `tolerance`).
/// The difference is relative to max(|reference|, scale): scale 1 for a dimensionless index that is ~0
/// (Ssk of a symmetric surface), so that two roundings of 0 compare by their absolute difference.
void row(const char* surface, const char* source, const char* parameter, double ours, const std::string& printed, const char* processing,
         double exact_value = NAN, double tolerance = 1e-12, double scale = 0) {
  const double ref = printed == "exact" ? exact_value : std::stod(printed);
  const double den = std::max(std::abs(ref), scale);
  const double rel = den == 0 ? ours : (ours - ref) / den; // zero reference: the absolute difference
  const double prec = printed == "exact" ? tolerance : printed_precision(printed);
  const bool within = std::abs(rel) <= prec * (1 + 1e-9);
  rows_outside += within ? 0 : 1;
  if (!within) std::fprintf(stderr, "roughness_agreement: %s %s %s outside: %.3e\n", surface, source, parameter, rel);
  ++rows_written;
  std::fprintf(out, "%s,%s,%s,%.12g,%.12g,%.3e,%.3e,%s,%s\n", surface, source, parameter, ours, ref, rel, prec, within ? "yes" : "no",
               processing);
}

#ifdef GRAINSHAPE_HAVE_GWYDDION
/// Our parameters against Gwyddion's library on the same map (no levelling, no filter; Sdq compared on square
/// maps only, where Gwyddion's pooled forward differences equal SlopeScheme::Forward).
void gwyddion_rows(const char* surface, const HeightMap& m) {
  const int nx = int(m.cols()), ny = int(m.rows());
  GwyDataField* f = gwy_data_field_new(nx, ny, nx * m.dx, ny * m.dy, FALSE);
  double* d = gwy_data_field_get_data(f);
  for (Eigen::Index k = 0; k < m.z.size(); ++k) d[k] = m.z.data()[k];
  gdouble avg, ra, rms, skew, kurt, mn, mx;
  gwy_data_field_get_stats(f, &avg, &ra, &rms, &skew, &kurt);
  gwy_data_field_get_min_max(f, &mn, &mx);
  ArealOptions ao;
  ao.autocorrelation = false;
  const ArealParameters p = areal_parameters(m, ao);
  const char* g = "Gwyddion 2.62 (live)";
  const char* raw = "mean removed; no filter";
  row(surface, g, "Sa", p.Sa, "exact", raw, ra);
  row(surface, g, "Sq", p.Sq, "exact", raw, rms);
  row(surface, g, "Ssk", p.Ssk, "exact", raw, skew, 1e-12, 1.0);
  row(surface, g, "Sku", p.Sku, "exact", raw, kurt + 3);
  row(surface, g, "Sp", p.Sp, "exact", raw, mx - avg);
  row(surface, g, "Sv", p.Sv, "exact", raw, avg - mn);
  row(surface, g, "Sz", p.Sz, "exact", raw, mx - mn);
  if (nx == ny) row(surface, g, "Sdq", p.Sdq, "exact", "forward differences", gwy_data_field_get_surface_slope(f));
  // Sdr is the area ratio minus 1: its tolerance is that of the ratio (cancellation when Sdr is small).
  const double sdr = gwy_data_field_get_surface_area(f) / (nx * m.dx * ny * m.dy) - 1;
  row(surface, g, "Sdr", p.Sdr, "exact", raw, sdr, 1e-12 * (1 + sdr) / sdr);
  g_object_unref(f);
}

/// Our Gaussian low-pass against Gwyddion's (σ = αλc/√(2π) pixels, square pixels) beyond λc from the borders,
/// where the edge treatments (ours renormalised, Gwyddion's mirrored) no longer matter: max |difference| over
/// the map's height range. Gwyddion truncates its kernel, hence the looser tolerance.
void gwyddion_filter_row(const char* surface, const HeightMap& m, double lc_pixels) {
  const int nx = int(m.cols()), ny = int(m.rows());
  GwyDataField* f = gwy_data_field_new(nx, ny, nx * m.dx, ny * m.dy, FALSE);
  double* d = gwy_data_field_get_data(f);
  for (Eigen::Index k = 0; k < m.z.size(); ++k) d[k] = m.z.data()[k];
  const double alpha = std::sqrt(std::log(2.0) / std::numbers::pi);
  gwy_data_field_filter_gaussian(f, alpha * lc_pixels / std::sqrt(2 * std::numbers::pi));
  const HeightMap w = gaussian_lowpass(m, lc_pixels * m.dx);
  const int b = int(std::ceil(lc_pixels));
  double worst = 0;
  for (int i = b; i < ny - b; ++i)
    for (int j = b; j < nx - b; ++j) worst = std::max(worst, std::abs(w.z(i, j) - d[i * nx + j]));
  g_object_unref(f);
  const std::string what = "Gaussian low-pass lambda_c = " + std::to_string(int(lc_pixels)) + " dx: max |diff| / range";
  row(surface, "Gwyddion 2.62 (live)", what.c_str(), worst / (m.z.maxCoeff() - m.z.minCoeff()), "exact",
      "gwy_data_field_filter_gaussian; interior beyond lambda_c from the borders", 0.0, 1e-5);
}

/// Our .gwy reader on a file Gwyddion's own library serialises (a GwyContainer with two GwyDataFields, titles,
/// SI units, an x offset), as Gwyddion's file module writes it after the "GWYP" magic: sizes, offsets and every
/// height must come back exactly, and the non-length channel keep its unit.
void gwyddion_gwy_rows(const HeightMap& m, const std::filesystem::path& scratch) {
  const int nx = int(m.cols()), ny = int(m.rows());
  GwyDataField* f = gwy_data_field_new(nx, ny, nx * m.dx, ny * m.dy, FALSE);
  double* d = gwy_data_field_get_data(f);
  for (Eigen::Index k = 0; k < m.z.size(); ++k) d[k] = m.z.data()[k];
  gwy_data_field_set_xoffset(f, 3 * m.dx);
  gwy_si_unit_set_from_string(gwy_data_field_get_si_unit_xy(f), "m");
  gwy_si_unit_set_from_string(gwy_data_field_get_si_unit_z(f), "m");
  GwyDataField* phase = gwy_data_field_new_alike(f, TRUE);
  gwy_data_field_fill(phase, 42.0);
  gwy_si_unit_set_from_string(gwy_data_field_get_si_unit_z(phase), "deg");
  GwyContainer* c = gwy_container_new();
  gwy_container_set_object_by_name(c, "/0/data", f);
  gwy_container_set_const_string_by_name(c, "/0/data/title", reinterpret_cast<const guchar*>("Height"));
  gwy_container_set_object_by_name(c, "/1/data", phase);
  gwy_container_set_const_string_by_name(c, "/1/data/title", reinterpret_cast<const guchar*>("Phase"));
  GByteArray* bytes = gwy_serializable_serialize(G_OBJECT(c), nullptr);
  const std::string path = (scratch / "roughness_agreement_gwyddion.gwy").string();
  std::FILE* fp = std::fopen(path.c_str(), "wb");
  if (!fp) throw std::runtime_error("cannot write " + path);
  std::fwrite("GWYP", 1, 4, fp);
  std::fwrite(bytes->data, 1, bytes->len, fp);
  std::fclose(fp);
  g_byte_array_free(bytes, TRUE);
  const HeightMap r = std::get<HeightMap>(read_surface(path));
  const HeightMap p = std::get<HeightMap>(read_surface(path, {"Phase"}));
  double worst = 0;
  for (Eigen::Index k = 0; k < m.z.size(); ++k) worst = std::max(worst, std::abs(r.z.data()[k] - m.z.data()[k]));
  const char* g = "Gwyddion 2.62 (live)";
  const char* proc = "GwyContainer serialised by libgwyddion, read by read_gwyddion_gwy";
  const char* s = "random 300x300 as .gwy";
  row(s, g, "columns", double(r.cols()), "exact", proc, double(nx), 0);
  row(s, g, "rows", double(r.rows()), "exact", proc, double(ny), 0);
  row(s, g, "dx", r.dx, "exact", proc, gwy_data_field_get_dx(f));
  row(s, g, "dy", r.dy, "exact", proc, gwy_data_field_get_dy(f));
  row(s, g, "x offset", r.x0, "exact", proc, gwy_data_field_get_xoffset(f));
  row(s, g, "max |z read - z written|", worst, "exact", proc, 0.0, 0);
  row(s, g, "phase channel value (deg)", p.z(7, 11), "exact", "value unit kept: deg", 42.0, 0);
  g_object_unref(c);
  g_object_unref(phase);
  g_object_unref(f);
}

/// Synthetic square maps: a 2-D sinusoid and a seeded random surface with a Gaussian correlation.
void gwyddion_synthetic_rows() {
  using std::numbers::pi;
  HeightMap s;
  s.z.resize(256, 256);
  s.dx = s.dy = 1e-6;
  for (Eigen::Index i = 0; i < 256; ++i)
    for (Eigen::Index j = 0; j < 256; ++j) s.z(i, j) = 2e-6 * std::sin(2 * pi * double(j) / 64) * std::sin(2 * pi * double(i) / 64);
  gwyddion_rows("A sin(kx) sin(ky) 256x256", s);
  HeightMap r;
  r.z.resize(300, 300);
  r.dx = r.dy = 0.5;
  unsigned seed = 12345;
  for (Eigen::Index k = 0; k < r.z.size(); ++k) {
    seed = seed * 1664525u + 1013904223u;
    r.z.data()[k] = double(seed >> 8) / double(1u << 24) - 0.5;
  }
  r = gaussian_lowpass(r, 4.0); // correlation length ~λc/2
  gwyddion_rows("random 300x300 (low-passed white noise)", r);
  gwyddion_gwy_rows(r, std::filesystem::temp_directory_path());
  gwyddion_filter_row("random 300x300 (low-passed white noise)", r, 20);
  gwyddion_filter_row("A sin(kx) sin(ky) 256x256", s, 40);
}
#endif

void shared_rows(const std::filesystem::path& dir) {
  const auto have = [&](const char* f) {
    if (std::filesystem::exists(dir / f)) return true;
    std::fprintf(stderr, "roughness_agreement: %s absent: its rows skipped\n", (dir / f).string().c_str());
    return false;
  };
  ArealOptions ao;
  ao.autocorrelation = false;
  if (have("x3p-2.x3p")) {
    const HeightMap m = read_x3p_map((dir / "x3p-2.x3p").string());
    const ArealParameters p = areal_parameters(m, ao);
    const char* s = "x3p-2.x3p";
    const char* g = "Gwyddion 2.62";
    const char* raw = "mean removed; no filter";
    row(s, g, "Sa", p.Sa, "6.19546557e-08", raw);
    row(s, g, "Sq", p.Sq, "7.72803327e-08", raw);
    row(s, g, "Ssk", p.Ssk, "-0.346788601", raw);
    row(s, g, "Sku-3 (excess)", p.Sku - 3, "-0.0580662647", raw);
    row(s, g, "Sp", p.Sp, "2.42407338e-07", raw);
    row(s, g, "Sv", p.Sv, "3.11928862e-07", raw);
    row(s, g, "Sz", p.Sz, "5.543362e-07", raw);
    row(s, g, "Sdq", p.Sdq, "0.0620740475", "forward differences (SlopeScheme::Forward)");
    row(s, g, "Sdr [%]", 100 * p.Sdr, "0.188736772", raw);
    row(s, "SurfaceTopography", "rms_height", p.Sq, "7.728033273597876e-08", raw);
    row(s, "SurfaceTopography", "rms_gradient", root_mean_square_gradient(m, SlopeScheme::ForwardCommonGrid), "0.062070074",
        "forward differences on the common (M-1)(N-1) grid");
#ifdef GRAINSHAPE_HAVE_GWYDDION
    gwyddion_rows(s, m);
#endif
  }
  if (have("Texture_512.csv")) {
    const HeightMap m = read_grid_text((dir / "Texture_512.csv").string());
    const ArealParameters p = areal_parameters(m, ao);
    const char* s = "Texture_512.csv";
    const char* g = "Gwyddion 2.62";
    const char* raw = "mean removed; no filter";
    row(s, g, "Sa", p.Sa, "7.95318817e-04", raw);
    row(s, g, "Sq", p.Sq, "9.99999997e-04", raw);
    row(s, g, "Ssk", p.Ssk, "-0.0523164859", raw);
    row(s, g, "Sku", p.Sku, "3.01793546", raw);
    row(s, g, "Sp", p.Sp, "0.004184034", raw);
    row(s, g, "Sv", p.Sv, "0.00364895779", raw);
    row(s, g, "Sz", p.Sz, "0.00783299179", raw);
    row(s, g, "Sdq", p.Sdq, "0.900737003", "forward differences (SlopeScheme::Forward)");
    row(s, g, "Sdr [%]", 100 * p.Sdr, "30.600395", raw);
    row(s, "SHAPE (issue 5)", "Sq", p.Sq, "1.0000e-3", raw);
    row(s, "SHAPE (issue 5)", "Sa", p.Sa, "7.9532e-4", raw);
    row(s, "SHAPE (issue 5)", "Sku", p.Sku, "3.0179", raw);
    row(s, "SHAPE (issue 5)", "Ssk", p.Ssk, "-0.05232", raw);
    row(s, "SHAPE (issue 5)", "Sdq", root_mean_square_gradient(m, SlopeScheme::ShapeNormalisation), "0.90162",
        "SHAPE's normalisation (SlopeScheme::ShapeNormalisation)");
#ifdef GRAINSHAPE_HAVE_GWYDDION
    gwyddion_rows(s, m);
#endif
  }
  if (have("dektak-1.csv")) {
    const Profile pr = read_profile_text((dir / "dektak-1.csv").string());
    ProfileOptions po;
    po.piecewise_linear = true;
    const ProfileParameters r = profile_parameters(pr, po);
    const char* proc = "whole profile; no detrending; linear interpolant through the printed x";
    row("dektak-1.csv", "SurfaceTopography", "Rq (rms_height) [um]", r.Rq, "4.763596", proc);
    row("dektak-1.csv", "SurfaceTopography", "Rdq (rms_slope)", r.Rdq, "0.015448", proc);
  }
  if (have("metropro-1.dat")) {
    const HeightMap m = read_metropro((dir / "metropro-1.dat").string());
    FormOptions f;
    f.type = FormType::Polynomial;
    f.degree = 2;
    row("metropro-1.dat", "SurfaceTopography", "Sq raw", areal_parameters(m, ao).Sq, "7.528822e-08", "mean removed");
    row("metropro-1.dat", "SurfaceTopography", "Sq after poly2", areal_parameters(remove_form(m, f).residual, ao).Sq, "3.911386e-09",
        "2nd-order polynomial removed");
  }
}

/// SurfaceTopography's rms_height_from_profile: every line along x minus its own mean, RMS over all points.
double rms_profile(const HeightMap& m) {
  double s = 0;
  long long n = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    double mean = 0;
    long long k = 0;
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m.is_valid(i, j)) mean += m.z(i, j), ++k;
    if (k == 0) continue;
    mean /= double(k);
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m.is_valid(i, j)) s += (m.z(i, j) - mean) * (m.z(i, j) - mean), ++n;
  }
  return std::sqrt(s / double(n));
}

HeightMap transposed(const HeightMap& m) {
  HeightMap t = m;
  t.z = m.z.transpose();
  if (m.has_mask()) t.valid = m.valid.transpose();
  std::swap(t.dx, t.dy);
  return t;
}

/// The instrument samples against SurfaceTopography's test values (lengths converted to the unit they print).
void format_rows(const std::filesystem::path& dir) {
  const auto have = [&](const char* f) {
    if (std::filesystem::exists(dir / f)) return true;
    std::fprintf(stderr, "roughness_agreement: %s absent: its rows skipped\n", (dir / f).string().c_str());
    return false;
  };
  const auto map = [&](const char* f) { return std::get<HeightMap>(read_surface((dir / f).string())); };
  ArealOptions ao;
  ao.autocorrelation = false;
  FormOptions curv;
  curv.type = FormType::Polynomial;
  curv.degree = 2;
  const char* st = "SurfaceTopography";
  const char* raw = "mean removed";
  const char* prof = "each line along x minus its mean";
  const char* quad = "quadratic (detrend 'curvature') removed";
  if (have("al3d-1.al3d")) {
    const HeightMap m = map("al3d-1.al3d");
    const char* s = "al3d-1.al3d";
    row(s, st, "physical size x [m]", m.dx * double(m.cols()), "8.76054e-05", "200 points");
    row(s, st, "physical size y [m]", m.dy * double(m.rows()), "0.000129655992", "296 points");
    const char* f32 =
        "SurfaceTopography sums in float32 (the file's type): tolerance 5e-6, numpy float64 = ours to 1e-12";
    row(s, st, "rms_height_from_area [m]", areal_parameters(m, ao).Sq, "exact", f32, 7.688266102603082e-06, 5e-6);
    row(s, st, "rms_height_from_profile x [m]", rms_profile(m), "exact", f32, 3.915731160953795e-06, 5e-6);
    row(s, st, "rms_height_from_profile y [m]", rms_profile(transposed(m)), "exact", f32, 6.620876133506353e-06, 5e-6);
  }
  if (have("plu-1.plu")) {
    const HeightMap m = map("plu-1.plu");
    const HeightMap c = remove_form(m, curv).residual;
    const char* s = "plu-1.plu";
    row(s, st, "physical size x [um]", 1e6 * m.dx * double(m.cols()), "1274.880066", "768 points");
    row(s, st, "physical size y [um]", 1e6 * m.dy * double(m.rows()), "956.160049", "576 points");
    row(s, st, "rms_height_from_area [um]", 1e6 * areal_parameters(m, ao).Sq, "2.834391", raw);
    row(s, st, "rms_height_from_profile [um]", 1e6 * rms_profile(m), "2.833895", prof);
    row(s, st, "rms_height_from_area [um]", 1e6 * areal_parameters(c, ao).Sq, "0.01818", quad);
    row(s, st, "rms_height_from_profile [um]", 1e6 * rms_profile(c), "0.018167", quad);
  }
  if (have("frt-1.frt")) {
    const HeightMap m = map("frt-1.frt");
    const HeightMap c = remove_form(m, curv).residual;
    const char* s = "frt-1.frt";
    row(s, st, "physical size x [m]", m.dx * double(m.cols()), "0.012", "500 points");
    row(s, st, "physical size y [m]", m.dy * double(m.rows()), "0.012", "500 points");
    const char* unexplained =
        "NOT reproduced: the layout of their reader gives ours (numpy too); docs/roughness.md FRT";
    row(s, st, "rms_height_from_area [m]", areal_parameters(m, ao).Sq, "2.047476e-05", unexplained);
    row(s, st, "rms_height_from_profile [m]", rms_profile(m), "1.23256e-05", unexplained);
    row(s, st, "rms_height_from_area [m]", areal_parameters(c, ao).Sq, "3.463934e-06", unexplained);
    row(s, st, "rms_height_from_profile [m]", rms_profile(c), "1.248258e-06", unexplained);
  }
  if (have("sur-2.sur")) {
    const HeightMap m = map("sur-2.sur");
    row("sur-2.sur", st, "non-measured points", double(m.z.size() - valid_count(m)), "exact",
        "special points below zmin", 117, 0);
  }
  if (have("mi-1.mi")) {
    const HeightMap m = map("mi-1.mi");
    row("mi-1.mi", st, "physical size x [m]", m.dx * double(m.cols()), "2e-05", "256 points");
    row("mi-1.mi", st, "heights[0, 0] [um]", 1e6 * m.z(0, 0), "-0.4986900329589844", "Topography channel, y up");
  }
  if (have("opd-1.opd")) {
    const HeightMap m = map("opd-1.opd");
    row("opd-1.opd", st, "physical size x [mm]", 1e3 * m.dx * double(m.cols()), "0.125909140", "640 points");
    row("opd-1.opd", st, "physical size y [mm]", 1e3 * m.dy * double(m.rows()), "0.094431855", "480 points");
  }
  if (have("tmd-1.tmd")) {
    const HeightMap m = map("tmd-1.tmd");
    row("tmd-1.tmd", st, "physical size x [um]", 1e6 * m.dx * double(m.cols()), "exact", "their rtol 1e-3", 18.9566,
        1e-3);
  }
  if (have("hfm-1.hfm")) {
    const Profile p = std::get<Profile>(read_surface((dir / "hfm-1.hfm").string()));
    row("hfm-1.hfm", st, "physical size [mm]", 1e3 * p.dx * double(p.size()), "4.8", "9600 points");
    row("hfm-1.hfm", st, "rms_height_from_profile [mm]", 1e3 * profile_parameters(p).Rq, "exact",
        "mean removed; their rtol 1e-3", 0.000906, 1e-3);
    row("hfm-1.hfm", st, "rms_height_from_profile [mm]", 1e3 * profile_parameters(remove_form(p, 2)).Rq, "exact",
        "quadratic removed; their rtol 1e-3", 0.000138, 1e-3);
  }
  for (const char* g : {"gwyddion-export-english.txt", "gwyddion-export-german.txt"})
    if (have(g)) {
      const HeightMap m = map(g);
      row(g, st, "physical size x [m]", m.dx * double(m.cols()), "exact", "12.34 um in the header", 12.34e-6);
      row(g, st, "physical size y [m]", m.dy * double(m.rows()), "exact", "5678.9 nm in the header", 5678.9e-9);
    }
}

void synthetic_rows() {
  using std::numbers::pi;
  // z = A sin(2πx/λ) on 64 × 1024 nodes, λ = 128 dx: whole periods, so the discrete means are the exact ones.
  const double A = 10, lambda = 128;
  HeightMap m;
  m.z.resize(64, 1024);
  for (Eigen::Index i = 0; i < 64; ++i)
    for (Eigen::Index j = 0; j < 1024; ++j) m.z(i, j) = A * std::sin(2 * pi * double(j) / lambda);
  ArealOptions ao;
  ao.autocorrelation = false;
  const ArealParameters p = areal_parameters(m, ao);
  const char* s = "A sin(2 pi x/lambda)";
  const char* proc = "64x1024 nodes; lambda = 128 dx; A = 10";
  row(s, "closed form", "Sq = A/sqrt2", p.Sq, "exact", proc, A / std::sqrt(2.0));
  row(s, "closed form", "Ssk = 0", p.Ssk, "exact", proc, 0.0);
  row(s, "closed form", "Sku = 1.5", p.Sku, "exact", proc, 1.5);
  row(s, "closed form", "Sz = 2A", p.Sz, "exact", proc, 2 * A);
  // Sa of the sampled sinusoid (whole periods of n = 128 samples): mean |sin(2πj/n)| = 2 cot(π/n)/n exactly
  // (the continuous 2A/π is 1.0e-4 larger).
  row(s, "closed form (sampled)", "Sa = 2A cot(pi/n)/n", p.Sa, "exact", proc, 2 * A / (std::tan(pi / lambda) * lambda));
  // ISO 16610-61 transmission at λ = λc: 50 %, periodic edges.
  GaussianFilterOptions fo;
  fo.lambda_c = lambda;
  fo.edge = FilterEdge::Periodic;
  const FilteredSurface f = gaussian_filter(m, fo);
  row(s, "ISO 16610-61", "waviness amplitude / A at lambda_c", f.waviness.z.cwiseAbs().maxCoeff() / A, "exact", "periodic edges", 0.5);
}


} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: roughness_agreement OUT.csv [SHARED_DATA_DIR]\n");
    return 2;
  }
  out = std::fopen(argv[1], "w");
  if (!out) {
    std::fprintf(stderr, "roughness_agreement: cannot write %s\n", argv[1]);
    return 2;
  }
  const std::filesystem::path dir = std::filesystem::path(argc > 2 ? argv[2] : GRAINSHAPE_SHARED_DATA_DIR) / "roughness";
  std::fprintf(out, "surface,source,parameter,ours,reference,relative_difference,tolerance,within_tolerance,processing\n");
#ifdef GRAINSHAPE_HAVE_GWYDDION
  gwy_process_type_init();
#endif
  try {
    if (std::filesystem::is_directory(dir)) shared_rows(dir);
    if (std::filesystem::is_directory(dir / "formats")) format_rows(dir / "formats");
    else std::fprintf(stderr, "roughness_agreement: %s absent: shared-file rows skipped\n", dir.string().c_str());
    synthetic_rows();
#ifdef GRAINSHAPE_HAVE_GWYDDION
    gwyddion_synthetic_rows();
#else
    std::fprintf(stderr, "roughness_agreement: built without Gwyddion's library: no live rows\n");
#endif
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roughness_agreement: %s\n", e.what());
    return 1;
  }
  std::fclose(out);
  std::fprintf(stderr, "roughness_agreement: %d rows, %d outside their tolerance\n", rows_written, rows_outside);
  return 0;
}
