// Sample runs from Python (docs/distributed.md): a particle's key, its records of the `--jsonl` log of
// `grainshape info` / `grainshape characterise` (docs/cli.md, "Runs over many particles") rendered here by
// the same JSON library with the same settings, so that a log written from Python — by one process or by
// many Dask workers — is the same bytes, line for line, as the CLI's, and `--resume` and `grainshape report`
// read it. Plus the label scan that splits a labelled image into label ranges.
#include "bindings.h"

#include <grainshape/analysis/analyse_particle.h>
#include <grainshape/analysis/analyse_sample.h>
#include <grainshape/analysis/particle_json.h>
#include <grainshape/imaging/image_io.h>
#include <grainshape/imaging/label_surfaces.h>
#include <grainshape/imaging/load_particles.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace grainshape::python {

namespace {

using Json = nlohmann::ordered_json;

std::string dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

/// "source: message" unless the message already names the source (as the CLI reports a failure).
std::string with_source(const std::string& source, const std::string& message) {
  if (source.empty() || message.find(source) != std::string::npos) return message;
  return source + ": " + message;
}

/// The key of the input's info entry and the entry (docs/cli.md: "image", "tet_mesh", "point_cloud"), as
/// the CLI writes them next to the particle's own keys; empty key for surface meshes. The CLI renders the
/// same fields in the same order from the same imaging::ParticleInfo.
std::pair<std::string, Json> info_entry(const imaging::ParticleInfo& info, const std::string& name) {
  if (info.image) {
    const imaging::ImageParticleInfo& s = *info.image;
    const imaging::LabelStatistics& st = s.statistics;
    Json j{{"label", st.label},
           {"voxel_count", st.voxel_count},
           {"voxel_volume", s.voxel_volume},
           {"mesh_volume", s.mesh_volume},
           {"surface", imaging::to_string(s.surface)},
           {"under_resolved", s.under_resolved},
           {"touches_border", st.touches_border},
           {"voxel_size", vec3(s.voxel_size)},
           {"box_min", st.box_min},
           {"box_max", st.box_max}};
    if (s.under_resolved)
      j["warning"] = "under-resolved: " + std::to_string(st.voxel_count) + " voxels (below " +
                     std::to_string(imaging::under_resolved_voxels) +
                     "); area, sphericity, curvature and roundness are unreliable (docs/imaging.md)";
    return {"image", j};
  }
  if (info.tet) {
    const imaging::TetParticleInfo& t = *info.tet;
    return {"tet_mesh", Json{{"body", name},
                             {"element_type", t.element_type},
                             {"tetrahedra", t.tetrahedra},
                             {"tet_volume", t.tet_volume},
                             {"surface_volume", t.surface_volume},
                             {"inverted_repaired", t.inverted_repaired},
                             {"unused_nodes", t.unused_nodes}}};
  }
  if (info.cloud) {
    const imaging::CloudParticleInfo& c = *info.cloud;
    return {"point_cloud", Json{{"points", c.points},
                                {"reconstruction", imaging::to_string(c.method)},
                                {"normals", c.normals_estimated ? "estimated" : "file"},
                                {"unoriented_normals", c.unoriented_normals},
                                {"holes_filled", c.holes_filled},
                                {"unused_points", c.unused_points},
                                {"max_distance", c.max_distance},
                                {"rms_distance", c.rms_distance},
                                {"mesh_volume", c.mesh_volume}}};
  }
  return {};
}

/// One line per entry: the key (part k of n) first, then the entry's keys; each ends in '\n'.
std::string records(const Json& key, const std::vector<Json>& entries) {
  std::string lines;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    Json record;
    record["key"] = key;
    record["key"]["part"] = k;
    record["key"]["parts"] = entries.size();
    for (auto it = entries[k].begin(); it != entries[k].end(); ++it) record[it.key()] = it.value();
    lines += dump(record) + '\n';
  }
  return lines;
}

Json key_json(const std::string& source, const std::string& name, const std::string& hash) {
  return Json{{"source", source}, {"name", name}, {"hash", hash}};
}

} // namespace

void bind_sample(py::module_& analysis, py::module_& imaging) {
  analysis.def("geometry_hash", &geometry_hash, py::arg("mesh"),
               "The particle key's hash (analysis/analyse_sample.h): 16 hex digits of FNV-1a over the arrays");
  analysis.def(
      "particle_records",
      [](const Particle& particle, const ParticleAnalysisOptions& options,
         const std::optional<imaging::ParticleInfo>& info, bool repair, const RepairOptions& repair_options) {
        std::string hash, lines;
        bool failed = false;
        {
          py::gil_scoped_release release; // the tuple below needs it back
          const Json key = key_json(particle.source, particle.name, geometry_hash(particle.mesh));
          std::vector<ParticleAnalysis> results;
          if (repair)
            results = analyse_repaired(particle, options, repair_options);
          else
            results.push_back(analyse_particle(particle, options));
          std::vector<Json> entries;
          for (const ParticleAnalysis& a : results) {
            const std::string message = a.ok() ? std::string() : with_source(a.label(), a.error);
            failed = failed || !a.ok();
            Json entry = Json::parse(particle_json(a, options, message));
            if (info) {
              auto [k, v] = info_entry(*info, particle.name);
              if (!k.empty()) entry[k] = v;
            }
            entries.push_back(std::move(entry));
          }
          hash = key["hash"].get<std::string>();
          lines = records(key, entries);
        }
        return py::make_tuple(hash, lines, failed);
      },
      py::arg("particle"), py::arg("options"), py::arg("info") = std::nullopt, py::arg("repair") = false,
      py::arg("repair_options") = RepairOptions{},
      "Analyse one particle and render its --jsonl records as grainshape characterise writes them: "
      "(hash, lines, failed); lines end in newlines, one per result (several with repair)");
  analysis.def(
      "error_record",
      [](const std::string& source, const std::string& name, const std::string& hash, const std::string& message,
         const ParticleAnalysisOptions& options) {
        ParticleAnalysis a;
        a.source = source;
        a.name = name;
        a.error = message;
        return records(key_json(source, name, hash), {Json::parse(particle_json(a, options, with_source(a.label(), message)))});
      },
      py::arg("source"), py::arg("name"), py::arg("hash"), py::arg("message"), py::arg("options"),
      "The --jsonl record of a particle that could not be analysed at all (its process died): the entry "
      "particle_json gives a ParticleAnalysis holding only source, name and error");
  analysis.def(
      "source_error_record",
      [](const std::string& source, const std::string& message) {
        return records(key_json(source, "", ""), {Json{{"source_error", with_source(source, message)}}});
      },
      py::arg("source"), py::arg("message"),
      "The --jsonl record of an input that could not be read, as the CLI writes it (name and hash empty)");
  analysis.def(
      "json_record",
      [](const std::string& source, const std::string& name, const std::string& hash, const std::string& entry) {
        return records(key_json(source, name, hash), {Json::parse(entry)});
      },
      py::arg("source"), py::arg("name"), py::arg("hash"), py::arg("entry"),
      "A --jsonl record with this key and the keys of the JSON object `entry` (a string), in their order");

  imaging.def(
      "label_statistics_of_file",
      [](const std::string& path, const std::optional<Eigen::Vector3d>& voxel_size, std::uint32_t background) {
        imaging::ImageReadOptions read;
        read.voxel_size = voxel_size;
        return imaging::label_statistics(imaging::read_label_image(path, read), background);
      },
      py::arg("path"), py::arg("voxel_size") = std::nullopt, py::arg("background") = 0, release_gil(),
      "Every label's voxel count, box and border flag of the labelled image at `path` (image_io.h, "
      "label_surfaces.h: label_statistics), ascending label order; the image is read and dropped");
}

} // namespace grainshape::python
