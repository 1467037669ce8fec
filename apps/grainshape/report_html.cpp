#include "report_html.h"

#include "svg_chart.h"

#include <cmath>
#include <sstream>

namespace grainshape::cli {

namespace {

using Json = nlohmann::ordered_json;

std::string escape(const std::string& s) { return xml_escape(s); }

std::string cell(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return escape(v.get<std::string>());
  if (v.is_number_float()) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v.get<double>());
    return b;
  }
  return escape(v.dump());
}

const Json& at(const Json& j, const std::string& pointer) {
  static const Json null;
  const Json::json_pointer p(pointer);
  return j.contains(p) ? j.at(p) : null;
}

// The page's script: the table's sorting and filtering, the 3-D view. `window.onerror` and a console.error
// hook record problems in <body data-errors>; after the first rendering the number of lit canvas pixels is
// in <body data-canvas-pixels> (the headless-browser test reads both).
const char* const kScript = R"JS(
(function () {
  var errors = [];
  window.onerror = function (m) { errors.push(String(m)); document.body.setAttribute('data-errors', errors.join(' | ')); };
  var ce = console.error;
  console.error = function () { errors.push(Array.prototype.join.call(arguments, ' ')); document.body.setAttribute('data-errors', errors.join(' | ')); ce.apply(console, arguments); };
  var table = document.getElementById('particles');
  var rows = Array.prototype.slice.call(table.tBodies[0].rows);
  Array.prototype.forEach.call(table.tHead.rows[0].cells, function (th, col) {
    th.addEventListener('click', function () {
      var asc = th.getAttribute('data-sort') !== 'asc';
      Array.prototype.forEach.call(table.tHead.rows[0].cells, function (h) { h.removeAttribute('data-sort'); });
      th.setAttribute('data-sort', asc ? 'asc' : 'desc');
      rows.sort(function (a, b) {
        var x = a.cells[col].textContent, y = b.cells[col].textContent, nx = parseFloat(x), ny = parseFloat(y);
        var c = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : x.localeCompare(y);
        return asc ? c : -c;
      });
      rows.forEach(function (r) { table.tBodies[0].appendChild(r); });
    });
  });
  document.getElementById('filter').addEventListener('input', function (e) {
    var q = e.target.value.toLowerCase();
    rows.forEach(function (r) { r.style.display = r.textContent.toLowerCase().indexOf(q) >= 0 ? '' : 'none'; });
  });
  var view = document.getElementById('view'), info = document.getElementById('view-info');
  if (typeof THREE === 'undefined') { info.textContent = 'three.min.js not found beside the page: no 3-D view'; return; }
  var renderer = new THREE.WebGLRenderer({ canvas: view, antialias: true, preserveDrawingBuffer: true });
  renderer.setSize(view.clientWidth, view.clientHeight, false);
  renderer.setClearColor(0xffffff, 1);
  var camera = new THREE.PerspectiveCamera(35, view.clientWidth / view.clientHeight, 0.001, 1000);
  var scene = null, clump = null, angle = 0, radius = 1, target = new THREE.Vector3();
  function mat(rows) { var m = new THREE.Matrix4(); m.set(rows[0][0], rows[1][0], rows[2][0], 0, rows[0][1], rows[1][1], rows[2][1], 0, rows[0][2], rows[1][2], rows[2][2], 0, 0, 0, 0, 1); return m; }
  function wire(geometry, colour, m, centre) {
    var w = new THREE.LineSegments(new THREE.EdgesGeometry(geometry), new THREE.LineBasicMaterial({ color: colour }));
    if (m) w.applyMatrix4 ? w.applyMatrix4(m) : w.applyMatrix(m);
    w.position.set(centre[0], centre[1], centre[2]);
    return w;
  }
  function show(index) {
    var p = window.GRAINSHAPE_PARTICLES ? window.GRAINSHAPE_PARTICLES[index] : null;
    var d = JSON.parse(document.getElementById('p' + index).getAttribute('data-shape'));
    scene = new THREE.Scene();
    scene.add(new THREE.AmbientLight(0x888888));
    var light = new THREE.DirectionalLight(0xffffff, 0.8); light.position.set(1, 2, 3); scene.add(light);
    var centre = d.centroid || (d.box ? d.box.center : [0, 0, 0]);
    var shown = [];
    if (p && p.V) {
      var g = new THREE.BufferGeometry();
      var V = new Float32Array(p.V.length);
      for (var i = 0; i < p.V.length; i += 3) { V[i] = p.V[i] + p.o[0]; V[i + 1] = p.V[i + 1] + p.o[1]; V[i + 2] = p.V[i + 2] + p.o[2]; }
      var attr = new THREE.BufferAttribute(V, 3);
      if (g.setAttribute) g.setAttribute('position', attr); else g.addAttribute('position', attr);
      g.setIndex(p.F);
      g.computeVertexNormals();
      // With a clump the surface is see-through: the spheres lie mostly inside it.
      var hasClump = d.clump && d.clump.length;
      scene.add(new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: 0xc8a060, side: THREE.DoubleSide, transparent: !!hasClump, opacity: hasClump ? 0.35 : 1, depthWrite: !hasClump })));
      shown.push('surface');
    }
    if (d.box) { scene.add(wire(new THREE.BoxGeometry(d.box.dimensions[0], d.box.dimensions[1], d.box.dimensions[2]), 0x1f77b4, mat(d.box.axes), d.box.center)); shown.push('minimal box (blue)'); }
    if (d.ellipsoid) {
      var e = new THREE.SphereGeometry(1, 24, 16); var m = mat(d.ellipsoid.axes);
      m.multiply(new THREE.Matrix4().makeScale(d.ellipsoid.dimensions[0] / 2, d.ellipsoid.dimensions[1] / 2, d.ellipsoid.dimensions[2] / 2));
      scene.add(wire(e, 0x2ca02c, m, d.ellipsoid.center)); shown.push('ellipsoid (green)');
    }
    if (d.inscribed) { scene.add(wire(new THREE.SphereGeometry(d.inscribed.radius, 20, 12), 0xd62728, null, d.inscribed.center)); shown.push('inscribed sphere (red)'); }
    if (d.bounding) { scene.add(wire(new THREE.SphereGeometry(d.bounding.radius, 20, 12), 0x9467bd, null, d.bounding.center)); shown.push('bounding sphere (purple)'); }
    clump = null;
    if (d.clump && d.clump.length) {
      clump = new THREE.Group();
      var cm = new THREE.MeshLambertMaterial({ color: 0xff7f0e });
      d.clump.forEach(function (s) {
        var b = new THREE.Mesh(new THREE.SphereGeometry(s[3], 20, 14), cm);
        b.position.set(s[0], s[1], s[2]);
        clump.add(b);
      });
      scene.add(clump);
      shown.push('clump of ' + d.clump.length + ' spheres (orange)');
    }
    target.set(centre[0], centre[1], centre[2]);
    radius = 3.6 * (d.bounding ? d.bounding.radius : (d.box ? 0.6 * Math.max.apply(null, d.box.dimensions) : 1));
    info.textContent = d.label + ': ' + (shown.length ? shown.join(', ') : 'nothing to show');
    draw();
  }
  function draw() {
    if (!scene) return;
    camera.position.set(target.x + radius * Math.cos(angle), target.y + radius * Math.sin(angle), target.z + 0.5 * radius);
    camera.up.set(0, 0, 1);
    camera.lookAt(target);
    renderer.render(scene, camera);
  }
  view.addEventListener('mousemove', function (e) { if (e.buttons) { angle -= e.movementX * 0.01; draw(); } });
  rows.forEach(function (r) { r.addEventListener('click', function () { show(parseInt(r.id.slice(1), 10)); }); });
  function pixels() {
    var gl = renderer.getContext(), px = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
    gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  }
  if (rows.length) {
    show(0);
    var px = pixels(), lit = 0;
    for (var k = 0; k < px.length; k += 4) if (px[k] < 250 || px[k + 1] < 250 || px[k + 2] < 250) ++lit;
    document.body.setAttribute('data-canvas-pixels', String(lit));
  }
  // The first particle with a clump: the pixels its spheres change (drawn, then hidden).
  var first = rows.filter(function (r) { var d = JSON.parse(r.getAttribute('data-shape')); return d.clump && d.clump.length; })[0];
  if (first) {
    show(parseInt(first.id.slice(1), 10));
    var with_clump = pixels();
    clump.visible = false; draw();
    var without = pixels(), changed = 0;
    for (var q = 0; q < with_clump.length; q += 4)
      if (Math.abs(with_clump[q] - without[q]) + Math.abs(with_clump[q + 1] - without[q + 1]) + Math.abs(with_clump[q + 2] - without[q + 2]) > 30) ++changed;
    clump.visible = true; draw();
    document.body.setAttribute('data-clump-spheres', String(clump.children.length));
    document.body.setAttribute('data-clump-pixels', String(changed));
    show(0);
  }
  document.body.setAttribute('data-ready', 'yes');
})();
)JS";

} // namespace

std::string report_html(const Json& summary, const std::vector<ReportParticle>& particles,
                        const std::vector<std::pair<std::string, std::string>>& charts, const std::string& src) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>grainshape report</title>\n<style>\n"
       "body{font-family:sans-serif;margin:1.5em;color:#222} h1{font-size:1.5em} h2{font-size:1.2em;margin-top:1.6em}\n"
       "table{border-collapse:collapse;font-size:12px} th,td{border:1px solid #ccc;padding:2px 6px;text-align:right}\n"
       "th{background:#f0f0f0;cursor:pointer;position:sticky;top:0} td:first-child,td:nth-child(2),td:nth-child(3){text-align:left}\n"
       "tr:hover{background:#fff6d8} .charts{display:flex;flex-wrap:wrap;gap:12px} .charts figure{margin:0}\n"
       ".charts svg{width:380px;height:auto;border:1px solid #eee} #viewer{display:flex;gap:16px;align-items:flex-start}\n"
       "#view{width:520px;height:420px;border:1px solid #ccc} .scroll{max-height:420px;overflow:auto}\n"
       "</style></head>\n<body>\n<h1>grainshape report</h1>\n";
  h << "<p>grainshape " << escape(summary.value("grainshape_version", ""))
    << "; dimension source of sizes and charts: <code>" << escape(src)
    << "</code>. Files beside this page: summary.json, summary.csv, the charts as SVG (and PNG for documents).</p>\n";
  // Summary: per series, a few headline statistics, the classes and the grading values.
  h << "<h2>Summary</h2>\n<table><thead><tr><th>series</th><th>particles</th><th>errors</th>";
  const char* headline[] = {"d_eq", "sphericity_wadell", "convexity", "roundness.wadell", "roundness.angularity_kong_fonseca"};
  for (const char* k : headline) h << "<th>" << k << " mean ± sd</th>";
  h << "<th>D10</th><th>D50</th><th>D60</th><th>Cu</th><th>Cc</th></tr></thead><tbody>\n";
  for (const Json& s : summary["series"]) {
    h << "<tr><td>" << escape(s["name"].get<std::string>()) << "</td><td>" << s["particles"].dump() << "</td><td>"
      << s["errors"].dump() << "</td>";
    for (const char* k : headline) {
      const Json& st = s["indices"].contains(k) ? s["indices"][k] : Json();
      h << "<td>" << (st.is_null() ? "" : cell(st["mean"]) + " ± " + cell(st["sd"])) << "</td>";
    }
    for (const char* k : {"D10", "D50", "D60", "Cu", "Cc"})
      h << "<td>" << (s.contains("grading") ? cell(s["grading"][k]) : "") << "</td>";
    h << "</tr>\n";
  }
  h << "</tbody></table>\n<h2>Classes</h2>\n<table><thead><tr><th>series</th><th>system</th><th>class</th><th>count</th>"
       "<th>fraction</th></tr></thead><tbody>\n";
  for (const Json& s : summary["series"])
    for (auto sys = s["classes"].begin(); sys != s["classes"].end(); ++sys)
      for (auto c = sys.value().begin(); c != sys.value().end(); ++c)
        h << "<tr><td>" << escape(s["name"].get<std::string>()) << "</td><td>" << escape(sys.key()) << "</td><td>"
          << escape(c.key()) << "</td><td>" << c.value()["count"].dump() << "</td><td>" << cell(c.value()["fraction"])
          << "</td></tr>\n";
  h << "</tbody></table>\n<h2>Charts</h2>\n<div class=\"charts\">\n";
  for (const auto& [title, svg] : charts) {
    const std::size_t start = svg.find("<svg");
    h << "<figure title=\"" << escape(title) << "\">" << (start == std::string::npos ? svg : svg.substr(start)) << "</figure>\n";
  }
  h << "</div>\n<h2>Particles</h2>\n<p>Click a column to sort, a row to see the particle in 3-D (drag to turn it). "
       "Filter: <input id=\"filter\" placeholder=\"text in any column\"></p>\n<div id=\"viewer\"><div class=\"scroll\">"
       "<table id=\"particles\"><thead><tr>";
  const std::string f = "/form/" + src;
  const std::vector<std::pair<std::string, std::string>> columns = {
      {"series", ""},
      {"source", "/source"},
      {"name", "/name"},
      {"volume", "/volume"},
      {"sphericity", "/sphericity_wadell"},
      {"convexity", "/convexity"},
      {"S", f + "/dimensions/0"},
      {"I", f + "/dimensions/1"},
      {"L", f + "/dimensions/2"},
      {"Zingg", f + "/zingg/class"},
      {"Angelidakis", f + "/angelidakis/class"},
      {"Sneed & Folk", f + "/sneed_folk_class"},
      {"roundness", "/roundness/wadell"},
      {"angularity", "/roundness/angularity_kong_fonseca"},
      {"clump", ""}};
  for (const auto& c : columns) h << "<th>" << escape(c.first) << "</th>";
  h << "</tr></thead><tbody>\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Json& p = *particles[i].particle;
    // What the 3-D view draws besides the surface.
    Json shape;
    shape["label"] = p.value("name", "").empty() ? p.value("source", "") : p.value("source", "") + " [" + p.value("name", "") + "]";
    if (p.contains("centroid")) shape["centroid"] = p["centroid"];
    const std::string box_method = src.rfind("ellipsoid_", 0) == 0 ? "min_volume" : src;
    if (p.contains("obb") && p["obb"].contains(box_method) && p["obb"][box_method].contains("center"))
      shape["box"] = p["obb"][box_method];
    if (p.contains("ellipsoid"))
      for (auto e = p["ellipsoid"].begin(); e != p["ellipsoid"].end(); ++e)
        if (e.value().contains("center")) {
          shape["ellipsoid"] = e.value();
          break;
        }
    if (p.contains("inscribed_sphere") && p["inscribed_sphere"].contains("center")) shape["inscribed"] = p["inscribed_sphere"];
    if (p.contains("bounding_sphere") && p["bounding_sphere"].contains("center")) shape["bounding"] = p["bounding_sphere"];
    if (particles[i].clump) shape["clump"] = *particles[i].clump;
    h << "<tr id=\"p" << i << "\" data-shape=\"" << escape(shape.dump(-1, ' ', false, Json::error_handler_t::replace))
      << "\">";
    for (const auto& c : columns) {
      if (c.first == "clump")
        h << "<td>" << (particles[i].clump ? std::to_string(particles[i].clump->size()) + " spheres" : std::string())
          << "</td>";
      else h << "<td>" << (c.second.empty() ? escape(particles[i].series) : cell(at(p, c.second))) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</tbody></table></div>\n<div><canvas id=\"view\" width=\"520\" height=\"420\"></canvas><p id=\"view-info\"></p></div></div>\n"
       "<script src=\"three.min.js\"></script>\n<script src=\"particles.js\"></script>\n<script>"
    << kScript << "</script>\n</body></html>\n";
  return h.str();
}

} // namespace grainshape::cli
