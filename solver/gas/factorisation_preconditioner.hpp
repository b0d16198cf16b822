#pragma once
// Eigen's preconditioner interface around a sparse LDLT factorisation owned elsewhere, so CG can
// be preconditioned by the exact factors of an earlier, nearby matrix: z = (L D L^T)^-1 r.
#include "solver/gas/bisected_ldlt.hpp"
#include "solver/gas/stencil_system.hpp"

namespace cfddem::gas {

class FactorisationPreconditioner {
 public:
  using Factorisation = BisectedLdlt;
  FactorisationPreconditioner() = default;
  template <class M>
  explicit FactorisationPreconditioner(const M&) {}
  void attach(const Factorisation* f) { factorisation_ = f; }
  template <class M>
  FactorisationPreconditioner& analyzePattern(const M&) {
    return *this;
  }
  template <class M>
  FactorisationPreconditioner& factorize(const M&) {
    return *this;
  }
  template <class M>
  FactorisationPreconditioner& compute(const M&) {
    return *this;
  }
  template <class R>
  Vector solve(const R& r) const {
    return factorisation_->solve(r);
  }
  Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  const Factorisation* factorisation_ = nullptr;
};

}  // namespace cfddem::gas
