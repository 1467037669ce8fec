#pragma once
/// \file report_command.h
/// `grainshape report RESULTS... --out DIR`: sample statistics, class counts, size and grading, and their
/// charts, from the JSON or JSONL results of `characterise` (each input file is one series); results of
/// `clump` among the inputs are not a series: each clump is drawn in the 3-D view of its particle.

#include <string>
#include <vector>

namespace grainshape::cli {

struct ReportOptions {
  std::vector<std::string> inputs; ///< characterise --json documents or --jsonl logs
  std::string out_dir;             ///< created; summary.json, summary.csv and the SVG charts
  std::string dims;                ///< the dimension source of sizes and charts (default: each file's first)
  bool meshes = true;              ///< re-read the particles' surfaces for the page's 3-D view (--no-meshes: not)
  bool png = true;                 ///< PNG copies of the SVG charts with rsvg-convert (--no-png: not)
};

int run_report(const ReportOptions& options);

} // namespace grainshape::cli
