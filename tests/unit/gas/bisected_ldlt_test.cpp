#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>
#include <random>

#include "solver/gas/bisected_ldlt.hpp"
#include "solver/gas/stencil_system.hpp"
#include "tests/unit/gas/random_stencil.hpp"

using namespace cfddem::gas;

namespace {
// Symmetric and strictly diagonally dominant, so positive definite; Eigen's LDLT of the whole
// matrix (AMD order) and the residual are the oracles.
void fill_spd(StencilSystem& s, unsigned seed) { testing::fill(s, true, seed); }
}  // namespace

TEST_CASE("the bisected LDLT solves 7-point systems exactly, cut across the longest axis", "[gas]") {
  struct Case {
    Index3 dims;
    std::array<std::size_t, 3> parts;  // half 0, half 1, separator
  };
  // The separator is the middle plane of the longest axis (z on ties): 26x2x140 is the reference
  // bed's grid; an axis of 3 leaves one plane per half; below 3 cells nothing is cut.
  for (const Case c : {Case{{26, 2, 140}, {3640, 3588, 52}}, Case{{6, 3, 9}, {72, 72, 18}}, Case{{11, 4, 5}, {100, 100, 20}},
                       Case{{3, 7, 2}, {18, 18, 6}}, Case{{1, 1, 3}, {1, 1, 1}}, Case{{2, 2, 2}, {8, 0, 0}},
                       Case{{1, 1, 1}, {1, 0, 0}}}) {
    INFO("grid " << c.dims[0] << "x" << c.dims[1] << "x" << c.dims[2]);
    StencilSystem s(c.dims);
    BisectedLdlt ldlt(c.dims);
    for (const unsigned seed : {3u, 4u}) {  // a second matrix on the same pattern refactorises
      fill_spd(s, seed);
      const Eigen::SparseMatrix<double> a = s.matrix();
      const Vector exact = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(a).solve(s.rhs);
      ldlt.factorize(s.matrix(), 1);
      const Vector x = ldlt.solve(s.rhs);
      CHECK(ldlt.part_sizes() == c.parts);
      CHECK((x - exact).norm() <= 1e-12 * exact.norm());
      CHECK((a * x - s.rhs).norm() <= 1e-13 * s.rhs.norm());
    }
  }
}

TEST_CASE("the bisected LDLT gives bitwise the same factors and solutions on one thread and two", "[gas]") {
  const Index3 dims{13, 3, 40};
  StencilSystem s(dims);
  fill_spd(s, 8);
  BisectedLdlt one(dims), two(dims);
  one.factorize(s.matrix(), 1);
  two.factorize(s.matrix(), 2);
  const Vector x1 = one.solve(s.rhs), x2 = two.solve(s.rhs);
  for (Eigen::Index n = 0; n < x1.size(); ++n) REQUIRE(x1[n] == x2[n]);
}

TEST_CASE("the bisected LDLT refuses a matrix that is not positive definite", "[gas]") {
  const Index3 dims{4, 2, 9};
  StencilSystem s(dims);
  fill_spd(s, 5);
  s.diagonal[3] = -1;  // in half 0
  BisectedLdlt ldlt(dims);
  CHECK_THROWS_WITH(ldlt.factorize(s.matrix(), 2), Catch::Contains("not positive definite"));
  // Indefinite only through the separator's Schur complement: each half alone stays definite.
  fill_spd(s, 5);
  for (std::size_t n = 32; n < 40; ++n) s.diagonal[n] = 1e-3;  // the separator plane k = 4
  CHECK_THROWS_WITH(ldlt.factorize(s.matrix(), 1), Catch::Contains("not positive definite"));
}

TEST_CASE("the bisected LDLT counts its work from the factors' pattern", "[gas]") {
  // A 1x1x5 column: the cut is cell 2; each half is a chain of two cells whose L has one entry
  // below the diagonal (no fill), so the sparse factorisation is 2 x 1^2 / 2, the sparse solve
  // 2 x 2 x 1; the one-cell separator adds 3 + 1/6 and 5 (bisected_ldlt.hpp's counts).
  {
    const Index3 dims{1, 1, 5};
    StencilSystem s(dims);
    fill_spd(s, 2);
    BisectedLdlt ldlt(dims);
    ldlt.factorize(s.matrix(), 1);
    CHECK(ldlt.factor_nonzeros() == 2);
    CHECK(ldlt.factorisation_work() == Approx(1 + 3 + 1.0 / 6).epsilon(1e-15));
    CHECK(ldlt.solve_work() == Approx(4 + 5).epsilon(1e-15));
  }
  // The same cells four deep fill as in 3-D: a factorisation weighs more solves than one cell deep
  // (the measured ratio of factorisation to solve time: 47 against 23 on 41x4x225 and 90x1x503,
  // reports/generated/gas/pressure_multigrid/). The counts depend on the pattern only.
  double ratio[2] = {0, 0};
  const Index3 grids[2] = {{48, 1, 60}, {12, 4, 60}};
  for (int g = 0; g < 2; ++g) {
    StencilSystem s(grids[g]);
    BisectedLdlt ldlt(grids[g]);
    fill_spd(s, 6);
    ldlt.factorize(s.matrix(), 2);
    const double work = ldlt.factorisation_work(), solve = ldlt.solve_work();
    const auto ns = static_cast<double>(ldlt.part_sizes()[2]);
    CHECK(solve == Approx(2 * static_cast<double>(ldlt.factor_nonzeros()) + 5 * ns * ns).epsilon(1e-15));
    fill_spd(s, 7);
    ldlt.factorize(s.matrix(), 1);
    CHECK(ldlt.factorisation_work() == work);
    CHECK(ldlt.solve_work() == solve);
    ratio[g] = work / solve;
  }
  INFO("factorisation / solve work, 1 deep " << ratio[0] << ", 4 deep " << ratio[1]);
  CHECK(ratio[1] > 1.5 * ratio[0]);
}
