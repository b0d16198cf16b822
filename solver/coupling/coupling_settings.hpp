#pragma once
// How the two phases talk (seed Fig. 1, Eq. 3a-13; solver/README.md sections 3-6): time steps, the
// drag law and its time treatment, the void-fraction method and clamp, the interpolation to
// particles. Defaults are the seed's reference runs.
#include "solver/core/named_choices.hpp"
#include "solver/drag/drag_law.hpp"
#include "solver/interpolation/point_interpolation.hpp"
#include "solver/void_fraction/method.hpp"
#include "solver/void_fraction/void_fraction_field.hpp"

namespace cfddem::coupling {

using core::Real;

enum class DragCoupling {
  semi_implicit,  // seed Eq. 13: beta from the previous step, drag implicit in v^{n+1} and in u
  explicit_drag,  // drag frozen at the start of each fluid step on both sides
};

// The scene's names for them (core/named_choices.hpp).
inline constexpr core::ChoiceTable<DragCoupling, 2> kDragCouplings{
    {{"semi_implicit", DragCoupling::semi_implicit}, {"explicit", DragCoupling::explicit_drag}}};

struct CouplingSettings {
  Real fluid_time_step = 1e-4;  // s
  int dem_substeps = 20;        // DEM steps per fluid step; dem time step = fluid / substeps
  DragCoupling drag_coupling = DragCoupling::semi_implicit;
  drag::DragLaw drag_law = drag::Gidaspow{};
  void_fraction::Method void_fraction = void_fraction::ExactOverlap{};
  void_fraction::EpsClamp clamp{};
  interpolation::Scheme interpolation = interpolation::CellGradient{};
  bool pressure_gradient_force = true;  // -V grad p on particles (model A)
};

// Throws core::InputError naming "coupling.<field>" when the fluid step is not positive or
// not `dem_substeps` DEM steps of `dem_time_step` (relative 1e-9).
void validate(const CouplingSettings& settings, Real dem_time_step);

}  // namespace cfddem::coupling
