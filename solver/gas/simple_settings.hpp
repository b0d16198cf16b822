#pragma once
// Settings of the SIMPLE loop (Patankar 1980) run once per fluid step.
#include "solver/core/named_choices.hpp"
#include "solver/core/types.hpp"

namespace cfddem::gas {

using core::Real;

enum class PressureSolverKind {
  conjugate_gradient_ic,        // CG + incomplete Cholesky, warm start from the last correction
  conjugate_gradient_diagonal,  // CG + Jacobi
  simplicial_ldlt,              // sparse LDLT, symbolic analysis done once, refactorised per iteration
};

// The scene's names for them (core/named_choices.hpp).
inline constexpr core::ChoiceTable<PressureSolverKind, 3> kPressureSolvers{
    {{"simplicial_ldlt", PressureSolverKind::simplicial_ldlt},
     {"conjugate_gradient_ic", PressureSolverKind::conjugate_gradient_ic},
     {"conjugate_gradient_diagonal", PressureSolverKind::conjugate_gradient_diagonal}}};

// How a velocity correction follows from the pressure correction, u' = d grad p'. SIMPLE
// (Patankar 1980) drops the neighbours' corrections: d = eps A / (a_P / alpha_u), which
// overstates the pressure correction, so it is under-relaxed (alpha_p about 1 - alpha_u).
// SIMPLEC (Van Doormaal & Raithby 1984, Numer. Heat Transfer 7:147) keeps them consistently:
// d = eps A / (a_P / alpha_u - sum a_nb), and takes the whole pressure correction.
enum class PressureVelocityCoupling { simple, simplec };

inline constexpr core::ChoiceTable<PressureVelocityCoupling, 2> kPressureVelocityCouplings{
    {{"simple", PressureVelocityCoupling::simple}, {"simplec", PressureVelocityCoupling::simplec}}};

// The pressure relaxation each variant takes unless told otherwise: SIMPLE's 0.3 (about 1 - alpha_u,
// Patankar 1980), SIMPLEC's whole correction.
constexpr Real default_pressure_relaxation(PressureVelocityCoupling algorithm) {
  return algorithm == PressureVelocityCoupling::simplec ? 1.0 : 0.3;
}

struct SimpleSettings {
  // Normalised residual ending a fluid step (residual_norm.hpp); the loosest tolerance of the
  // reference bed's study whose statistics stay inside the tightest one's uncertainty
  // (reports/generated/coupled/tolerance_study/).
  Real residual_tolerance = 1e-3;
  int max_iterations = 50;         // per fluid step
  // SIMPLEC: the bubbling bed's statistics equal SIMPLE's within their uncertainty at a third of
  // the iterations (reports/generated/gas/simplec/).
  PressureVelocityCoupling algorithm = PressureVelocityCoupling::simplec;
  int max_steady_iterations = 5000;
  Real velocity_relaxation = 0.7;
  Real pressure_relaxation = default_pressure_relaxation(algorithm);  // of the algorithm above
  Real momentum_solver_tolerance = 1e-2;  // inner BiCGSTAB: residual reduction per SIMPLE iteration
  PressureSolverKind pressure_solver = PressureSolverKind::simplicial_ldlt;
  // With simplicial_ldlt: keep the factorisation of an earlier p' matrix across iterations and
  // steps and use it to precondition CG, refreshing it once CG needs more than a few iterations
  // (the matrix drifted; PressureSolver::solve). Off: refactorise on every SIMPLE iteration. On
  // by default: faster per step from a few thousand cells up, equal below (cfddem-bench gas).
  bool reuse_pressure_factorisation = true;
  Real pressure_solver_tolerance = 1e-10;  // relative to the mass imbalance being removed
  // The p' solves of the SIMPLE iterations that do not end the step: the correction only has to
  // point the next iteration the right way, since that iteration measures the imbalance afresh;
  // the last iteration (the one whose residuals before its correction meet residual_tolerance, or
  // the max_iterations-th) always solves to pressure_solver_tolerance, so the step still ends
  // with the imbalance removed. OpenFOAM's relTol of p against pFinal (OpenFOAM user guide,
  // fvSolution). Equal to pressure_solver_tolerance: every solve is a final one. 1e-2: the
  // reference bed's mean p(5 mm), SD and frequency of p(45 mm) and bed height over 1-3 s from one
  // bubbling state lie within 0.5 of their combined 95 % half-widths of every solve at 1e-10, the
  // gas at 0.78-0.80 of its cost (reports/generated/coupled/intermediate_pressure/).
  Real intermediate_pressure_tolerance = 1e-2;
  // Stability guard of a fluid step: the implicit Euler step is stable at any Courant number,
  // but SIMPLE needs many more iterations (and may stall) once gas crosses several cells per
  // step, so dt must keep max |u| dt / dx below this limit.
  Real courant_limit = 5.0;
  // A velocity above this many m/s is taken as a blow-up.
  Real velocity_limit = 1e4;
};

// Throws core::InputError naming "gas.simple.<field>" for a value outside its range.
void validate(const SimpleSettings& settings);

}  // namespace cfddem::gas
