#include "studies/advise/case_input.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "studies/advise/advice_request.hpp"
#include "studies/casemesh/mfix_case.hpp"

namespace cfddem::advise {

casemesh::PolyMesh read_case(const CaseSources& args, CaseRequest& request) {
  if (args.openfoam.empty() == args.mfix.empty())
    throw core::InputError(args.openfoam.empty() ? "--openfoam" : "--mfix", args.openfoam.empty() ? "" : args.mfix,
                           "exactly one of --openfoam CASE and --mfix PROJECT.mfx is required");
  const bool sizes_given = !args.diameters.empty() || !args.dp_file.empty();
  if (sizes_given || args.mfix.empty()) {
    AdviceRequest sizes{};
    read_particle_sizes({"", args.diameters, "", "", "auto", args.dp_file, args.coarse_grain}, sizes);
    request.particle_diameter = sizes.particle_diameter;
    request.diameter_source = args.dp_file.empty() ? "--dp" : "--dp-file";
  }
  if (!args.openfoam.empty()) {
    request.source = args.openfoam;
    return casemesh::read_poly_mesh(args.openfoam);
  }
  auto project = casemesh::read_mfix_case(args.mfix);
  request.source = args.mfix;
  request.axes = project.axes;
  request.notes = project.notes;
  if (!sizes_given) {
    check_coarse_grain(args.coarse_grain);
    if (project.solids.empty())
      throw core::InputError("--dp", "", fmt::format("is required: {} has no DEM or CGP solids phase to read d_p0 from", args.mfix));
    const auto& largest = *std::max_element(project.solids.begin(), project.solids.end(),
                                            [](const auto& a, const auto& b) { return a.parcel < b.parcel; });
    request.particle_diameter = args.coarse_grain * largest.parcel;
    try {
      check_particle_diameter(request.particle_diameter);
    } catch (const core::InputError& e) {  // name the keyword the diameter came from
      throw core::InputError(largest.where, e.value(), e.rule());
    }
    request.diameter_source = fmt::format("d_p0({}) = {:g} m, {}{}{}", largest.phase, largest.diameter, largest.model,
                                          largest.model == "CGP" ? ", parcels d_p0 cgp_stat_wt^(1/3)" : "",
                                          args.coarse_grain != 1 ? fmt::format(", x {:g} (--coarse-grain)", args.coarse_grain) : "");
  }
  return std::move(project.mesh);
}

}  // namespace cfddem::advise
