#pragma once
/// \file report_html.h
/// DIR/index.html of `grainshape report`: one page that needs no network — the summary tables, the charts
/// (inline SVG), a sortable, filterable table of every particle, and a 3-D view (three.js from Debian's
/// libjs-three, copied beside the page as three.min.js) of the particle clicked: its surface (from
/// particles.js beside the page, decimated for display) with its minimal box, fitted ellipsoid and
/// inscribed and bounding spheres, and its clump when the results hold one.

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace grainshape::cli {

/// One row of the particle table: the series and the particle's JSON object (its surface, when it could be
/// re-read, is row i of particles.js).
struct ReportParticle {
  std::string series;
  const nlohmann::ordered_json* particle = nullptr;
  const nlohmann::ordered_json* clump = nullptr; ///< its clump's spheres [[x, y, z, r], ...], or none
};

/// The page. `charts` are (title, SVG text) in display order; `dimension_source` names the "form" entry
/// the table shows.
std::string report_html(const nlohmann::ordered_json& summary, const std::vector<ReportParticle>& particles,
                        const std::vector<std::pair<std::string, std::string>>& charts,
                        const std::string& dimension_source);

} // namespace grainshape::cli
