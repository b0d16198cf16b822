#pragma once
// The drag laws a scene can choose, as one variant: the coupling dispatches once per step
// (std::visit) and runs its particle loop on the concrete law. Each law is a pure
// function per_solid(state) = beta / (1 - eps) [kg/(m3 s)], so that the drag on a particle
// of volume V is f = V per_solid (u - v) (solver/README.md section 3) and
// beta = (1 - eps) per_solid. It stays finite at eps = 1 and at zero slip.
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "solver/core/named_choices.hpp"
#include "solver/drag/beetstra.hpp"
#include "solver/drag/di_felice.hpp"
#include "solver/drag/ergun.hpp"
#include "solver/drag/gidaspow.hpp"
#include "solver/drag/koch_hill.hpp"
#include "solver/drag/syamlal_obrien.hpp"
#include "solver/drag/tang.hpp"
#include "solver/drag/tenneti_garg_subramaniam.hpp"
#include "solver/drag/wen_yu.hpp"

namespace cfddem::drag {

using DragLaw =
    std::variant<Gidaspow, WenYu, Ergun, DiFelice, Beetstra, SyamlalOBrien, KochHill, TennetiGargSubramaniam, Tang>;

// The laws' names, the law of a name and the name of a law, all from the variant (core/named_choices.hpp).
std::vector<std::string> drag_law_names();
// Throws core::InputError(field, name, "must be one of ...") for an unknown name.
DragLaw drag_law_from_name(std::string_view name, std::string_view field);
std::string_view name_of(const DragLaw& law);

// beta itself, for the gas-side source and for reporting.
template <class Law>
Real beta(const Law& law, const SlipState& s) {
  return (1.0 - s.void_fraction) * law.per_solid(s);
}

}  // namespace cfddem::drag
