#pragma once
// Convection schemes for the momentum equations, applied by deferred correction
// (Khosla & Rubin 1974): the matrix holds first-order upwind, the difference to the
// higher-order face value is a source from the previous iterate, so the matrix stays an
// M-matrix while the converged solution carries the high-order scheme. The seed's Table 3
// compares QUICK (Leonard 1979) with a MUSCL-type TVD scheme; van Leer's limiter (1974) is
// the TVD one here. One scheme per scene, dispatched once per assembly (std::visit).
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::gas {

using core::Real;

// Face values from the upwind node U, the downwind node D and the far-upwind node UU on a
// uniform grid.
struct FirstOrderUpwind {
  static constexpr bool active = false;  // no deferred correction at all
  static constexpr const char* name = "upwind";
  static Real face_value(Real upwind, Real, Real) { return upwind; }
};

struct Quick {
  static constexpr bool active = true;
  static constexpr const char* name = "quick";
  static Real face_value(Real upwind, Real downwind, Real far_upwind) {
#ifdef FP_FAST_FMA
    // Contracted explicitly, so a vectorised loop rounds as a scalar one does.
    return std::fma(Real(-0.125), far_upwind, std::fma(Real(0.75), upwind, Real(0.375) * downwind));
#else
    return Real(0.75) * upwind + Real(0.375) * downwind - Real(0.125) * far_upwind;
#endif
  }
};

struct VanLeerTvd {
  static constexpr bool active = true;
  static constexpr const char* name = "van_leer";
  static Real face_value(Real upwind, Real downwind, Real far_upwind) {
    const Real jump = downwind - upwind;
    if (jump == 0) return upwind;
    const Real r = (upwind - far_upwind) / jump;
    // A jump of a few ulps can overflow r; the limiter's limits are 2 (r -> +inf) and 0 (r -> -inf),
    // where (r + |r|) / (1 + |r|) would give inf / inf.
    if (std::isinf(r)) return r > 0 ? downwind : upwind;
    const Real limiter = (r + std::abs(r)) / (1 + std::abs(r));
    return upwind + Real(0.5) * limiter * jump;
  }
};

using ConvectionScheme = std::variant<FirstOrderUpwind, Quick, VanLeerTvd>;

// The schemes' names ("upwind", "quick", "van_leer"), from the variant; the scheme of a name, or
// core::InputError naming "gas.convection".
std::vector<std::string> convection_scheme_names();
ConvectionScheme convection_scheme_named(const char* name);

}  // namespace cfddem::gas
