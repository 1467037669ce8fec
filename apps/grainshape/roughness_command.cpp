#include "roughness_command.h"

#include "commands.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/roughness/roughness_chain.h"
#include "grainshape/roughness/surface_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>

namespace grainshape::cli {

namespace {

using Json = nlohmann::ordered_json;
namespace rh = grainshape::roughness;


std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

struct Form {
  rh::FormType type = rh::FormType::Plane;
  int degree = 1; // for maps with Polynomial; for profiles the polynomial degree
};

std::optional<Form> parse_form(const std::string& s) {
  if (s == "none") return Form{rh::FormType::None, -1};
  if (s == "mean") return Form{rh::FormType::Mean, 0};
  if (s == "plane") return Form{rh::FormType::Plane, 1};
  if (s == "sphere") return Form{rh::FormType::Sphere, 2};
  if (s == "cylinder") return Form{rh::FormType::Cylinder, 2};
  if (s.size() == 5 && s.rfind("poly", 0) == 0 && s[4] >= '0' && s[4] <= '9') return Form{rh::FormType::Polynomial, s[4] - '0'};
  return std::nullopt;
}

std::string edge_name(bool periodic) { return periodic ? "periodic" : "renormalise"; }

/// The chain's options from the command line (the form and slope scheme parsed by the caller).
rh::RoughnessChainOptions chain_options(const RoughnessCommandOptions& o, const Form& form) {
  rh::RoughnessChainOptions c;
  c.form.type = form.type;
  c.form.degree = form.degree;
  c.lambda_c = o.lambda_c;
  c.lambda_s = o.lambda_s;
  c.edge = o.periodic ? rh::FilterEdge::Periodic : rh::FilterEdge::Renormalise;
  c.robust = o.robust;
  c.robust_order = o.robust_order;
  return c;
}

/// The "robust" entry: iterations, convergence, the biweight cut-off c and the points given weight 0.
Json robust_entry(const rh::RobustFilterSummary& r) {
  return Json{{"method", "ISO 16610-71 robust Gaussian regression, order " + std::to_string(r.order)}, {"order", r.order},
              {"iterations", r.iterations}, {"converged", r.converged},
              {"biweight_c", json_number(r.c)}, {"zero_weight_points", r.zero_weight_points}};
}

/// "metadata": what the file says about its origin (docs/cli.md); empty fields are left out.
Json metadata_entry(const rh::SurfaceMetadata& m) {
  Json j = Json::object();
  const auto put = [&](const char* k, const std::string& v) {
    if (!v.empty()) j[k] = v;
  };
  put("format", m.format);
  put("vendor", m.vendor);
  put("instrument", m.instrument);
  put("software", m.software);
  put("date", m.date);
  put("channel", m.channel);
  if (m.channels.size() > 1) {
    j["channel_index"] = m.channel_index;
    j["channels"] = m.channels;
  }
  put("value_unit", m.value_unit);
  put("comment", m.comment);
  return j;
}

Json areal(const std::string& path, const rh::HeightMap& map, const RoughnessCommandOptions& o, const Form& form, rh::SlopeScheme slope) {
  rh::RoughnessChainOptions co = chain_options(o, form);
  co.areal.slope = slope;
  const rh::ArealRoughness r = rh::roughness_chain(map, co);
  const rh::ArealParameters& p = r.parameters;
  Json j;
  j["source"] = path;
  j["kind"] = "areal";
  j["rows"] = map.rows();
  j["cols"] = map.cols();
  j["dx"] = map.dx;
  j["dy"] = map.dy;
  j["units"] = map.units;
  j["metadata"] = metadata_entry(map.metadata);
  j["valid_points"] = p.points;
  j["form"] = o.form;
  j["form_rms_residual"] = r.form.rms_residual;
  j["lambda_c"] = json_number(o.lambda_c > 0 ? o.lambda_c : NAN);
  j["lambda_s"] = json_number(o.lambda_s > 0 ? o.lambda_s : NAN);
  j["filter_edge"] = edge_name(o.periodic);
  if (r.robust) j["robust"] = robust_entry(r.robust_summary);
  j["slope_scheme"] = o.slope;
  Json q;
  q["Sa"] = json_number(p.Sa);
  q["Sq"] = json_number(p.Sq);
  q["Ssk"] = json_number(p.Ssk);
  q["Sku"] = json_number(p.Sku);
  q["Sp"] = json_number(p.Sp);
  q["Sv"] = json_number(p.Sv);
  q["Sz"] = json_number(p.Sz);
  q["Sdq"] = json_number(p.Sdq);
  q["Sdr"] = json_number(p.Sdr);
  q["Ssc"] = json_number(p.Ssc);
  q["Sal"] = json_number(p.Sal);
  q["Str"] = json_number(p.Str);
  j["parameters"] = std::move(q);
  std::cerr << path << ": " << map.cols() << " x " << map.rows() << " map, Sa " << g(p.Sa) << ", Sq " << g(p.Sq) << ", Sdq "
            << g(p.Sdq) << ", Sdr " << g(100 * p.Sdr) << " % " << map.units << '\n';
  return j;
}

Json profile(const std::string& path, const rh::Profile& prof, const RoughnessCommandOptions& o, const Form& form,
             rh::ProfileSlopeScheme slope) {
  if (form.type == rh::FormType::Sphere || form.type == rh::FormType::Cylinder)
    throw InvalidInputError("--form " + o.form + " applies to areal maps only; use poly2 for a profile");
  rh::RoughnessChainOptions co = chain_options(o, form);
  co.profile.slope = slope;
  const rh::ProfileRoughness r = rh::roughness_chain(prof, co);
  const rh::ProfileParameters& p = r.parameters;
  Json j;
  j["source"] = path;
  j["kind"] = "profile";
  j["points"] = prof.size();
  j["dx"] = prof.dx;
  j["units"] = prof.units;
  j["metadata"] = metadata_entry(prof.metadata);
  j["valid_points"] = p.points;
  j["form"] = o.form;
  j["lambda_c"] = json_number(o.lambda_c > 0 ? o.lambda_c : NAN);
  j["lambda_s"] = json_number(o.lambda_s > 0 ? o.lambda_s : NAN);
  j["filter_edge"] = edge_name(o.periodic);
  if (r.robust) j["robust"] = robust_entry(r.robust_summary);
  j["slope_scheme"] = o.slope;
  Json q;
  q["Ra"] = json_number(p.Ra);
  q["Rq"] = json_number(p.Rq);
  q["Rsk"] = json_number(p.Rsk);
  q["Rku"] = json_number(p.Rku);
  q["Rp"] = json_number(p.Rp);
  q["Rv"] = json_number(p.Rv);
  q["Rz"] = json_number(p.Rz);
  q["Rdq"] = json_number(p.Rdq);
  j["parameters"] = std::move(q);
  std::cerr << path << ": " << prof.size() << "-point profile, Ra " << g(p.Ra) << ", Rq " << g(p.Rq) << ", Rdq " << g(p.Rdq) << ' '
            << prof.units << '\n';
  return j;
}

} // namespace

CLI::App* add_roughness_command(CLI::App& app, RoughnessCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand("roughness",
                                     "Roughness parameters of height maps and profiles (X3P, MetroPro, AL3D, PLU, SUR, "
                                     "NanoScope, OPD, ...: grainshape formats lists them)");
  cmd->add_option("files", o.files, "Height-map or profile files")->required();
  cmd->add_option("--form", o.form, "Form removed first: none, mean, plane (default), poly2 (curvature), poly<N>, sphere, cylinder");
  const auto positive = CLI::Validator(
      [](const std::string& s) -> std::string {
        try {
          std::size_t used = 0;
          const double d = std::stod(s, &used);
          if (used == s.size() && std::isfinite(d) && d > 0) return {};
        } catch (const std::exception&) {
        }
        return "must be a finite length > 0, got '" + s + "'";
      },
      "LENGTH");
  cmd->add_option("--lc", o.lambda_c, "L-filter cut-off λc in the file's length unit (ISO 16610-61/-21 Gaussian); default none")->check(positive);
  cmd->add_option("--ls", o.lambda_s, "S-filter cut-off λs in the file's length unit; default none")->check(positive);
  cmd->add_flag("--periodic", o.periodic, "Filter as one period of a periodic surface (default: renormalised edges)");
  cmd->add_flag("--robust", o.robust,
                "Robust Gaussian regression L-filter (ISO 16610-71/-31): scratches, pores and spikes do not pull the "
                "mean line; needs --lc");
  cmd->add_option("--robust-order", o.robust_order,
                  "Regression order of --robust: 0 (local mean, default), 1 (local plane: no border bias on sloped data), 2 "
                  "(local quadratic: none on curved data either)")
      ->check(CLI::Range(0, 2));
  cmd->add_option("--slope", o.slope, "Sdq/Rdq difference scheme: forward (default), common, central, shape; profiles: forward, central, seven");
  cmd->add_option("--json", o.json_path, "Write the JSON report to this file instead of stdout");
  cmd->add_option("--dx", o.dx, "Column step of text matrices whose file states none (a '# dx=' line wins)")
      ->check(positive);
  cmd->add_option("--dy", o.dy, "Row step of such text matrices (default: --dx)")->check(positive);
  cmd->add_option("--units", o.units,
                  "Length unit of --dx, --dy and the heights of such text matrices (m, mm, um, nm)");
  cmd->add_option(
      "--channel", o.channel,
      "Channel of multi-channel files (AFM height, phase, ...): a name or an index (0 = first, the default)");
  return cmd;
}

int run_roughness(const RoughnessCommandOptions& o) {
  const std::optional<Form> form = parse_form(o.form);
  if (!form) {
    std::cerr << "grainshape: --form must be none, mean, plane, poly0..poly9, sphere or cylinder, got '" << o.form << "'\n";
    return exit_usage;
  }
  std::optional<rh::SlopeScheme> areal_slope;
  std::optional<rh::ProfileSlopeScheme> profile_slope;
  if (o.slope == "forward") areal_slope = rh::SlopeScheme::Forward, profile_slope = rh::ProfileSlopeScheme::Forward;
  else if (o.slope == "common") areal_slope = rh::SlopeScheme::ForwardCommonGrid;
  else if (o.slope == "central") areal_slope = rh::SlopeScheme::Central, profile_slope = rh::ProfileSlopeScheme::Central;
  else if (o.slope == "shape") areal_slope = rh::SlopeScheme::ShapeNormalisation;
  else if (o.slope == "seven") profile_slope = rh::ProfileSlopeScheme::SevenPoint;
  else {
    std::cerr << "grainshape: --slope must be forward, common, central, shape or seven, got '" << o.slope << "'\n";
    return exit_usage;
  }
  if (o.lambda_c > 0 && o.lambda_s > 0 && o.lambda_s >= o.lambda_c) {
    std::cerr << "grainshape: --ls must be smaller than --lc\n";
    return exit_usage;
  }
  if (o.robust_order != 0 && !o.robust) {
    std::cerr << "grainshape: --robust-order needs --robust\n";
    return exit_usage;
  }
  if ((o.dy > 0 || !o.units.empty()) && !(o.dx > 0)) {
    std::cerr << "grainshape: --dy and --units need --dx (they describe text matrices without a step)\n";
    return exit_usage;
  }
  if (o.robust && !(o.lambda_c > 0)) {
    std::cerr << "grainshape: --robust needs --lc (the robust filter is an L-filter)\n";
    return exit_usage;
  }
  Json doc;
  doc["grainshape_version"] = version();
  doc["surfaces"] = Json::array();
  doc["errors"] = Json::array();
  bool failed = false;
  for (const std::string& path : o.files) {
    try {
      rh::SurfaceReadOptions ro;
      ro.channel = o.channel;
      ro.dx = o.dx;
      ro.dy = o.dy;
      ro.units = o.units;
      rh::Surface s = rh::read_surface(path, ro);
      if (auto* m = std::get_if<rh::HeightMap>(&s)) {
        if (!areal_slope) throw InvalidInputError("--slope " + o.slope + " applies to profiles only");
        doc["surfaces"].push_back(areal(path, *m, o, *form, *areal_slope));
      } else {
        if (!profile_slope) throw InvalidInputError("--slope " + o.slope + " applies to areal maps only");
        doc["surfaces"].push_back(profile(path, std::get<rh::Profile>(s), o, *form, *profile_slope));
      }
    } catch (const std::exception& e) {
      const std::string msg = with_source(path, e.what());
      std::cerr << "grainshape: " << msg << '\n';
      doc["errors"].push_back(Json{{"source", path}, {"message", msg}});
      failed = true;
    }
  }
  const std::string text = doc.dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
  if (o.json_path.empty()) {
    std::cout << text << std::flush;
    if (!std::cout) {
      std::cerr << "grainshape: cannot write the JSON report to stdout\n";
      return exit_input;
    }
  } else {
    std::ofstream out(o.json_path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::cerr << "grainshape: " << o.json_path << ": cannot write the JSON report: " << std::strerror(errno) << '\n';
      return exit_input;
    }
  }
  return failed ? exit_input : exit_success;
}

int run_convert_surface(const std::string& input, const std::string& output, const std::string& channel) {
  try {
    rh::convert_to_x3p(input, output, {channel});
    const rh::Surface s = rh::read_surface(output);
    const rh::HeightMap& m = std::get<rh::HeightMap>(s);
    std::cerr << input << " -> " << output << ": " << m.cols() << " x " << m.rows() << " map, dx " << g(m.dx) << " m, "
              << rh::valid_count(m) << " valid points\n";
  } catch (const std::exception& e) {
    std::cerr << "grainshape: " << with_source(input, e.what()) << '\n';
    return exit_input;
  }
  return exit_success;
}

bool is_height_data(const std::string& path) {
  try {
    const std::string f = rh::detect_surface_format(path);
    return !f.empty() && f != "text" && f != "xyz";
  } catch (const std::exception&) {
    return false;
  }
}

void print_surface_formats() {
  const std::vector<rh::SurfaceFormat> formats = rh::surface_formats();
  std::vector<std::vector<std::string>> rows = {
      {"height format", "extensions", "read", "write", "channels", "metadata kept"}};
  for (const rh::SurfaceFormat& f : formats)
    rows.push_back({f.name, f.extensions, f.read ? "yes" : "no", f.write ? "yes" : "no", f.channels ? "yes" : "no",
                    f.read ? f.metadata : "not read: " + f.metadata});
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  std::cout << "\n";
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) {
      line += r[c];
      if (c + 1 < r.size()) line += std::string(width[c] - r[c].size() + 2, ' ');
    }
    std::cout << line << '\n';
  }
  std::cout << "(read by grainshape roughness; grainshape convert FILE OUT.x3p writes any readable one as X3P)\n"
            << std::flush;
}

} // namespace grainshape::cli
