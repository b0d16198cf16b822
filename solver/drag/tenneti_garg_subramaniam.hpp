#pragma once
// Tenneti, Garg & Subramaniam (2011), Int. J. Multiphase Flow 37:1072, from particle-resolved DNS of
// random fixed arrays (0.1 <= phi <= 0.5, Re <= 300). With phi = 1 - eps and Re = rho eps |u - v| d / mu:
//   F = F_isol(Re) / eps^3 + 5.81 phi / eps^3 + 0.48 phi^(1/3) / eps^4 + phi^3 Re (0.95 + 0.61 phi^3 / eps^2),
// F_isol = C_d Re / 24 of one sphere (Schiller & Naumann, as seed Eq. 9 corrected). F normalises the
// total fluid force, the mean pressure gradient's part included (a fixed bed at Re -> 0 gives
// F close to Carman-Kozeny's 10 phi / eps^3), so the drag alone is eps F:
// beta = 18 mu eps^2 phi F / d^2 and beta/(1 - eps) = 18 (mu/d^2) eps^2 F.
#include <cmath>

#include "solver/drag/single_sphere.hpp"
#include "solver/drag/slip_state.hpp"

namespace cfddem::drag {

struct TennetiGargSubramaniam {
  static constexpr const char* name = "tenneti_garg_subramaniam";
  static Real dimensionless(Real eps, Real re) {
    const Real phi = 1.0 - eps;
    const Real eps3 = eps * eps * eps, phi3 = phi * phi * phi;
    const Real isolated = schiller_naumann_cd_re(re) / 24.0;
    return isolated / eps3 + 5.81 * phi / eps3 + 0.48 * std::cbrt(phi) / (eps3 * eps) +
           phi3 * re * (0.95 + 0.61 * phi3 / (eps * eps));
  }
  Real per_solid(const SlipState& s) const {
    const Real eps = s.void_fraction;
    return 18.0 * viscous_scale(s) * eps * eps * dimensionless(eps, particle_reynolds(s));
  }
};

}  // namespace cfddem::drag
