// The instrument-format readers on SurfaceTopography's example files (tests/data/roughness/formats, and the
// larger ones in ../shared/data/roughness/formats, skipped when absent): grid sizes, physical sizes and RMS
// heights to the digits SurfaceTopography's own tests state (test/IO/test_<format>.py), metadata and channels.
#include "test_util.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/roughness/al3d.h"
#include "grainshape/roughness/areal_parameters.h"
#include "grainshape/roughness/bruker_opdx.h"
#include "grainshape/roughness/digital_surf_sur.h"
#include "grainshape/roughness/form_removal.h"
#include "grainshape/roughness/frt.h"
#include "grainshape/roughness/gwyddion_gwy.h"
#include "grainshape/roughness/gwyddion_text.h"
#include "grainshape/roughness/hfm.h"
#include "grainshape/roughness/molecular_imaging_mi.h"
#include "grainshape/roughness/nanofocus_nms.h"
#include "grainshape/roughness/nanoscope.h"
#include "grainshape/roughness/profile_parameters.h"
#include "grainshape/roughness/sensofar_plu.h"
#include "grainshape/roughness/surface_io.h"
#include "grainshape/roughness/truemap_tmd.h"
#include "grainshape/roughness/wyko_opd.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

using namespace grainshape::roughness;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

std::string local(const std::string& name) { return roughness_test::test_data("formats/" + name); }

bool have_shared_format(const std::string& name) { return roughness_test::have_shared("formats/" + name); }
std::string shared(const std::string& name) { return roughness_test::shared_file("formats/" + name); }

/// SurfaceTopography's rms_height_from_area: RMS about the mean of the valid points (our Sq).
double rms_area(const HeightMap& m) {
  ArealOptions o;
  o.autocorrelation = false;
  return areal_parameters(m, o).Sq;
}

/// SurfaceTopography's rms_height_from_profile: each line along x minus its own mean, RMS over all points.
double rms_profile(const HeightMap& m) {
  double s = 0;
  long long n = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    double mean = 0;
    long long k = 0;
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m.is_valid(i, j)) mean += m.z(i, j), ++k;
    if (k == 0) continue;
    mean /= static_cast<double>(k);
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m.is_valid(i, j)) s += (m.z(i, j) - mean) * (m.z(i, j) - mean), ++n;
  }
  return std::sqrt(s / static_cast<double>(n));
}

HeightMap transposed(const HeightMap& m) {
  HeightMap t = m;
  t.z = m.z.transpose();
  if (m.has_mask()) t.valid = m.valid.transpose();
  std::swap(t.dx, t.dy);
  return t;
}

/// SurfaceTopography's detrend('curvature'): the least-squares quadratic 1, x, y, x², xy, y² removed.
HeightMap curvature_removed(const HeightMap& m) {
  FormOptions f;
  f.type = FormType::Polynomial;
  f.degree = 2;
  return remove_form(m, f).residual;
}

} // namespace

TEST_CASE("Gwyddion text export, English and German headers", "[roughness][formats][gwyddion]") {
  for (const char* name : {"gwyddion-export-english.txt", "gwyddion-export-german.txt"}) {
    INFO(name);
    CHECK(detect_surface_format(local(name)) == "gwyddion-text");
    const Surface s = read_surface(local(name));
    REQUIRE(std::holds_alternative<HeightMap>(s));
    const HeightMap& m = std::get<HeightMap>(s);
    REQUIRE(m.rows() == 4);
    REQUIRE(m.cols() == 3);
    // SurfaceTopography: physical sizes 12.34 µm x 5678.9 nm, heights as in the file (rows = y).
    CHECK_THAT(m.dx * 3, WithinRel(12.34e-6, 1e-12));
    CHECK_THAT(m.dy * 4, WithinRel(5678.9e-9, 1e-12));
    CHECK(m.units == "m");
    CHECK(m.z(0, 1) == 1.5);
    CHECK(m.z(1, 2) == -6);
    CHECK(m.z(3, 0) == 9);
    CHECK(m.metadata.channel == "My Channel Name");
    CHECK(m.metadata.format == "Gwyddion text export");
  }
}

TEST_CASE("Gwyddion text: matrix-3.txt (ZSensor, 10 µm)", "[roughness][formats][gwyddion]") {
  if (!have_shared_format("matrix-3.txt")) return;
  const HeightMap m = read_gwyddion_text(shared("matrix-3.txt"));
  CHECK(m.metadata.channel == "ZSensor");
  CHECK_THAT(m.dx * m.cols(), WithinRel(10e-6, 1e-12));
  CHECK_THAT(m.dy * m.rows(), WithinRel(10e-6, 1e-12));
  CHECK_THAT(m.z(0, 0), WithinRel(1.8823e-8, 1e-12));
}

TEST_CASE("Gwyddion text: SI prefixes, the micro sign and a non-length value unit", "[roughness][formats][gwyddion]") {
  const auto dir = roughness_test::scratch();
  const std::string p = (dir / "gwy_prefix.txt").string();
  {
    std::ofstream f(p);
    f << "# Kanal: Phase\n# Breite: 2 mm\n# H\xC3\xB6he: 500 \xB5m\n# Value units: deg\n1 2\nNaN 4\n";
  }
  const HeightMap m = read_gwyddion_text(p);
  CHECK_THAT(m.dx, WithinRel(1e-3, 1e-12));
  CHECK_THAT(m.dy, WithinRel(250e-6, 1e-12));
  CHECK(m.metadata.value_unit == "deg");
  CHECK(m.z(1, 1) == 4); // not scaled: degrees
  REQUIRE(m.has_mask());
  CHECK_FALSE(m.valid(1, 0));
  CHECK(metres_per_unit("\xE6m") == 1e-6); // MS-DOS micro sign
  CHECK(metres_per_unit("\xCE\xBCm") == 1e-6);
  CHECK(metres_per_unit("km") == 1e3);
  CHECK(canonical_length_unit("um") == "\xC2\xB5m");
}

TEST_CASE("al3d-1.al3d: SurfaceTopography's sizes and RMS heights", "[roughness][formats][al3d]") {
  CHECK(detect_surface_format(local("al3d-1.al3d")) == "al3d");
  const HeightMap m = read_al3d(local("al3d-1.al3d"));
  REQUIRE(m.cols() == 200);
  REQUIRE(m.rows() == 296);
  CHECK_THAT(m.dx * 200, WithinRel(8.76054e-05, 1e-6));
  CHECK_THAT(m.dy * 296, WithinRel(0.000129655992, 1e-8));
  // SurfaceTopography's values are computed in float32 (the file's type): they differ from the float64
  // values by up to 4.4e-6 relative; numpy in float32 reproduces them to their printed digits (7.688266e-06,
  // 3.915731e-06, 6.6208763e-06), numpy in float64 gives ours (7.688265843362921e-06, 3.915730014099503e-06,
  // 6.620846789152015e-06).
  CHECK_THAT(rms_area(m), WithinRel(7.688266102603082e-06, 1e-7));
  CHECK_THAT(rms_profile(m), WithinRel(3.915731160953795e-06, 1e-6));
  CHECK_THAT(rms_profile(transposed(m)), WithinRel(6.620876133506353e-06, 5e-6));
  CHECK_THAT(rms_area(m), WithinRel(7.688265843362921e-06, 1e-12));
  CHECK_THAT(rms_profile(m), WithinRel(3.915730014099503e-06, 1e-12));
  CHECK_THAT(rms_profile(transposed(m)), WithinRel(6.620846789152015e-06, 1e-12));
  CHECK(m.metadata.vendor == "Alicona");
  CHECK(m.metadata.software == "MeasureSuite 5.3.6");
}

TEST_CASE("plu-1.plu: SurfaceTopography's sizes and RMS heights", "[roughness][formats][plu]") {
  if (!have_shared_format("plu-1.plu")) return;
  const HeightMap m = read_sensofar_plu(shared("plu-1.plu"));
  REQUIRE(m.cols() == 768);
  REQUIRE(m.rows() == 576);
  CHECK_THAT(m.dx * 768, WithinRel(1274.880066e-6, 1e-6));
  CHECK_THAT(m.dy * 576, WithinRel(956.160049e-6, 1e-6));
  CHECK_THAT(rms_area(m), WithinRel(2.834391e-6, 1e-6));
  CHECK_THAT(rms_profile(m), WithinRel(2.833895e-6, 1e-6));
  const HeightMap c = curvature_removed(m);
  CHECK_THAT(rms_area(c), WithinRel(0.01818e-6, 1e-4));
  CHECK_THAT(rms_profile(c), WithinRel(0.018167e-6, 1e-4));
  CHECK(m.metadata.vendor == "Sensofar");
  CHECK(m.metadata.date == "Fri Mar 10 16:35:59 2023");
}

TEST_CASE("frt-1.frt: SurfaceTopography's sizes and RMS heights", "[roughness][formats][frt]") {
  if (!have_shared_format("frt-1.frt")) return;
  CHECK(detect_surface_format(shared("frt-1.frt")) == "frt");
  const HeightMap m = read_frt(shared("frt-1.frt"));
  REQUIRE(m.cols() == 500);
  REQUIRE(m.rows() == 500);
  CHECK_THAT(m.dx * 500, WithinRel(0.012, 1e-6));
  CHECK_THAT(m.dy * 500, WithinRel(0.012, 1e-6));
  // SurfaceTopography's test states RMS heights 2.047476e-05 (area) and 1.23256e-05 (profile) for frt-1.frt.
  // The layout its reader describes (block 0x0B, uint16 counts, 1 = missing, block 0x6C's scale
  // 9.765923032319103e-09 m) gives, by an independent numpy computation on this file, 4.915785774480653e-06 and
  // 1.9515227629333694e-06 (76456 missing points); so do the file's duplicate images in block 0x7D. We match
  // that computation; the published numbers are not reproduced (docs/roughness.md, "FRT").
  CHECK_THAT(rms_area(m), WithinRel(4.915785774480653e-06, 1e-12));
  CHECK_THAT(rms_profile(m), WithinRel(1.9515227629333694e-06, 1e-12));
  CHECK(m.z.size() - m.valid.count() == 76456);
  CHECK(m.metadata.vendor == "FRT");
}

TEST_CASE("sur-2.sur: Digital Surf, 117 non-measured points", "[roughness][formats][sur]") {
  if (!have_shared_format("sur-2.sur")) return;
  CHECK(detect_surface_format(shared("sur-2.sur")) == "sur");
  const HeightMap m = read_digital_surf_sur(shared("sur-2.sur"));
  REQUIRE(m.has_mask());
  CHECK(m.z.size() - m.valid.count() == 117); // SurfaceTopography's test_sur_non_measured_points
  CHECK(m.metadata.vendor == "Digital Surf");
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) CHECK(m.is_valid(i, j) == std::isfinite(m.z(i, j)));
  // The non-measured points do not enter the parameters (ISO 25178-2 evaluates measured points only).
  const ArealParameters p = areal_parameters(m);
  CHECK(std::isfinite(p.Sq));
  CHECK(std::isfinite(p.Sdq));
  CHECK(p.points == m.valid.count());
}

TEST_CASE("nms-1.nms: NanoFocus, 512 x 512 finite heights", "[roughness][formats][nms]") {
  const HeightMap m = read_nanofocus_nms(local("nms-1.nms"));
  REQUIRE(m.cols() == 512);
  REQUIRE(m.rows() == 512);
  CHECK_THAT(m.dx, WithinRel(312.4999911618964e-9, 1e-15)); // the header's 312.4999911618964, read as nm
  CHECK(m.dy == m.dx);
  CHECK(m.z.allFinite());
  CHECK_THAT(m.z.minCoeff(), WithinRel(2.689124584197998e-6, 1e-12)); // zmin of the header (µm)
  CHECK_THAT(m.z.maxCoeff(), WithinRel(6.007402420043945e-6, 1e-3));
  CHECK(m.metadata.vendor == "NanoFocus");
  CHECK(detect_surface_format(local("nms-1.nms")) == "nms");
}

TEST_CASE("tmd-1.tmd: TrueMap sizes and height range", "[roughness][formats][tmd]") {
  CHECK(detect_surface_format(local("tmd-1.tmd")) == "tmd");
  const HeightMap m = read_truemap_tmd(local("tmd-1.tmd"));
  REQUIRE(m.cols() == 300);
  REQUIRE(m.rows() == 300);
  // SurfaceTopography: 18.9566 µm (rtol 1e-3), heights in [0, 1) µm.
  CHECK_THAT(m.dx * 300, WithinRel(18.9566e-6, 1e-3));
  CHECK(m.z.minCoeff() >= 0);
  CHECK(m.z.maxCoeff() < 1e-6);
  CHECK(m.metadata.vendor == "TrueMap");
}

TEST_CASE("di-1.di: NanoScope channels, date and instrument", "[roughness][formats][nanoscope]") {
  if (!have_shared_format("di-1.di")) return;
  const std::string p = shared("di-1.di");
  CHECK(detect_surface_format(p) == "nanoscope");
  CHECK(nanoscope_channels(p) == std::vector<std::string>{"Height", "Height", "Phase", "AmplitudeError"});
  const HeightMap m = read_nanoscope(p);
  REQUIRE(m.cols() == 512);
  REQUIRE(m.rows() == 512);
  CHECK_THAT(m.dx * 512, WithinRel(500e-9, 1e-12));
  CHECK(m.metadata.instrument == "Dimension V");
  CHECK(m.metadata.date == "09:57:48 AM Tue Jan 12 2016");
  CHECK(m.metadata.software == "0x07200000");
  CHECK(m.metadata.channel == "Height");
  CHECK(m.metadata.value_unit.empty());
  const HeightMap phase = read_nanoscope(p, "phase");
  CHECK(phase.metadata.channel_index == 2);
  CHECK_FALSE(phase.metadata.value_unit.empty());
  const HeightMap second = std::get<HeightMap>(read_surface(p, {"1"}));
  CHECK(second.metadata.channel_index == 1);
  CHECK_THROWS_AS(read_nanoscope(p, "Friction"), grainshape::IOError);
  CHECK_THROWS_AS(read_nanoscope(p, "4"), grainshape::IOError);
}

TEST_CASE("mi-1.mi: Molecular Imaging channels and a height", "[roughness][formats][mi]") {
  if (!have_shared_format("mi-1.mi")) return;
  const std::string p = shared("mi-1.mi");
  CHECK(molecular_imaging_channels(p) == std::vector<std::string>{"Topography", "Deflection", "Friction", "Friction"});
  const HeightMap m = read_molecular_imaging(p);
  REQUIRE(m.cols() == 256);
  REQUIRE(m.rows() == 256);
  CHECK_THAT(m.dx * 256, WithinRel(2e-5, 1e-12));
  CHECK_THAT(m.z(0, 0), WithinRel(-0.4986900329589844e-6, 1e-6)); // SurfaceTopography's heights[0, 0] in µm
  CHECK(m.metadata.date == "Tue Feb 18 15:00:51 2014");
  const HeightMap d = read_molecular_imaging(p, "Deflection");
  CHECK(d.metadata.value_unit == "V");
}

TEST_CASE("opd-1.opd: Wyko sizes, height scale and date", "[roughness][formats][opd]") {
  if (!have_shared_format("opd-1.opd")) return;
  const std::string p = shared("opd-1.opd");
  CHECK(detect_surface_format(p) == "opd");
  CHECK(wyko_opd_channels(p) == std::vector<std::string>{"Raw"});
  const HeightMap m = read_wyko_opd(p);
  REQUIRE(m.cols() == 640);
  REQUIRE(m.rows() == 480);
  CHECK_THAT(m.dx * 640, WithinRel(0.125909140e-3, 1e-8));
  CHECK_THAT(m.dy * 480, WithinRel(0.094431855e-3, 1e-8));
  CHECK(m.metadata.date == "7/7/2015 16:19:48");
}

TEST_CASE("hfm-1.hfm: a 9600-point line scan", "[roughness][formats][hfm]") {
  CHECK(detect_surface_format(local("hfm-1.hfm")) == "hfm");
  const Profile p = read_hfm(local("hfm-1.hfm"));
  REQUIRE(p.size() == 9600);
  CHECK_THAT(p.dx * 9600, WithinRel(4.8e-3, 1e-6));
  const ProfileParameters r = profile_parameters(p);
  CHECK_THAT(r.Rq, WithinRel(0.000906e-3, 1e-3));
  const Profile c = remove_form(p, 2);
  CHECK_THAT(profile_parameters(c).Rq, WithinRel(0.000138e-3, 1e-3));
}

TEST_CASE("convert_to_x3p keeps heights, mask and the source's metadata", "[roughness][formats][convert]") {
  const std::string out = (roughness_test::scratch() / "al3d.x3p").string();
  convert_to_x3p(local("al3d-1.al3d"), out);
  const HeightMap a = read_al3d(local("al3d-1.al3d"));
  const HeightMap b = std::get<HeightMap>(read_surface(out));
  REQUIRE(b.rows() == a.rows());
  REQUIRE(b.cols() == a.cols());
  CHECK(b.dx == a.dx);
  CHECK(b.dy == a.dy);
  CHECK((b.z.array() == a.z.array()).all());
  CHECK(b.metadata.vendor == "Alicona");
  CHECK(b.metadata.software == "MeasureSuite 5.3.6");
  CHECK(b.metadata.comment == "converted by grainshape from Alicona AL3D; channel Depth");
  // A profile becomes a one-row map; a line scan with missing points keeps them.
  const std::string hout = (roughness_test::scratch() / "hfm.x3p").string();
  convert_to_x3p(local("hfm-1.hfm"), hout);
  const HeightMap h = std::get<HeightMap>(read_surface(hout));
  CHECK(h.rows() == 1);
  CHECK(h.cols() == 9600);
  // The Gwyddion export's heights in m, its steps in µm and nm, written in metres.
  const std::string gout = (roughness_test::scratch() / "gwy.x3p").string();
  convert_to_x3p(local("gwyddion-export-german.txt"), gout);
  const HeightMap g = std::get<HeightMap>(read_surface(gout));
  CHECK_THAT(g.dx * 3, WithinRel(12.34e-6, 1e-12));
  CHECK(g.z(3, 2) == 9);
}

TEST_CASE("missing points from a reader are ignored by the parameters (ISO 25178-2 non-measured points)",
          "[roughness][formats][nan]") {
  // A Gwyddion export with NaN holes: the parameters equal those of the same surface with the holes filled by
  // any value and masked, and Sq equals the RMS of the valid heights computed here directly.
  const std::string p = (roughness_test::scratch() / "holes.txt").string();
  {
    std::ofstream f(p);
    f << "# Channel: Height\n# Width: 8 um\n# Height: 6 um\n# Value units: nm\n";
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 8; ++j) {
        if ((i == 2 && j == 3) || (i == 4 && j < 2)) f << "NaN ";
        else f << std::sin(0.7 * j) * std::cos(0.4 * i) * 10 << ' ';
      }
      f << '\n';
    }
  }
  const HeightMap m = std::get<HeightMap>(read_surface(p));
  REQUIRE(m.has_mask());
  CHECK(m.valid.count() == 45);
  double mean = 0, s2 = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m.valid(i, j)) mean += m.z(i, j);
  mean /= 45;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m.valid(i, j)) s2 += (m.z(i, j) - mean) * (m.z(i, j) - mean);
  const ArealParameters a = areal_parameters(m);
  CHECK_THAT(a.Sq, WithinRel(std::sqrt(s2 / 45), 1e-12));
  HeightMap filled = m;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (!m.valid(i, j)) filled.z(i, j) = 1e3;
  const ArealParameters b = areal_parameters(filled);
  CHECK(a.Sq == b.Sq);
  CHECK(a.Sdq == b.Sdq);
  CHECK(a.Sdr == b.Sdr);
  CHECK(a.Sp == b.Sp);
  CHECK(a.points == 45);
  // And the whole chain (plane, Gaussian filter) runs on it.
  FormOptions f;
  const FormRemoval fr = remove_form(m, f);
  CHECK(std::isfinite(areal_parameters(fr.residual).Sq));
}

TEST_CASE("opdx-3.opdx: a Dektak line scan in Bruker OPDx", "[roughness][formats][opdx]") {
  const std::string p = local("opdx-3.opdx");
  CHECK(detect_surface_format(p) == "opdx");
  CHECK(bruker_opdx_channels(p) == std::vector<std::string>{"Raw"});
  const OpdxContent c = read_bruker_opdx(p);
  REQUIRE(std::holds_alternative<Profile>(c));
  const Profile& r = std::get<Profile>(c);
  CHECK(r.size() == 3001);
  CHECK(r.dx > 0);
  CHECK(r.z.allFinite());
  // SurfaceTopography's test_opdx3: instrument "Dektak Profiler", vendor Bruker.
  CHECK(r.metadata.instrument == "Dektak Profiler");
  CHECK(r.metadata.vendor == "Bruker");
  CHECK(r.metadata.date == "2/11/2021 11:39:13 PM");
}

TEST_CASE("a plain text matrix takes a given step, and the file's own step wins", "[roughness][formats][text]") {
  const std::string bare = (roughness_test::scratch() / "bare.txt").string();
  {
    std::ofstream f(bare);
    f << "1 2 3\n4 5 6\n";
  }
  CHECK_THROWS_AS(read_surface(bare), grainshape::IOError); // "no sampling step"
  SurfaceReadOptions o;
  o.dx = 2e-6;
  o.units = "m";
  const HeightMap m = std::get<HeightMap>(read_surface(bare, o));
  CHECK(m.dx == 2e-6);
  CHECK(m.dy == 2e-6);
  CHECK(m.units == "m");
  const std::string stated = (roughness_test::scratch() / "stated.txt").string();
  {
    std::ofstream f(stated);
    f << "# dx=0.5; units=mm\n1 2 3\n4 5 6\n";
  }
  const HeightMap s = std::get<HeightMap>(read_surface(stated, o));
  CHECK(s.dx == 0.5);
  CHECK(s.units == "mm");
}

TEST_CASE("detection: zips that are not X3P, and signatures win over extensions", "[roughness][formats][detect]") {
  const auto dir = roughness_test::scratch();
  const std::string z = (dir / "model.3mf").string();
  {
    std::ofstream f(z, std::ios::binary);
    f << "PK\x03\x04" << std::string(26, '\0') << "[Content_Types].xml";
  }
  CHECK(detect_surface_format(z) == ""); // a 3MF mesh is not height data
  // An AL3D file named .txt is still AL3D.
  const std::string renamed = (dir / "al3d_named.txt").string();
  std::filesystem::copy_file(local("al3d-1.al3d"), renamed, std::filesystem::copy_options::overwrite_existing);
  CHECK(detect_surface_format(renamed) == "al3d");
  CHECK(std::get<HeightMap>(read_surface(renamed)).cols() == 200);
  CHECK_THROWS_AS(detect_surface_format((dir / "nonexistent.al3d").string()), grainshape::IOError);
}

namespace {

/// A minimal OPDx writer for the map test: items as the reader's header describes them.
struct OpdxWriter {
  std::string b = std::string("VCA DATA\x01\x00\x00\x55", 12);
  static std::string name(const std::string& n) {
    std::string s(4, '\0');
    const auto len = static_cast<std::uint32_t>(n.size());
    std::memcpy(s.data(), &len, 4);
    return s + n;
  }
  static std::string varlen(std::size_t n) {
    std::string s(5, '\0');
    s[0] = 4;
    const auto len = static_cast<std::uint32_t>(n);
    std::memcpy(s.data() + 1, &len, 4);
    return s;
  }
  template <class T>
  static std::string raw(T v) {
    std::string s(sizeof(T), '\0');
    std::memcpy(s.data(), &v, sizeof(T));
    return s;
  }
  static std::string container(const std::string& n, const std::string& children) {
    return name(n) + '\x7D' + varlen(children.size()) + children;
  }
  static std::string u32(const std::string& n, std::uint32_t v) { return name(n) + '\x07' + raw(v); }
  static std::string text(const std::string& n, const std::string& v) {
    return name(n) + '\x12' + varlen(v.size()) + v;
  }
  static std::string list(const std::string& n, const std::vector<std::string>& v) {
    std::string items;
    for (const auto& s : v) items += name(s);
    return name(n) + '\x42' + name("StringList") + varlen(items.size()) + items;
  }
  static std::string quantity(const std::string& n, double v, const std::string& unit) {
    const std::string body = raw(v) + name("Length") + name(unit);
    return name(n) + '\x13' + varlen(body.size()) + body;
  }
  static std::string matrix(const std::string& n, std::uint32_t xres, std::uint32_t yres, const std::vector<float>& z) {
    std::string body = raw(yres) + raw(xres);
    for (float f : z) body += raw(f);
    return name(n) + '\x00' + name("Matrix<float>") + raw(std::uint32_t{1}) + name("data") + varlen(body.size()) + body;
  }
};

} // namespace

TEST_CASE("Bruker OPDx maps: sizes, extents, data scale and NaN points (synthetic file)",
          "[roughness][formats][opdx]") {
  using W = OpdxWriter;
  W w;
  const std::vector<float> z = {1, 2, 3, 4, std::numeric_limits<float>::quiet_NaN(), 6};
  w.b += W::container("MetaData", W::list("2D_Channels", {"Intensity", "Height"}) + W::text("PrimaryData2D", "Height") +
                                      W::text("Date", "12/5/2018") + W::text("Time", "12:53:14 PM"));
  w.b += W::container("2D_Data",
                      W::container("Height", W::u32("Dimension1Points", 2) + W::u32("Dimension2Points", 3) +
                                                 W::quantity("Dimension1Extent", 5.0, "\xC2\xB5m") +
                                                 W::quantity("Dimension2Extent", 20.0, "\xC2\xB5m") +
                                                 W::quantity("DataScale", 2.0, "nm") + W::matrix("Matrix", 3, 2, z)));
  w.b += W::name("") + '\x7F';
  const std::string p = (roughness_test::scratch() / "map.opdx").string();
  {
    std::ofstream f(p, std::ios::binary);
    f << w.b;
  }
  CHECK(bruker_opdx_channels(p) == std::vector<std::string>{"Height"}); // Intensity has no data here
  const HeightMap m = std::get<HeightMap>(read_surface(p));
  REQUIRE(m.rows() == 2);
  REQUIRE(m.cols() == 3);
  CHECK_THAT(m.dx, WithinRel(10e-6, 1e-12)); // extent spans first to last point: 20 µm / 2
  CHECK_THAT(m.dy, WithinRel(5e-6, 1e-12));
  CHECK_THAT(m.z(0, 2), WithinRel(6e-9, 1e-12)); // 3 · 2 nm
  REQUIRE(m.has_mask());
  CHECK_FALSE(m.valid(1, 1));
  CHECK(m.metadata.date == "12/5/2018 12:53:14 PM");
  // A matrix whose size disagrees with the channel's point counts is refused.
  std::string bad = w.b;
  const std::size_t at = bad.find("Dimension2Points") + std::string("Dimension2Points").size() + 1;
  bad[at] = 4;
  const std::string q = (roughness_test::scratch() / "bad_map.opdx").string();
  {
    std::ofstream f(q, std::ios::binary);
    f << bad;
  }
  CHECK_THROWS_AS(read_surface(q), grainshape::IOError);
}

namespace {

template <class T>
void put(std::string& b, std::size_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof(T));
}

/// A one-object SUR file (header layout of digital_surf_sur.h), int32 counts row by row.
std::string make_sur(const std::vector<std::int32_t>& counts, int nx, int ny, int inversion, int special,
                     std::int32_t zmin) {
  std::string b(512, '\0');
  std::memcpy(b.data(), "DIGITAL SURF", 12);
  put<std::uint16_t>(b, 14, 1);
  put<std::uint16_t>(b, 86, static_cast<std::uint16_t>(special));
  put<std::uint16_t>(b, 98, 32);
  put<std::int32_t>(b, 100, zmin);
  put<std::int32_t>(b, 108, nx);
  put<std::int32_t>(b, 112, ny);
  put<std::uint32_t>(b, 116, static_cast<std::uint32_t>(nx * ny));
  put<float>(b, 120, 0.5f);
  put<float>(b, 124, 0.25f);
  put<float>(b, 128, 1e-3f);
  for (std::size_t at : {180, 196, 212}) std::memcpy(b.data() + at, "\xE6m", 2); // MS-DOS µm
  put<std::uint16_t>(b, 290, static_cast<std::uint16_t>(inversion));
  for (std::int32_t c : counts) b.append(reinterpret_cast<const char*>(&c), 4);
  return b;
}

std::string write_scratch(const std::string& name, const std::string& bytes) {
  const std::string p = (roughness_test::scratch() / name).string();
  std::ofstream f(p, std::ios::binary);
  f << bytes;
  return p;
}

} // namespace

TEST_CASE("Digital Surf SUR: inversion, units and special points (synthetic files)", "[roughness][formats][sur]") {
  // 4 x 3 counts 10·k + 5, as SurfaceTopography's test_sur_inversion builds them.
  std::vector<std::int32_t> c;
  for (int k = 0; k < 12; ++k) c.push_back(10 * k + 5);
  for (int inv : {0, 1, 2, 3}) {
    INFO("inversion " << inv);
    const HeightMap m = read_digital_surf_sur(write_scratch("inv.sur", make_sur(c, 4, 3, inv, 0, 5)));
    REQUIRE(m.cols() == 4);
    REQUIRE(m.rows() == 3);
    CHECK_THAT(m.dx, WithinRel(0.5e-6, 1e-7)); // 0.5 µm, the unit written with code page 437's µ
    CHECK_THAT(m.dy, WithinRel(0.25e-6, 1e-7));
    const double sign = inv == 0 ? 1 : -1;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) {
        const int si = inv == 3 ? 2 - i : i, sj = inv == 2 ? 3 - j : j;
        CHECK_THAT(m.z(i, j), WithinRel(sign * (10 * (si * 4 + sj) + 5) * double(1e-3f) * 1e-6, 1e-12));
      }
  }
  // Special points: counts below zmin are non-measured; without the flag every point counts.
  const std::vector<std::int32_t> d = {10, 8, 12, 13, 14, 15};
  const HeightMap s = read_digital_surf_sur(write_scratch("sp.sur", make_sur(d, 3, 2, 0, 1, 10)));
  REQUIRE(s.has_mask());
  CHECK(s.valid.count() == 5);
  CHECK_FALSE(s.valid(0, 1));
  CHECK(std::isnan(s.z(0, 1)));
  CHECK_FALSE(read_digital_surf_sur(write_scratch("nosp.sur", make_sur(d, 3, 2, 0, 0, 10))).has_mask());
}

TEST_CASE("Wyko OPD: 16-bit and byte arrays, Mult, x-major order, 32766 missing (synthetic file)",
          "[roughness][formats][opd]") {
  // Blocks as SurfaceTopography's test_opd_synthetic writes them.
  struct Block {
    std::string name;
    std::int16_t type;
    std::string payload;
  };
  const auto f32 = [](float v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const auto i16 = [](std::int16_t v) { return std::string(reinterpret_cast<const char*>(&v), 2); };
  const auto array = [&](int nx, int ny, int el, const std::string& data) {
    return i16(std::int16_t(nx)) + i16(std::int16_t(ny)) + i16(std::int16_t(el)) + data;
  };
  // heights (nx = 2, ny = 3), x-major: column x = 0 is {1, 2, 3}, x = 1 is {-4, 32766, 6}.
  std::string h;
  for (std::int16_t v : {1, 2, 3, -4, 32766, 6}) h += i16(v);
  const std::string bytes_arr = std::string("\x00\xC8\xFF\x01\x02\x03", 6);
  const std::vector<Block> blocks = {{"Wavelength", 7, f32(600)},           {"Mult", 6, i16(4)},
                                     {"Pixel_size", 7, f32(0.002f)},        {"Title", 5, "My title"},
                                     {"SAMPLE_DATA", 3, array(2, 3, 2, h)}, {"Image", 3, array(2, 3, 1, bytes_arr)},
                                     {"OPD", 3, array(2, 3, 1, bytes_arr)}, {"Date", 5, "1/2/2003"}};
  std::string dir, payloads;
  const auto entry = [](const std::string& n, std::int16_t t, std::int32_t len, std::uint16_t attr) {
    std::string e(24, '\0');
    std::memcpy(e.data(), n.data(), std::min<std::size_t>(n.size(), 16));
    std::memcpy(e.data() + 16, &t, 2);
    std::memcpy(e.data() + 18, &len, 4);
    std::memcpy(e.data() + 22, &attr, 2);
    return e;
  };
  dir = entry("Directory", 1, std::int32_t(24 * (blocks.size() + 1)), 0xFFFF);
  for (const Block& b : blocks) {
    dir += entry(b.name, b.type, std::int32_t(b.payload.size()), 0);
    payloads += b.payload;
  }
  const std::string p = write_scratch("syn.opd", std::string("\x01\x00", 2) + dir + payloads);
  CHECK(wyko_opd_channels(p) == std::vector<std::string>{"SAMPLE_DATA", "OPD"});
  const HeightMap m = read_wyko_opd(p);
  REQUIRE(m.cols() == 2);
  REQUIRE(m.rows() == 3);
  const double scale = 600.0 / 4 * 1e-9;
  CHECK_THAT(m.dx, WithinRel(2e-6, 1e-6));
  CHECK(m.metadata.comment == "My title");
  REQUIRE(m.has_mask());
  CHECK(m.valid.count() == 5);
  // y is flipped: row 0 holds the last y stored.
  CHECK_THAT(m.z(2, 0), WithinRel(1 * scale, 1e-12));
  CHECK_THAT(m.z(0, 0), WithinRel(3 * scale, 1e-12));
  CHECK_THAT(m.z(2, 1), WithinRel(-4 * scale, 1e-12));
  CHECK_FALSE(m.valid(1, 1));
  const HeightMap o = read_wyko_opd(p, "OPD");
  CHECK_THAT(o.z(1, 0), WithinRel(200 * scale, 1e-12));
  CHECK_THAT(o.z(0, 0), WithinRel(255 * scale, 1e-12));
}

TEST_CASE("Sensofar PLU and Alicona AL3D missing points (synthetic files)", "[roughness][formats][plu][al3d]") {
  // PLU: 500-byte header (type 3 = topography at 428, one layer at 489, µm per pixel at 404/408), rows, columns,
  // float32 µm; 1000001 is a missing point.
  std::string plu(500, '\0');
  std::memcpy(plu.data(), "Mon Jan  1 00:00:00 2024", 24);
  put<float>(plu, 404, 2.0f);
  put<float>(plu, 408, 3.0f);
  put<std::uint32_t>(plu, 428, 3);
  plu[489] = 1;
  for (std::uint32_t n : {2u, 3u}) plu.append(reinterpret_cast<const char*>(&n), 4); // rows, columns
  for (float v : {1.0f, 2.0f, 1000001.0f, 4.0f, 5.0f, 6.0f}) plu.append(reinterpret_cast<const char*>(&v), 4);
  const HeightMap p = read_sensofar_plu(write_scratch("syn.plu", plu));
  REQUIRE(p.rows() == 2);
  REQUIRE(p.cols() == 3);
  CHECK_THAT(p.dx, WithinRel(2e-6, 1e-12));
  CHECK_THAT(p.dy, WithinRel(3e-6, 1e-12));
  REQUIRE(p.has_mask());
  CHECK_FALSE(p.valid(0, 2));
  CHECK_THAT(p.z(1, 0), WithinRel(4e-6, 1e-12));
  put<std::uint32_t>(plu, 428, 1); // a profile measurement: unsupported variant
  CHECK_THROWS_WITH(read_sensofar_plu(write_scratch("prof.plu", plu)),
                    Catch::Contains("measurement type 1 is not supported"));

  // AL3D: magic, Version, TagCount, the tags, then the float32 depth image at DepthImageOffset.
  const auto tag = [](const std::string& k, const std::string& v) {
    std::string t(52, '\0');
    std::memcpy(t.data(), k.data(), k.size());
    std::memcpy(t.data() + 20, v.data(), v.size());
    t[50] = '\r';
    t[51] = '\n';
    return t;
  };
  std::string a = std::string("AliconaImaging\0\r\n", 17) + tag("Version", "1") + tag("TagCount", "6");
  const std::size_t offset = 17 + 8 * 52;
  a += tag("Cols", "2") + tag("Rows", "2") + tag("PixelSizeXMeter", "1e-06") + tag("PixelSizeYMeter", "2e-06") +
       tag("DepthImageOffset", std::to_string(offset)) + tag("InvalidPixelValue", "3.000000028082e+15");
  for (float v : {1e-6f, 3.000000028082e+15f, 2e-6f, 3e-6f}) a.append(reinterpret_cast<const char*>(&v), 4);
  const HeightMap m = read_al3d(write_scratch("syn.al3d", a));
  REQUIRE(m.has_mask());
  CHECK(m.valid.count() == 3);
  CHECK_FALSE(m.valid(0, 1));
  CHECK_THAT(m.dy, WithinRel(2e-6, 1e-12));
  CHECK_THROWS_WITH(read_al3d(write_scratch("cut.al3d", a.substr(0, a.size() - 2))), Catch::Contains("truncated"));
}

namespace {

/// A GWY serialiser for the tests (gwyddion_gwy.h's layout): objects, named components, typed values.
struct Gwy {
  static std::string cstr(const std::string& s) { return s + '\0'; }
  template <class T>
  static std::string raw(T v) {
    return std::string(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  static std::string object(const std::string& type, const std::string& components) {
    return cstr(type) + raw(static_cast<std::uint32_t>(components.size())) + components;
  }
  static std::string i(const std::string& n, std::int32_t v) { return cstr(n) + 'i' + raw(v); }
  static std::string d(const std::string& n, double v) { return cstr(n) + 'd' + raw(v); }
  static std::string s(const std::string& n, const std::string& v) { return cstr(n) + 's' + cstr(v); }
  static std::string o(const std::string& n, const std::string& obj) { return cstr(n) + 'o' + obj; }
  static std::string darr(const std::string& n, const std::vector<double>& v) {
    std::string out = cstr(n) + 'D' + raw(static_cast<std::uint32_t>(v.size()));
    for (double x : v) out += raw(x);
    return out;
  }
  static std::string unit(const std::string& u) { return object("GwySIUnit", s("unitstr", u)); }
  static std::string field(int xres, int yres, double xreal, double yreal, const std::string& uz,
                           const std::vector<double>& z) {
    return object("GwyDataField", i("xres", xres) + i("yres", yres) + d("xreal", xreal) + d("yreal", yreal) +
                                      d("xoff", 1e-6) + o("si_unit_xy", unit("m")) + o("si_unit_z", unit(uz)) +
                                      darr("data", z));
  }
};

} // namespace

TEST_CASE("Gwyddion GWY: channels, sizes, units and errors (synthetic file)", "[roughness][formats][gwy]") {
  const std::vector<double> h = {1e-9, 2e-9, 3e-9, 4e-9, 5e-9, 6e-9};
  const std::vector<double> ph = {10, 20, 30, 40, 50, 60};
  const std::string body = Gwy::o("/0/data", Gwy::field(3, 2, 3e-6, 4e-6, "m", h)) + Gwy::s("/0/data/title", "Height") +
                           Gwy::o("/1/data", Gwy::field(3, 2, 3e-6, 4e-6, "deg", ph)) +
                           Gwy::s("/1/data/title", "Phase") + Gwy::i("/0/base/palette-unused", 1);
  const std::string file = "GWYP" + Gwy::object("GwyContainer", body);
  const std::string p = write_scratch("syn.gwy", file);
  CHECK(detect_surface_format(p) == "gwy");
  CHECK(gwyddion_gwy_channels(p) == std::vector<std::string>{"Height", "Phase"});
  const HeightMap m = std::get<HeightMap>(read_surface(p));
  REQUIRE(m.cols() == 3);
  REQUIRE(m.rows() == 2);
  CHECK_THAT(m.dx, WithinRel(1e-6, 1e-12));
  CHECK_THAT(m.dy, WithinRel(2e-6, 1e-12));
  CHECK(m.x0 == 1e-6);
  CHECK(m.z(1, 2) == 6e-9);
  CHECK(m.metadata.channel == "Height");
  const HeightMap phase = std::get<HeightMap>(read_surface(p, {"phase"}));
  CHECK(phase.metadata.value_unit == "deg");
  CHECK(phase.z(0, 1) == 20);
  // Errors: Gwyddion 1 files, a data count that is not xres x yres, an object running past the file.
  CHECK_THROWS_WITH(read_surface(write_scratch("old.gwy", "GWYO" + file.substr(4))), Catch::Contains("Gwyddion 1"));
  const std::string short_data =
      "GWYP" + Gwy::object("GwyContainer", Gwy::o("/0/data", Gwy::field(4, 2, 1, 1, "m", h)));
  CHECK_THROWS_WITH(read_surface(write_scratch("count.gwy", short_data)), Catch::Contains("xres x yres = 8"));
  CHECK_THROWS_WITH(read_surface(write_scratch("cut.gwy", file.substr(0, file.size() / 2))),
                    Catch::Contains("truncated"));
}

TEST_CASE("gwyddion-2.62-small.gwy: a file Gwyddion's own library wrote", "[roughness][formats][gwy]") {
  // tests/data/roughness/formats/make_gwyddion_gwy.cpp: 16 x 12, 16 x 24 µm, x offset 2 µm,
  // z = 1e-8 sin(0.5 j) cos(0.3 i) + 1e-9 i m; channel 1 "Phase" = 0.25 k deg.
  const std::string p = local("gwyddion-2.62-small.gwy");
  CHECK(gwyddion_gwy_channels(p) == std::vector<std::string>{"Topography", "Phase"});
  const HeightMap m = read_gwyddion_gwy(p);
  REQUIRE(m.cols() == 16);
  REQUIRE(m.rows() == 12);
  CHECK_THAT(m.dx, WithinRel(1e-6, 1e-15));
  CHECK_THAT(m.dy, WithinRel(2e-6, 1e-15));
  CHECK(m.x0 == 2e-6);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 16; ++j)
      CHECK_THAT(m.z(i, j), WithinAbs(1e-8 * std::sin(0.5 * j) * std::cos(0.3 * i) + 1e-9 * i, 1e-22));
  const HeightMap ph = read_gwyddion_gwy(p, "1");
  CHECK(ph.metadata.value_unit == "deg");
  CHECK(ph.z(11, 15) == 0.25 * 191);
}

TEST_CASE("instrument dates reach X3P's Record2 as ISO 8601", "[roughness][formats][convert]") {
  if (!have_shared_format("di-1.di")) return;
  const std::string out = (roughness_test::scratch() / "di.x3p").string();
  convert_to_x3p(shared("di-1.di"), out);
  const HeightMap x = std::get<HeightMap>(read_surface(out));
  CHECK(x.metadata.date == "2016-01-12T09:57:48"); // "09:57:48 AM Tue Jan 12 2016"
  CHECK(x.metadata.vendor == "Bruker");
  CHECK(x.metadata.instrument == "Dimension V");
  CHECK(x.metadata.comment.find("channel Height") != std::string::npos);
  CHECK(x.metadata.comment.find("date 09:57:48 AM Tue Jan 12 2016") != std::string::npos);
  const std::string o = (roughness_test::scratch() / "opdx.x3p").string();
  convert_to_x3p(local("opdx-3.opdx"), o); // "2/11/2021 11:39:13 PM": month/day/year, PM
  CHECK(std::get<HeightMap>(read_surface(o)).metadata.date == "2021-02-11T23:39:13");
  if (!have_shared_format("mi-1.mi")) return;
  const std::string mo = (roughness_test::scratch() / "mi.x3p").string();
  convert_to_x3p(shared("mi-1.mi"), mo); // "Tue Feb 18 15:00:51 2014"
  CHECK(std::get<HeightMap>(read_surface(mo)).metadata.date == "2014-02-18T15:00:51");
}
