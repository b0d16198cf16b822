// cfddem-advise: which cell sizes and void-fraction method the reference map of
// Peng et al. (2014) allows for a domain, a particle size and a mesh (README).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/program.hpp"
#include "studies/advise/advice_json.hpp"
#include "studies/advise/advice_text.hpp"
#include "studies/advise/case_advice_output.hpp"
#include "studies/advise/case_input.hpp"
#include "studies/advise/case_histogram.hpp"
#include "studies/advise/case_vtu.hpp"
#include "studies/advise/packed_bed_output.hpp"
#include "studies/casemesh/cell_geometry.hpp"
#include "studies/advise/figures.hpp"
#include "studies/advise/literature_report.hpp"
#include "studies/plot/gnuplot.hpp"
#include "studies/refmap/thresholds_file.hpp"

namespace advise = cfddem::advise;
namespace core = cfddem::core;
namespace refmap = cfddem::refmap;

namespace {

struct Output {
  bool json = false;
  std::string plot;
  std::string thresholds;  // criteria file; empty: the seed's
};

void add_output_flags(CLI::App& app, Output& out) {
  app.add_flag("--json", out.json, "print one JSON object instead of text (lengths in metres)");
  app.add_option("--plot", out.plot, "draw the map to this PNG file");
  app.add_option("--thresholds", out.thresholds,
                 "use the criteria in this JSON file (e.g. a campaign's measured ones) instead of the seed's");
}

struct Criteria {
  refmap::Thresholds thresholds;
  std::string source;
};

Criteria criteria(const Output& out) {
  if (out.thresholds.empty()) return {refmap::kSeedThresholds, advise::kSeedThresholdsSource};
  return {refmap::read_thresholds_file(out.thresholds, "--thresholds"), out.thresholds};
}

std::optional<std::filesystem::path> plot_target(const Output& out) {
  if (out.plot.empty()) return std::nullopt;
  const std::filesystem::path p(out.plot);
  if (p.extension() != ".png") throw core::InputError("--plot", out.plot, "must name a .png file");
  core::require_writable_file(p, "--plot");
  return p;
}

void emit(const Output& out, nlohmann::json json, const std::string& text, const advise::MapFigure* figure) {
  if (const auto target = plot_target(out)) {
    cfddem::plot::render_png(advise::map_script(*figure), *target);
    json["plot"] = target->string();
  }
  if (out.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << text;
    if (json.contains("plot")) std::cout << "Figure: " << json["plot"].get<std::string>() << "\n";
  }
}

void json_or_text(const Output& out, const nlohmann::json& json, const std::string& text) {
  if (out.json) std::cout << json.dump(2) << "\n";
  else std::cout << text;
}

void run_advice(const advise::RawAdviceArgs& raw, const Output& out) {
  const auto request = advise::parse_advice_request(raw);
  const auto c = criteria(out);
  plot_target(out);  // reject a bad path before any work
  const auto result = advise::compute_advice(request, c.thresholds, c.source);
  const auto figure = advise::advice_figure(result);
  emit(out, advise::advice_json(result), advise::advice_text(result), &figure);
}

void run_literature(const std::string& data, const Output& out) {
  const auto c = criteria(out);
  plot_target(out);
  const auto table = data.empty() ? cfddem::literature::load_table4(cfddem::literature::embedded_table4(),
                                                                    cfddem::literature::kEmbeddedTable4Name)
                                  : cfddem::literature::load_table4_file(data);
  const auto check = refmap::check_literature(table.cases, c.thresholds);
  const auto figure = advise::literature_figure(check, c.thresholds);
  emit(out, advise::literature_json(table, check, c.thresholds, c.source),
       advise::literature_text(table, check, c.thresholds, c.source), &figure);
}

void run_map(const Output& out) {
  if (out.plot.empty()) throw core::InputError("--plot", "", "is required: the PNG file to draw the map to");
  const auto c = criteria(out);
  plot_target(out);
  advise::MapFigure figure;
  figure.thresholds = c.thresholds;
  figure.title = "Reference map for the CFD-DEM cell size (Peng et al. 2014, Fig. 11)";
  nlohmann::json json{{"tool", "cfddem-advise map"},
                      {"thresholds", refmap::thresholds_to_json(figure.thresholds)},
                      {"thresholds_source", c.source},
                      {"alphas", figure.reference_alphas}};
  emit(out, json, "Reference map with alpha = 40, 93, 180, 300, 450, 650\n", &figure);
}

struct CaseArgs {
  std::string openfoam, mfix, domain, dims = "auto", cells_csv, vtu, dp_file;
  std::vector<std::string> diameters;
  double coarse_grain = 1;
  std::optional<double> bed_height;
};

void run_case(const CaseArgs& args, const Output& out) {
  advise::CaseRequest request;
  request.dims = advise::parse_dims(args.dims);
  if (args.bed_height && !(*args.bed_height > 0 && std::isfinite(*args.bed_height)))
    throw core::InputError("--bed-height", fmt::format("{}", *args.bed_height), "must be a height > 0 m");
  request.bed_height = args.bed_height;
  if (!args.domain.empty()) request.domain = core::parse_length_triple(args.domain, "--domain");
  const auto c = criteria(out);
  const auto png = plot_target(out);
  if (!args.cells_csv.empty()) core::require_writable_file(args.cells_csv, "--cells-csv");
  if (!args.vtu.empty() && std::filesystem::path(args.vtu).extension() != ".vtu")
    throw core::InputError("--vtu", args.vtu, "must name a .vtu file (VTK XML unstructured grid)");
  if (!args.vtu.empty()) core::require_writable_file(args.vtu, "--vtu");
  const auto mesh = advise::read_case({args.openfoam, args.mfix, args.diameters, args.dp_file, args.coarse_grain}, request);
  const auto geometry = cfddem::casemesh::cell_geometry(mesh);
  const auto advice = advise::advise_case(mesh, geometry, request, c.thresholds, c.source);
  if (!args.cells_csv.empty()) core::write_file_atomically(args.cells_csv, advise::case_cells_csv(advice));
  if (!args.vtu.empty()) core::write_file_atomically(args.vtu, advise::case_vtu(mesh, advice));
  auto json = advise::case_advice_json(advice);
  std::string text = advise::case_advice_text(advice);
  if (png) {
    cfddem::plot::render_png(advise::case_histogram_script(advice), *png);
    json["plot"] = png->string();
    text += "Figure: " + png->string() + "\n";
  }
  for (const auto& [key, file] : {std::pair{"cells_csv", args.cells_csv}, std::pair{"vtu", args.vtu}}) {
    if (file.empty()) continue;
    json[key] = file;
    text += fmt::format("{}: {}\n", key == std::string("vtu") ? "ParaView file" : "Cells", file);
  }
  json_or_text(out, json, text);
}

struct PackedBedArgs {
  std::string bed, domain, dims = "3d";
  std::vector<std::string> grids;
};

void run_packed_bed(const PackedBedArgs& args, const Output& out) {
  if (args.bed.empty()) throw core::InputError("--bed", "", "is required: a bed CSV (id,x,y,z,radius,density)");
  if (args.domain.empty()) throw core::InputError("--domain", "", "is required: the bed's box LXxLYxLZ");
  if (args.grids.empty()) throw core::InputError("--cells", "", "is required: one or more grids NXxNYxNZ");
  if (!out.plot.empty() || !out.thresholds.empty())
    throw core::InputError(out.plot.empty() ? "--thresholds" : "--plot", out.plot.empty() ? out.thresholds : out.plot,
                           "does not apply to packed-bed");
  const auto chosen = advise::parse_dims(args.dims);
  if (!chosen) throw core::InputError("--dims", args.dims, "must be 3d or 2d: a packed bed has no mesh to choose from");
  const refmap::Dims dims = *chosen;
  const auto box = core::parse_length_triple(args.domain, "--domain");
  std::vector<std::array<int, 3>> grids;
  for (const auto& g : args.grids) {
    const auto cells = core::parse_count_triple(g, "--cells");
    grids.push_back({static_cast<int>(cells[0]), static_cast<int>(cells[1]), static_cast<int>(cells[2])});
  }
  const auto check = cfddem::pcmcheck::check_packed_bed_file(args.bed, {box[0], box[1], box[2]}, grids, dims);
  json_or_text(out, advise::packed_bed_json(check, args.bed), advise::packed_bed_text(check, args.bed));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cfddem-advise: CFD-DEM cell size and void-fraction method from the reference map of Peng et al., "
               "AIChE J 60 (2014) 2000 (Eq. 16-19). Lengths in metres unless suffixed (90x8x500mm, 1.545mm)."};
  advise::RawAdviceArgs raw;
  Output out;
  app.add_option("--domain", raw.domain, "domain LXxLYxLZ (y is the depth, z vertical), e.g. 90x8x500mm");
  app.add_option("--dp", raw.diameters, "particle diameter(s), comma-separated; for a mixture the largest is used");
  app.add_option("--dp-file", raw.dp_file,
                 "a size distribution instead: a bed CSV (radius column) or diameter[,number_fraction|mass_fraction]");
  app.add_option("--coarse-grain", raw.coarse_grain, "parcels of K particle diameters (CFDEM/MFiX coarse graining)");
  app.add_option("--cells", raw.cells, "classify a mesh given by its cell counts NXxNYxNZ");
  app.add_option("--cell", raw.cell, "classify a mesh given by its cell edges DXxDYxDZ");
  app.add_option("--dims", raw.dims,
                 "3d (volume-based sizes), 2d (area-based, for 2-D/pseudo-2-D) or auto (2d when the mesh has one "
                 "cell in depth)");
  add_output_flags(app, out);

  std::string data;
  Output lit_out;
  auto* literature = app.add_subcommand("literature", "classify the 47 literature cases of the seed's Table 4");
  literature->add_option("--data", data, "read the cases from this CSV instead of the built-in table");
  add_output_flags(*literature, lit_out);

  CaseArgs case_args;
  Output case_out;
  auto* kase = app.add_subcommand("case", "advise a user's own OpenFOAM or MFiX mesh cell by cell");
  kase->add_option("--openfoam", case_args.openfoam, "the case folder (with constant/polyMesh), ASCII or binary, plain or gzipped");
  kase->add_option("--mfix", case_args.mfix,
                   "an MFiX project (.mfx or mfix.dat): its Cartesian mesh, uniform, dx lists or control points, "
                   "and (without --dp) the largest DEM/CGP d_p0");
  kase->add_option("--dp", case_args.diameters, "particle diameter(s); for a mixture the largest is used");
  kase->add_option("--dp-file", case_args.dp_file, "a size distribution instead of --dp (as for the domain advice)");
  kase->add_option("--coarse-grain", case_args.coarse_grain, "parcels of K particle diameters");
  kase->add_option("--dims", case_args.dims, "3d, 2d or auto (2d when every cell spans the mesh's depth y)");
  kase->add_option("--domain", case_args.domain, "domain LXxLYxLZ for S_d (default: the mesh's volume-equivalent size)");
  kase->add_option("--bed-height", case_args.bed_height, "advise only the cells whose centroid is at most this high (m)");
  kase->add_option("--cells-csv", case_args.cells_csv, "write every advised cell's verdict to this CSV");
  kase->add_option("--vtu", case_args.vtu, "write the advised cells with their verdicts for ParaView (.vtu)");
  add_output_flags(*kase, case_out);

  PackedBedArgs packed_args;
  Output packed_out;
  auto* packed = app.add_subcommand("packed-bed", "an a-priori PCM check: map a packed bed with PCM and the exact method");
  packed->add_option("--bed", packed_args.bed, "the bed CSV (id,x,y,z,radius,density), e.g. cfddem settle's");
  packed->add_option("--domain", packed_args.domain, "the bed's box LXxLYxLZ, origin at a corner");
  packed->add_option("--cells", packed_args.grids, "grids NXxNYxNZ to check (several: a sweep)");
  packed->add_option("--dims", packed_args.dims, "S_c volume based (3d, as campaign 1) or area based (2d)");
  add_output_flags(*packed, packed_out);

  Output map_out;
  auto* map = app.add_subcommand("map", "draw the reference map alone (Fig. 11 analog)");
  add_output_flags(*map, map_out);
  app.require_subcommand(0, 1);

  return core::run_program("cfddem-advise", app, argc, argv, [&] {
    if (*literature) {
      run_literature(data, lit_out);
    } else if (*packed) {
      run_packed_bed(packed_args, packed_out);
    } else if (*kase) {
      run_case(case_args, case_out);
    } else if (*map) {
      run_map(map_out);
    } else {
      run_advice(raw, out);
    }
  });
}
