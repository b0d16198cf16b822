// The p' solve with multigrid from hypre (Debian libhypre-dev 2.26) against Eigen's simplicial LDLT:
// CG preconditioned by one V-cycle of PFMG (hypre's semicoarsening geometric multigrid for structured
// grids, Struct interface) and of BoomerAMG (algebraic, IJ interface), to the relative residual the
// solver asks of p' (1e-10, solver/gas/simple_settings.hpp), each set up afresh for every solve as a
// SIMPLE iteration's new matrix needs; against LDLT factorise + solve and the solve alone with
// factors kept. The matrix is ../p_prime_test_matrix.hpp (7-point, face coefficients in [0.5, 2],
// Dirichlet at the top). Prints JSON. Build and run: README.md.
#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <HYPRE_struct_ls.h>
#include <mpi.h>

#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "../p_prime_test_matrix.hpp"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using Sp = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
using Col = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct Grid {
  int nx, ny, nz;
  int id(int i, int j, int k) const { return i + nx * (j + ny * k); }
  int cells() const { return nx * ny * nz; }
};

double relative_residual(const Sp& a, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  return (a * x - b).norm() / b.norm();
}

constexpr double kTolerance = 1e-10;
constexpr int kRepeats = 9;

// CG + one PFMG V-cycle per iteration (hypre's ex3/ex4 settings: Galerkin coarse grids, weighted
// Jacobi, one sweep before and after), set up for every solve.
std::string pfmg_pcg(const Grid& g, const Sp& a, const Eigen::VectorXd& b) {
  HYPRE_StructGrid grid;
  HYPRE_StructGridCreate(MPI_COMM_WORLD, 3, &grid);
  int lo[3] = {0, 0, 0}, hi[3] = {g.nx - 1, g.ny - 1, g.nz - 1};
  HYPRE_StructGridSetExtents(grid, lo, hi);
  HYPRE_StructGridAssemble(grid);
  const int offsets[7][3] = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  HYPRE_StructStencil stencil;
  HYPRE_StructStencilCreate(3, 7, &stencil);
  for (int e = 0; e < 7; ++e) HYPRE_StructStencilSetElement(stencil, e, const_cast<int*>(offsets[e]));
  // Stencil values cell by cell (x fastest, as hypre's box loops and our cell index run).
  std::vector<double> values(7 * static_cast<std::size_t>(g.cells()), 0.0);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const int c = g.id(i, j, k);
        for (int e = 0; e < 7; ++e) {
          const int ii = i + offsets[e][0], jj = j + offsets[e][1], kk = k + offsets[e][2];
          if (ii < 0 || jj < 0 || kk < 0 || ii >= g.nx || jj >= g.ny || kk >= g.nz) continue;
          values[7 * static_cast<std::size_t>(c) + e] = a.coeff(c, g.id(ii, jj, kk));
        }
      }
  int entries[7] = {0, 1, 2, 3, 4, 5, 6};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(g.cells());
  Eigen::VectorXd rhs = b;
  int iterations = 0;
  auto solve = [&] {
    HYPRE_StructMatrix m;
    HYPRE_StructMatrixCreate(MPI_COMM_WORLD, grid, stencil, &m);
    HYPRE_StructMatrixInitialize(m);
    HYPRE_StructMatrixSetBoxValues(m, lo, hi, 7, entries, values.data());
    HYPRE_StructMatrixAssemble(m);
    HYPRE_StructVector vb, vx;
    HYPRE_StructVectorCreate(MPI_COMM_WORLD, grid, &vb);
    HYPRE_StructVectorCreate(MPI_COMM_WORLD, grid, &vx);
    HYPRE_StructVectorInitialize(vb);
    HYPRE_StructVectorInitialize(vx);
    HYPRE_StructVectorSetBoxValues(vb, lo, hi, rhs.data());
    x.setZero();
    HYPRE_StructVectorSetBoxValues(vx, lo, hi, x.data());
    HYPRE_StructVectorAssemble(vb);
    HYPRE_StructVectorAssemble(vx);
    HYPRE_StructSolver pcg, mg;
    HYPRE_StructPCGCreate(MPI_COMM_WORLD, &pcg);
    HYPRE_StructPCGSetTol(pcg, kTolerance);
    HYPRE_StructPCGSetMaxIter(pcg, 200);
    HYPRE_StructPCGSetTwoNorm(pcg, 1);
    HYPRE_StructPFMGCreate(MPI_COMM_WORLD, &mg);
    HYPRE_StructPFMGSetMaxIter(mg, 1);
    HYPRE_StructPFMGSetTol(mg, 0.0);
    HYPRE_StructPFMGSetZeroGuess(mg);
    HYPRE_StructPFMGSetRAPType(mg, 0);
    HYPRE_StructPFMGSetRelaxType(mg, 1);
    HYPRE_StructPFMGSetNumPreRelax(mg, 1);
    HYPRE_StructPFMGSetNumPostRelax(mg, 1);
    HYPRE_StructPCGSetPrecond(pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, mg);
    HYPRE_StructPCGSetup(pcg, m, vb, vx);
    HYPRE_StructPCGSolve(pcg, m, vb, vx);
    HYPRE_StructPCGGetNumIterations(pcg, &iterations);
    HYPRE_StructVectorGetBoxValues(vx, lo, hi, x.data());
    HYPRE_StructPFMGDestroy(mg);
    HYPRE_StructPCGDestroy(pcg);
    HYPRE_StructVectorDestroy(vx);
    HYPRE_StructVectorDestroy(vb);
    HYPRE_StructMatrixDestroy(m);
  };
  const double ms = median_ms(solve, kRepeats);
  HYPRE_StructStencilDestroy(stencil);
  HYPRE_StructGridDestroy(grid);
  char line[256];
  std::snprintf(line, sizeof line, "{\"solver\": \"pfmg_pcg\", \"setup_and_solve_ms\": %.3f, \"iterations\": %d, \"residual\": %.2e}", ms,
                iterations, relative_residual(a, x, b));
  return line;
}

// CG + one BoomerAMG V-cycle per iteration (HMIS coarsening, symmetric hybrid Gauss-Seidel, strong
// threshold 0.5 as hypre advises for 3-D), set up for every solve.
std::string boomeramg_pcg(const Sp& a, const Eigen::VectorXd& b) {
  const int n = static_cast<int>(a.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  int iterations = 0;
  std::vector<int> rows(n), ncols(n);
  for (int r = 0; r < n; ++r) {
    rows[r] = r;
    ncols[r] = a.outerIndexPtr()[r + 1] - a.outerIndexPtr()[r];
  }
  auto solve = [&] {
    HYPRE_IJMatrix ij;
    HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, n - 1, 0, n - 1, &ij);
    HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
    HYPRE_IJMatrixInitialize(ij);
    HYPRE_IJMatrixSetValues(ij, n, ncols.data(), rows.data(), a.innerIndexPtr(), a.valuePtr());
    HYPRE_IJMatrixAssemble(ij);
    HYPRE_ParCSRMatrix m;
    HYPRE_IJMatrixGetObject(ij, reinterpret_cast<void**>(&m));
    HYPRE_IJVector ib, ix;
    HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, n - 1, &ib);
    HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, n - 1, &ix);
    HYPRE_IJVectorSetObjectType(ib, HYPRE_PARCSR);
    HYPRE_IJVectorSetObjectType(ix, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(ib);
    HYPRE_IJVectorInitialize(ix);
    x.setZero();
    HYPRE_IJVectorSetValues(ib, n, rows.data(), b.data());
    HYPRE_IJVectorSetValues(ix, n, rows.data(), x.data());
    HYPRE_IJVectorAssemble(ib);
    HYPRE_IJVectorAssemble(ix);
    HYPRE_ParVector pb, px;
    HYPRE_IJVectorGetObject(ib, reinterpret_cast<void**>(&pb));
    HYPRE_IJVectorGetObject(ix, reinterpret_cast<void**>(&px));
    HYPRE_Solver pcg, amg;
    HYPRE_ParCSRPCGCreate(MPI_COMM_WORLD, &pcg);
    HYPRE_PCGSetTol(pcg, kTolerance);
    HYPRE_PCGSetMaxIter(pcg, 200);
    HYPRE_PCGSetTwoNorm(pcg, 1);
    HYPRE_BoomerAMGCreate(&amg);
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    HYPRE_BoomerAMGSetCoarsenType(amg, 10);
    HYPRE_BoomerAMGSetRelaxType(amg, 6);
    HYPRE_BoomerAMGSetStrongThreshold(amg, 0.5);
    HYPRE_BoomerAMGSetNumSweeps(amg, 1);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
    HYPRE_ParCSRPCGSetup(pcg, m, pb, px);
    HYPRE_ParCSRPCGSolve(pcg, m, pb, px);
    HYPRE_PCGGetNumIterations(pcg, &iterations);
    HYPRE_IJVectorGetValues(ix, n, rows.data(), x.data());
    HYPRE_BoomerAMGDestroy(amg);
    HYPRE_ParCSRPCGDestroy(pcg);
    HYPRE_IJVectorDestroy(ix);
    HYPRE_IJVectorDestroy(ib);
    HYPRE_IJMatrixDestroy(ij);
  };
  const double ms = median_ms(solve, kRepeats);
  char line[256];
  std::snprintf(line, sizeof line, "{\"solver\": \"boomeramg_pcg\", \"setup_and_solve_ms\": %.3f, \"iterations\": %d, \"residual\": %.2e}",
                ms, iterations, relative_residual(a, x, b));
  return line;
}

std::string eigen_ldlt(const Sp& a, const Eigen::VectorXd& b) {
  const Col c = a;
  Eigen::SimplicialLDLT<Col, Eigen::Lower, Eigen::AMDOrdering<int>> s;
  s.analyzePattern(c);
  Eigen::VectorXd x;
  const double factorise_and_solve = median_ms([&] { s.factorize(c); x = s.solve(b); }, kRepeats);
  const double solve = median_ms([&] { x = s.solve(b); }, 3 * kRepeats);
  char line[256];
  std::snprintf(line, sizeof line,
                "{\"solver\": \"eigen_simplicial_ldlt_amd\", \"factorise_and_solve_ms\": %.3f, \"solve_ms\": %.3f, \"residual\": %.2e}",
                factorise_and_solve, solve, relative_residual(a, x, b));
  return line;
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  HYPRE_Init();
  const Grid grids[] = {{26, 2, 140}, {36, 1, 201}, {90, 1, 503}, {33, 3, 183}, {41, 4, 225}, {52, 4, 280}, {180, 1, 1006}};
  std::printf("[\n");
  for (std::size_t i = 0; i < std::size(grids); ++i) {
    const Grid& g = grids[i];
    const Sp a = p_prime_test_matrix<Sp>(g.nx, g.ny, g.nz);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(a.rows());
    std::printf("  {\"cells\": [%d, %d, %d], \"rows\": %d, \"solvers\": [\n    %s,\n    %s,\n    %s]}%s\n", g.nx, g.ny, g.nz,
                g.cells(), eigen_ldlt(a, b).c_str(), pfmg_pcg(g, a, b).c_str(), boomeramg_pcg(a, b).c_str(),
                i + 1 < std::size(grids) ? "," : "");
    std::fflush(stdout);
  }
  std::printf("]\n");
  HYPRE_Finalize();
  MPI_Finalize();
}
