// skinwbc-calibrate: skin spatial calibration (ch. 2) of a poke dataset: taxel file out; with a
// reference, the error table of Fig. 2.6 / 2.9 (per dataset and cumulative).
#include "skinwbc/cli.hpp"
#include "skinwbc/data_dir.hpp"
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "skinwbc/estimation/skin_calibration.hpp"
#include "skinwbc/estimation/skin_files.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::estimation;

namespace {
// A method that did not run (no mesh, no layout) or located no taxel has no figure: null.
std::string mm(const ErrorStats& s, double v) {
  if (!s.run || s.n == 0) return "null";
  std::ostringstream o;
  o << 1e3 * v;
  return o.str();
}
void json_stats(std::ostream& o, const char* name, const ErrorStats& s) {
  o << "\"" << name << "\": {\"run\": " << (s.run ? "true" : "false") << ", \"mean_mm\": " << mm(s, s.mean) << ", \"std_mm\": " << mm(s, s.std)
    << ", \"max_mm\": " << mm(s, s.max) << ", \"taxels\": " << s.n << ", \"missing\": " << s.missing << "}";
}
// Fig. 2.6 / 2.9 as SVG: per dataset (left) and cumulative (right) mean error with a std whisker,
// blue unconstrained, red mesh-constrained.
void write_svg(const std::string& path, const CalibrationReport& rep) {
  std::ofstream o(path);
  const int W = 900, H = 360, n = static_cast<int>(rep.rows.size());
  double top = 1;
  for (const auto& r : rep.rows)
    for (const ErrorStats* s : {&r.unconstrained, &r.mesh, &r.cumulative_unconstrained, &r.cumulative_mesh})
      top = std::max(top, 1e3 * (s->mean + s->std));
  top = std::ceil(top / 5) * 5;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' font-family='sans-serif' font-size='12'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n";
  auto panel = [&](int x0, const char* title, bool cumulative) {
    const int pw = 400, ph = 260, y0 = 50;
    o << "<text x='" << x0 + pw / 2 << "' y='30' text-anchor='middle'>" << title << "</text>\n";
    o << "<line x1='" << x0 << "' y1='" << y0 + ph << "' x2='" << x0 + pw << "' y2='" << y0 + ph << "' stroke='black'/>\n";
    o << "<line x1='" << x0 << "' y1='" << y0 << "' x2='" << x0 << "' y2='" << y0 + ph << "' stroke='black'/>\n";
    for (int t = 0; t <= static_cast<int>(top); t += 5) {
      const double y = y0 + ph - ph * t / top;
      o << "<text x='" << x0 - 6 << "' y='" << y + 4 << "' text-anchor='end'>" << t << "</text>\n";
    }
    for (int k = 0; k < n; ++k) {
      const auto& r = rep.rows[static_cast<std::size_t>(k)];
      const ErrorStats* s[2] = {cumulative ? &r.cumulative_unconstrained : &r.unconstrained, cumulative ? &r.cumulative_mesh : &r.mesh};
      const char* colour[2] = {"#3060c0", "#c03030"};
      for (int m = 0; m < 2; ++m) {
        const double bw = pw / (n * 2.5), x = x0 + 10 + k * pw / n + m * bw;
        const double hm = ph * 1e3 * s[m]->mean / top, hs = ph * 1e3 * s[m]->std / top;
        o << "<rect x='" << x << "' y='" << y0 + ph - hm << "' width='" << bw << "' height='" << hm << "' fill='" << colour[m] << "'/>\n";
        o << "<line x1='" << x + bw / 2 << "' y1='" << y0 + ph - hm - hs << "' x2='" << x + bw / 2 << "' y2='" << y0 + ph - hm + hs
          << "' stroke='black'/>\n";
      }
      o << "<text x='" << x0 + 10 + k * pw / n + pw / (n * 2.5) << "' y='" << y0 + ph + 16 << "' text-anchor='middle'>" << k + 1 << "</text>\n";
    }
  };
  panel(60, "per dataset (Fig. 2.6), mm", false);
  panel(500, "cumulative average (Fig. 2.9), mm", true);
  o << "<text x='60' y='350' fill='#3060c0'>unconstrained</text><text x='180' y='350' fill='#c03030'>mesh-constrained</text>\n</svg>\n";
  if (!o) throw EstimationError(path + ": write failed");
}

// The error table beside the thesis's Fig. 2.9.
void print_table(const CalibrationReport& rep) {
  std::printf("%-8s %6s %6s | %-24s | %-24s | %-24s | %-24s\n", "dataset", "used", "drop", "unconstrained mean/std/max", "mesh mean/std/max",
              "cumul. unconstrained", "cumul. mesh");
  auto cell = [](const ErrorStats& s) {
    char b[64];
    if (!s.run) return std::string("not run");
    if (s.n == 0) std::snprintf(b, sizeof b, "no estimate (%d missing)", s.missing);
    else std::snprintf(b, sizeof b, "%5.1f %5.1f %5.1f mm (%d)", 1e3 * s.mean, 1e3 * s.std, 1e3 * s.max, s.n);
    return std::string(b);
  };
  for (const auto& r : rep.rows)
    std::printf("%-8d %6d %6d | %-24s | %-24s | %-24s | %-24s\n", r.dataset + 1, r.events_used, r.events_dropped, cell(r.unconstrained).c_str(),
                cell(r.mesh).c_str(), cell(r.cumulative_unconstrained).c_str(), cell(r.cumulative_mesh).c_str());
  std::printf("thesis (Fig. 2.9, all datasets): 7.2 mm unconstrained, 6.6 mm mesh-constrained (max 18.5 / 19.4 mm)\n");
  std::printf("beyond the thesis, all events in one solve: unconstrained %s, mesh %s; with neighbour spacing and smoothness (2.4): %s\n",
              cell(rep.pooled_unconstrained_error).c_str(), cell(rep.pooled_mesh_error).c_str(), cell(rep.neighbour_constrained_error).c_str());
}

void write_json(const std::string& path, const CalibrationReport& rep, int ntaxels) {
  std::ofstream js(path);
  const auto& last = rep.rows.back();
  const auto &cu = last.cumulative_unconstrained, &cm = last.cumulative_mesh;
  js << "{\n  \"mean_error_mm_unconstrained\": " << mm(cu, cu.mean) << ",\n  \"mean_error_mm_mesh\": " << mm(cm, cm.mean)
     << ",\n  \"max_error_mm_unconstrained\": " << mm(cu, cu.max) << ",\n  \"max_error_mm_mesh\": " << mm(cm, cm.max)
     << ",\n  \"std_error_mm_unconstrained\": " << mm(cu, cu.std) << ",\n  \"std_error_mm_mesh\": " << mm(cm, cm.std)
     << ",\n  \"taxels\": " << ntaxels << ",\n  ";
  const std::pair<const char*, const ErrorStats*> pooled[] = {{"pooled_unconstrained", &rep.pooled_unconstrained_error},
                                                              {"pooled_mesh", &rep.pooled_mesh_error},
                                                              {"neighbour_constrained", &rep.neighbour_constrained_error}};
  for (std::size_t k = 0; k < std::size(pooled); ++k) {
    if (k) js << ",\n  ";
    json_stats(js, pooled[k].first, *pooled[k].second);
  }
  js << ",\n  \"thesis\": {\"mean_error_mm_unconstrained\": 7.2, \"mean_error_mm_mesh\": 6.6, \"max_error_mm_unconstrained\": 18.5, \"max_error_mm_mesh\": 19.4},\n  \"datasets\": [\n";
  for (std::size_t k = 0; k < rep.rows.size(); ++k) {
    const auto& r = rep.rows[k];
    js << "    {\"dataset\": " << r.dataset + 1 << ", \"events_used\": " << r.events_used << ", \"events_dropped\": " << r.events_dropped << ", ";
    const std::pair<const char*, const ErrorStats*> stats[] = {{"unconstrained", &r.unconstrained},
                                                               {"mesh", &r.mesh},
                                                               {"cumulative_unconstrained", &r.cumulative_unconstrained},
                                                               {"cumulative_mesh", &r.cumulative_mesh}};
    for (std::size_t j = 0; j < std::size(stats); ++j) {
      if (j) js << ", ";
      json_stats(js, stats[j].first, *stats[j].second);
    }
    js << "}" << (k + 1 < rep.rows.size() ? "," : "") << "\n";
  }
  js << "  ]\n}\n";
  if (!js) throw EstimationError(path + ": write failed");
}

void write_csv(const std::string& path, const CalibrationReport& rep) {
  std::ofstream cs(path);
  cs << "dataset,events_used,events_dropped,unc_mean_mm,unc_std_mm,unc_max_mm,mesh_mean_mm,mesh_std_mm,mesh_max_mm,"
        "cum_unc_mean_mm,cum_unc_std_mm,cum_unc_max_mm,cum_mesh_mean_mm,cum_mesh_std_mm,cum_mesh_max_mm\n";
  for (const auto& r : rep.rows) {
    cs << r.dataset + 1 << ',' << r.events_used << ',' << r.events_dropped;
    for (const ErrorStats* s : {&r.unconstrained, &r.mesh, &r.cumulative_unconstrained, &r.cumulative_mesh})
      if (s->run && s->n > 0) cs << ',' << 1e3 * s->mean << ',' << 1e3 * s->std << ',' << 1e3 * s->max;
      else cs << ",,,";  // not run, or no estimate
    cs << '\n';
  }
  if (!cs) throw EstimationError(path + ": write failed");
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Skin spatial calibration (thesis ch. 2): taxel positions from poking events, F/T wrenches and joint angles."};
  std::string dataset, out, reference, layout_path, mesh_path, json, csv, urdf = cli::data_dir("robots") + "/humanoid23.urdf";
  bool use_mesh_output = true, generated_mesh = false;
  CalibrationOptions o;
  app.add_option("dataset", dataset, "poke dataset (skinwbc-skin-dataset)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", out,
                 "positions file to write, in iCub's format (mesh-constrained estimates, or unconstrained without a mesh; the header "
                 "from --reference or --layout when they have one)");
  app.add_option("--reference", reference, "true taxel file: print the error table")->check(CLI::ExistingFile);
  app.add_option("--layout", layout_path,
                 "nominal taxel file (the design): §2.4's neighbours and their distances, for the neighbour-constrained method")
      ->check(CLI::ExistingFile);
  app.add_option("--mesh", mesh_path, "surface mesh (9 numbers a triangle) for (2.9)")->check(CLI::ExistingFile);
  app.add_flag("--forearm-mesh", generated_mesh, "use the generated forearm patch's mesh");
  app.add_flag("!--unconstrained-output", use_mesh_output, "write the unconstrained estimates");
  app.add_option("--json", json, "write the error table as JSON");
  app.add_option("--csv", csv, "write the error table as CSV");
  std::string svg;
  app.add_option("--svg", svg, "plot the error table (Fig. 2.6 / 2.9) as SVG");
  app.add_option("--urdf", urdf, "robot model")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--max-active", o.max_active, "drop events with more active taxels")->capture_default_str()->check(skinwbc::cli::positive);
  app.add_option("--axis-offset-max", o.axis_offset_max, "(2.3) filter: drop events with |f.m|/|f|^2 above this (m)")
      ->capture_default_str()
      ->check(skinwbc::cli::positive);
  app.add_option("--smoothness", o.smoothness_weight, "(2.4) smooth-surface penalty weight")
      ->capture_default_str()
      ->check(skinwbc::cli::non_negative);
  app.add_option("--spacing", o.spacing_weight, "(2.4) neighbour-spacing penalty weight (layout distance +-20 %)")
      ->capture_default_str()
      ->check(skinwbc::cli::non_negative);
  app.add_option("--candidates", o.candidate_triangles, "triangles tried per taxel in (2.9)")->capture_default_str()->check(skinwbc::cli::positive);
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  try {
    const model::Model m = model::model_from_urdf_file(urdf);
    std::fprintf(stderr, "reading %s ...\n", dataset.c_str());
    const PokeDataset d = read_dataset_file(dataset);
    std::vector<MeshTriangle> mesh;
    if (!mesh_path.empty()) mesh = read_mesh_file(mesh_path);
    else if (generated_mesh) mesh = make_forearm_patch(d.skin_frame).mesh;  // the generated patch, in the dataset's skin frame
    std::vector<std::string> warnings;
    std::vector<Taxel> ref, layout;
    SkinPositions header;  // iCub's header (name, spatial_sampling, taxel2Repr), from the reference or the layout
    for (const auto& [path, taxels] : {std::pair{layout_path, &layout}, std::pair{reference, &ref}}) {
      if (path.empty()) continue;
      SkinPositions p = read_skin_positions(path, &warnings);
      *taxels = std::move(p.taxels);
      if (!p.name.empty()) header = std::move(p);
    }
    for (const auto& [path, taxels] : {std::pair{reference, &ref}, std::pair{layout_path, &layout}})
      if (!path.empty() && taxels->size() != static_cast<std::size_t>(d.ntaxels))
        throw EstimationError(path + ": " + std::to_string(taxels->size()) + " taxels, the dataset " + dataset + " " + std::to_string(d.ntaxels));
    CalibrationReport rep;
    try {
      rep = run_calibration(m, d, mesh, reference.empty() ? nullptr : &ref, layout_path.empty() ? nullptr : &layout, o, [](int k, int n) {
        if (k < n) std::fprintf(stderr, "  dataset %d/%d\n", k + 1, n);
      });
    } catch (const std::exception& e) {  // the dataset's content (a frame or joint the model lacks, no rest samples)
      throw EstimationError(dataset + ": " + e.what());
    }
    warnings.insert(warnings.end(), rep.warnings.begin(), rep.warnings.end());
    for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (rep.rows.empty()) throw EstimationError(dataset + ": no dataset calibrated");
    if (!out.empty()) {
      const auto& est = use_mesh_output && !mesh.empty() ? rep.mesh : rep.unconstrained;
      const auto located = std::count_if(est.begin(), est.end(), [](const TaxelEstimate& e) { return e.valid; });
      if (located == 0) throw EstimationError(dataset + ": no taxel could be located (too few usable events); " + out + " not written");
      if (header.name.empty()) header.name = d.skin_frame;
      header.taxels = estimated_taxels(est, mesh);
      write_skin_positions_file(out, header);  // iCub's format: skinManager and skinGui read it
      if (located < static_cast<long>(est.size()))
        std::fprintf(stderr, "warning: %ld of %zu taxels not located: zero lines in %s\n", static_cast<long>(est.size()) - located, est.size(),
                     out.c_str());
      std::fprintf(stderr, "wrote %s\n", out.c_str());
    }
    if (!reference.empty()) print_table(rep);
    if (!json.empty() && !reference.empty()) write_json(json, rep, d.ntaxels);
    if (!csv.empty() && !reference.empty()) write_csv(csv, rep);
    if (!svg.empty() && !reference.empty()) write_svg(svg, rep);
    if ((!json.empty() || !csv.empty() || !svg.empty()) && reference.empty())
      std::fprintf(stderr, "note: --json, --csv and --svg need --reference\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-calibrate: %s\n", e.what());
    return 1;
  }
  return 0;
}
