#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>

#include "solver/gas/stencil_system.hpp"
#include "solver/gas/unit_triangular_solves.hpp"
#include "tests/unit/gas/random_stencil.hpp"

using namespace cfddem::gas;

TEST_CASE("the triangular solves from reordered copies of L agree with Eigen's and invert L", "[gas]") {
  // L of real p' stencils (AMD order, fill included), columns of every length from 0 to past 4,
  // so the four partial sums and their remainder loop are all exercised. Oracles: Eigen's own
  // solveInPlace, and the products L y = b, L^T x = y.
  using ColMatrix = UnitTriangularSolves::ColMatrix;
  for (const Index3 dims : {Index3{1, 1, 1}, Index3{1, 1, 7}, Index3{6, 3, 9}, Index3{12, 4, 20}}) {
    INFO("grid " << dims[0] << "x" << dims[1] << "x" << dims[2]);
    StencilSystem s(dims);
    testing::fill(s, true, 13);
    const ColMatrix a = s.matrix();
    const Eigen::SimplicialLDLT<ColMatrix> ldlt(a);
    REQUIRE(ldlt.info() == Eigen::Success);
    const ColMatrix& l = ldlt.matrixL().nestedExpression();
    UnitTriangularSolves solves;
    solves.assign(l);
    const Vector b = s.rhs;
    Vector y = b, y_eigen = b;
    solves.forward(y);
    ldlt.matrixL().solveInPlace(y_eigen);
    CHECK((y - y_eigen).norm() <= 1e-13 * y_eigen.norm());
    ColMatrix identity(l.rows(), l.cols());
    identity.setIdentity();
    const ColMatrix unit = l + identity;
    CHECK((unit * y - b).norm() <= 1e-13 * b.norm());
    Vector x = y, x_eigen = y;
    solves.backward(x);
    ldlt.matrixU().solveInPlace(x_eigen);
    CHECK((x - x_eigen).norm() <= 1e-13 * x_eigen.norm());
    CHECK((ColMatrix(unit.transpose()) * x - y).norm() <= 1e-13 * y.norm());
  }
}

TEST_CASE("the triangular solves refuse a factor that is not strictly lower", "[gas]") {
  UnitTriangularSolves::ColMatrix upper(3, 3);
  upper.insert(0, 2) = 1.0;
  upper.makeCompressed();
  UnitTriangularSolves solves;
  CHECK_THROWS_WITH(solves.assign(upper), Catch::Contains("strictly lower"));
}
