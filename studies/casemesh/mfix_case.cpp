#include "studies/casemesh/mfix_case.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "studies/casemesh/mfix_grid.hpp"
#include "studies/casemesh/structured_mesh.hpp"

namespace cfddem::casemesh {

namespace {

std::string upper_case(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

// The axis gravity points along: the largest |gravity_a|, y when none is given (MFiX's default,
// gravity_y = -gravity).
int vertical_axis(const MfixKeywords& k) {
  const std::array<double, 3> g{std::abs(k.number("gravity_x").value_or(0.0)), std::abs(k.number("gravity_y").value_or(0.0)),
                                std::abs(k.number("gravity_z").value_or(0.0))};
  if (g[0] == 0 && g[1] == 0 && g[2] == 0) return 1;
  return static_cast<int>(std::max_element(g.begin(), g.end()) - g.begin());
}

std::vector<double> nodes_of(const MfixAxis& a) {
  std::vector<double> n{a.lower};
  for (const double w : a.widths) n.push_back(n.back() + w);
  return n;
}

std::vector<MfixSolids> discrete_solids(const MfixKeywords& k, std::vector<std::string>& notes) {
  std::vector<MfixSolids> out;
  const int phases = k.integer("mmax").value_or(static_cast<int>(k.indices("d_p0").size()));
  for (int m = 1; m <= phases; ++m) {
    const std::string model = upper_case(k.text("solids_model", {m}).value_or("TFM"));  // MFiX's default
    if (model != "DEM" && model != "CGP") {
      notes.push_back(fmt::format("solids phase {} is {}, not discrete particles: not advised on", m, model));
      continue;
    }
    const auto d = k.number("d_p0", {m});
    if (!d || !(*d > 0))
      throw core::InputError(k.where("d_p0", {m}), d ? fmt::format("{}", *d) : "",
                             fmt::format("must be the {} phase's particle diameter > 0 m", model));
    double parcel = *d;
    if (model == "CGP") {
      const double weight = k.number("cgp_stat_wt", {m}).value_or(1.0);
      if (!(weight >= 1))
        throw core::InputError(k.where("cgp_stat_wt", {m}), fmt::format("{}", weight),
                               "must be >= 1 (real particles per parcel)");
      parcel = *d * std::cbrt(weight);  // MFiX check_bc_dem.f scales diameters by stat_wt^(1/3)
    }
    out.push_back({m, model, *d, parcel, k.where("d_p0", {m})});
  }
  return out;
}

}  // namespace

MfixCase read_mfix_case(const std::filesystem::path& file) { return mfix_case(MfixKeywords::read(file)); }

MfixCase mfix_case(const MfixKeywords& k) {
  if (const auto c = k.text("coordinates"); c && upper_case(*c) != "CARTESIAN")
    throw core::InputError(k.where("coordinates"), *c,
                           "is not read: only Cartesian meshes are boxes (give --domain and --cells by hand)");
  const std::array<MfixAxis, 3> axes{mfix_axis(k, 'x'), mfix_axis(k, 'y'), mfix_axis(k, 'z')};
  const double cells = static_cast<double>(axes[0].widths.size()) * static_cast<double>(axes[1].widths.size()) *
                       static_cast<double>(axes[2].widths.size());
  if (cells > kMaxMfixCells)
    throw core::InputError(k.where("imax"), fmt::format("{} x {} x {} cells", axes[0].widths.size(), axes[1].widths.size(),
                                                        axes[2].widths.size()),
                           fmt::format("is more than the {:g} cells cfddem-advise reads of an MFiX mesh", kMaxMfixCells));
  const int up = vertical_axis(k);
  const int across = up == 0 ? 1 : 0, depth = 3 - up - across;
  MfixCase c;
  c.mesh = structured_mesh({nodes_of(axes[static_cast<std::size_t>(across)]), nodes_of(axes[static_cast<std::size_t>(depth)]),
                            nodes_of(axes[static_cast<std::size_t>(up)])},
                           "MFiX project");
  c.axes = fmt::format("MFiX {}, {}, {} as x, y, z (gravity along {})", axes[static_cast<std::size_t>(across)].name,
                       axes[static_cast<std::size_t>(depth)].name, axes[static_cast<std::size_t>(up)].name,
                       axes[static_cast<std::size_t>(up)].name);
  if (k.logical("cartesian_grid").value_or(false))
    c.notes.push_back("cartesian_grid = .True.: the advice is for the background mesh; cells cut by the geometry "
                      "(STL or quadrics) are smaller than listed");
  c.solids = discrete_solids(k, c.notes);
  return c;
}

}  // namespace cfddem::casemesh
