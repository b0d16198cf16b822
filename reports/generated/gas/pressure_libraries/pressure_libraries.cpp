// Eigen's simplicial LDLT (what solver/gas/bisected_ldlt.hpp factorises each half with) against
// CHOLMOD (SuiteSparse, through Eigen's CholmodSupport): analysis, factorisation and solve of the
// 7-point p' matrix of a grid, and the triangular solves alone with one given ordering (AMD), the
// work the reused factorisation does as CG preconditioner. Prints JSON. Build and run: README.md.
#include <Eigen/CholmodSupport>
#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "../p_prime_test_matrix.hpp"

using Sp = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

template <class Solver>
std::string measure(const char* name, const Sp& a, const Eigen::VectorXd& b) {
  Solver s;
  const double analyse = median_ms([&] { s.analyzePattern(a); }, 3);
  const double factorise = median_ms([&] { s.factorize(a); });
  Eigen::VectorXd x;
  const double solve = median_ms([&] { x = s.solve(b); });
  char line[256];
  std::snprintf(line, sizeof line,
                "{\"solver\": \"%s\", \"analyse_ms\": %.3f, \"factorise_ms\": %.3f, \"solve_ms\": %.3f, \"residual\": %.2e}",
                name, analyse, factorise, solve, (a * x - b).norm() / b.norm());
  return line;
}

int main() {
  const int grids[][3] = {{36, 1, 201}, {26, 2, 140}, {64, 1, 354}, {90, 1, 503}, {52, 4, 280}, {180, 1, 1006}};
  std::printf("[\n");
  for (std::size_t g = 0; g < std::size(grids); ++g) {
    const auto& c = grids[g];
    const Sp a = p_prime_test_matrix<Sp>(c[0], c[1], c[2]);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(a.rows());
    std::vector<std::string> rows{
        measure<Eigen::SimplicialLDLT<Sp, Eigen::Lower, Eigen::AMDOrdering<int>>>("eigen_simplicial_ldlt", a, b),
        measure<Eigen::CholmodSimplicialLDLT<Sp, Eigen::Lower>>("cholmod_simplicial_ldlt", a, b),
        measure<Eigen::CholmodSupernodalLLT<Sp, Eigen::Lower>>("cholmod_supernodal_llt", a, b),
        measure<Eigen::CholmodDecomposition<Sp, Eigen::Lower>>("cholmod_auto", a, b)};
    // The triangular solves alone on the AMD-permuted matrix, as BisectedLdlt's halves do them.
    Eigen::AMDOrdering<int> amd;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p;
    const Sp full = a.selfadjointView<Eigen::Lower>();
    amd(full, p);
    Sp permuted;
    permuted = a.twistedBy(p.inverse());
    Eigen::SimplicialLDLT<Sp, Eigen::Lower, Eigen::NaturalOrdering<int>> eigen;
    eigen.compute(permuted);
    Eigen::CholmodSimplicialLDLT<Sp, Eigen::Lower> cholmod;
    cholmod.compute(permuted);
    Eigen::VectorXd x;
    const double eigen_solve = median_ms([&] { x = eigen.solve(b); }, 31);
    const double cholmod_solve = median_ms([&] { x = cholmod.solve(b); }, 31);
    std::printf("  {\"cells\": [%d, %d, %d], \"rows\": %ld, \"factor_nonzeros_amd\": %ld,\n   \"solvers\": [\n    %s,\n    %s,\n    %s,\n    %s],\n"
                "   \"given_amd_ordering_solve_ms\": {\"eigen\": %.3f, \"cholmod\": %.3f}}%s\n",
                c[0], c[1], c[2], static_cast<long>(a.rows()), static_cast<long>(eigen.matrixL().nestedExpression().nonZeros()),
                rows[0].c_str(), rows[1].c_str(), rows[2].c_str(), rows[3].c_str(), eigen_solve, cholmod_solve,
                g + 1 < std::size(grids) ? "," : "");
  }
  std::printf("]\n");
}
