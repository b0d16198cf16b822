#include "solver/gas/bisected_ldlt.hpp"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <exception>
#include <stdexcept>

namespace cfddem::gas {

namespace {
constexpr int kSeparator = 2;  // owner of a separator cell; halves are 0 and 1

int longest_axis(const Index3& cells) {
  int axis = 2;
  for (int a = 1; a >= 0; --a)
    if (cells[a] > cells[axis]) axis = a;
  return axis;
}

// AMD (Amestoy, Davis & Duff 1996, as Eigen implements it) of the cells in `rest`, which have
// their row numbers in `local`; returns them in elimination order.
std::vector<int> amd_order(const RowMatrix& a, const std::vector<int>& rest, const std::vector<int>& local,
                           const std::vector<int>& owner, int half) {
  const auto m = static_cast<int>(rest.size());
  if (m == 0) return {};
  std::vector<Eigen::Triplet<Real, int>> pattern;
  for (int c = 0; c < m; ++c)
    for (RowMatrix::InnerIterator it(a, rest[static_cast<std::size_t>(c)]); it; ++it) {
      const auto g = static_cast<std::size_t>(it.col());
      if (owner[g] == half && local[g] < m) pattern.emplace_back(local[g], c, 1.0);
    }
  Eigen::SparseMatrix<Real, Eigen::ColMajor, int> s(m, m);
  s.setFromTriplets(pattern.begin(), pattern.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  Eigen::AMDOrdering<int> amd;
  amd(s, order);  // order.indices()[new] = old, as SimplicialLDLT's m_Pinv
  std::vector<int> sorted(rest.size());
  for (int q = 0; q < m; ++q) sorted[static_cast<std::size_t>(q)] = rest[static_cast<std::size_t>(order.indices()[q])];
  return sorted;
}
}  // namespace

BisectedLdlt::BisectedLdlt(const Index3& cells) : cells_(cells) {}

std::array<std::size_t, 3> BisectedLdlt::part_sizes() const noexcept {
  return {halves_[0].cells.size(), halves_[1].cells.size(), separator_.size()};
}

void BisectedLdlt::build(const RowMatrix& a) {
  const int axis = longest_axis(cells_);
  const int length = cells_[axis];
  const int cut = length >= 3 ? length / 2 : -1;  // the separator plane; none on a short axis
  const auto n = static_cast<std::size_t>(a.rows());
  const std::size_t stride_yz = static_cast<std::size_t>(cells_[0]) * static_cast<std::size_t>(cells_[1]);
  const auto coordinate = [&](std::size_t c) {
    const std::size_t q[3] = {c % static_cast<std::size_t>(cells_[0]), (c / static_cast<std::size_t>(cells_[0])) %
                                                                           static_cast<std::size_t>(cells_[1]),
                              c / stride_yz};
    return static_cast<int>(q[axis]);
  };
  std::vector<int> owner(n), local(n, 0);
  std::array<std::vector<int>, 2> rest, plane;
  separator_.clear();
  for (std::size_t c = 0; c < n; ++c) {
    const int x = coordinate(c);
    const int cell = static_cast<int>(c);
    if (x == cut) {
      owner[c] = kSeparator;
      local[c] = static_cast<int>(separator_.size());
      separator_.push_back(cell);
      continue;
    }
    const int b = cut >= 0 && x > cut ? 1 : 0;
    owner[c] = b;
    const bool next_to_cut = cut >= 0 && (x == cut - 1 || x == cut + 1);
    (next_to_cut ? plane : rest)[static_cast<std::size_t>(b)].push_back(cell);
  }
  for (int b = 0; b < 2; ++b) {
    Half& h = halves_[static_cast<std::size_t>(b)];
    const auto& r = rest[static_cast<std::size_t>(b)];
    for (std::size_t q = 0; q < r.size(); ++q) local[static_cast<std::size_t>(r[q])] = static_cast<int>(q);
    for (const int c : plane[static_cast<std::size_t>(b)]) local[static_cast<std::size_t>(c)] = static_cast<int>(n);
    h.cells = amd_order(a, r, local, owner, b);
    h.cells.insert(h.cells.end(), plane[static_cast<std::size_t>(b)].begin(), plane[static_cast<std::size_t>(b)].end());
    for (std::size_t q = 0; q < h.cells.size(); ++q) local[static_cast<std::size_t>(h.cells[q])] = static_cast<int>(q);
  }
  const auto ns = static_cast<int>(separator_.size());
  separator_entries_.clear();
  for (int b = 0; b < 2; ++b) {
    Half& h = halves_[static_cast<std::size_t>(b)];
    const auto m = static_cast<int>(h.cells.size());
    // The lower triangle's pattern, each value holding its source position until factorize()
    // copies the real values in (exact: positions are far below 2^53).
    std::vector<Eigen::Triplet<Real, int>> lower;
    for (int c = 0; c < m; ++c) {
      const int g = h.cells[static_cast<std::size_t>(c)];
      for (auto p = a.outerIndexPtr()[g]; p < a.outerIndexPtr()[g + 1]; ++p) {
        const auto g2 = static_cast<std::size_t>(a.innerIndexPtr()[p]);
        if (owner[g2] == b && local[g2] >= c) lower.emplace_back(local[g2], c, static_cast<Real>(p));
      }
    }
    h.lower.resize(m, m);
    h.lower.setFromTriplets(lower.begin(), lower.end());
    h.lower.makeCompressed();
    h.lower_source.resize(static_cast<std::size_t>(h.lower.nonZeros()));
    for (std::size_t p = 0; p < h.lower_source.size(); ++p) h.lower_source[p] = static_cast<int>(h.lower.valuePtr()[p]);
    if (m > 0) h.ldlt.analyzePattern(h.lower);
    h.coupling_entries.clear();
  }
  for (int s = 0; s < ns; ++s) {
    const int g = separator_[static_cast<std::size_t>(s)];
    for (auto p = a.outerIndexPtr()[g]; p < a.outerIndexPtr()[g + 1]; ++p) {
      const auto g2 = static_cast<std::size_t>(a.innerIndexPtr()[p]);
      if (owner[g2] == kSeparator) {
        separator_entries_.push_back({s, local[g2], static_cast<int>(p)});
        continue;
      }
      Half& h = halves_[static_cast<std::size_t>(owner[g2])];
      const int in_plane = local[g2] - (static_cast<int>(h.cells.size()) - ns);
      if (in_plane < 0) throw std::logic_error("BisectedLdlt: the matrix couples the separator beyond its planes");
      h.coupling_entries.push_back({s, in_plane, static_cast<int>(p)});
    }
  }
  outer_.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1);
  inner_.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
}

void BisectedLdlt::factorize_half(Half& h, const RowMatrix& a, std::size_t plane) const {
  const auto m = static_cast<Eigen::Index>(h.cells.size());
  if (m == 0) return;
  Real* values = h.lower.valuePtr();
  for (std::size_t p = 0; p < h.lower_source.size(); ++p) values[p] = a.valuePtr()[h.lower_source[p]];
  h.ldlt.factorize(h.lower);
  if (h.ldlt.info() != Eigen::Success || !(h.ldlt.vectorD().minCoeff() > 0))
    throw std::runtime_error("LDLT of p': the matrix is not positive definite");
  h.triangles.assign(h.ldlt.matrixL().nestedExpression());
  const auto ns = static_cast<Eigen::Index>(plane);
  if (ns == 0) return;
  const Eigen::Index t0 = m - ns;
  const ColMatrix& l = h.ldlt.matrixL().nestedExpression();
  Eigen::MatrixXd l_plane = Eigen::MatrixXd::Identity(ns, ns);
  for (Eigen::Index c = t0; c < m; ++c)
    for (ColMatrix::InnerIterator it(l, c); it; ++it)
      if (it.row() > c) l_plane(it.row() - t0, c - t0) = it.value();
  Eigen::MatrixXd coupling = Eigen::MatrixXd::Zero(ns, ns);  // A(plane, separator)
  for (const Entry& e : h.coupling_entries) coupling(e.col, e.row) = a.valuePtr()[e.source];
  h.reduced = l_plane.triangularView<Eigen::UnitLower>().solve(coupling);
  h.plane_pivots = h.ldlt.vectorD().tail(ns);
}

void BisectedLdlt::factorize(const RowMatrix& a, int threads) {
  if (a.rows() != static_cast<Eigen::Index>(cell_count()) || a.cols() != a.rows())
    throw std::invalid_argument("BisectedLdlt: the matrix must have one row and column per cell");
  threads_ = std::clamp(threads, 1, 2);
  const bool same_pattern =
      outer_.size() == static_cast<std::size_t>(a.outerSize()) + 1 && inner_.size() == static_cast<std::size_t>(a.nonZeros()) &&
      std::equal(outer_.begin(), outer_.end(), a.outerIndexPtr()) && std::equal(inner_.begin(), inner_.end(), a.innerIndexPtr());
  if (!same_pattern) build(a);
  const std::size_t ns = separator_.size();
  std::array<std::exception_ptr, 2> failure;
#pragma omp parallel for num_threads(threads_) schedule(static, 1) if (threads_ > 1)
  for (int b = 0; b < 2; ++b) {
    try {
      factorize_half(halves_[static_cast<std::size_t>(b)], a, ns);
    } catch (...) {
      failure[static_cast<std::size_t>(b)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& f : failure)
    if (f) std::rethrow_exception(f);
  count_work();  // a pass over L's column starts: nothing beside the factorisation
  if (ns == 0) return;
  const auto size = static_cast<Eigen::Index>(ns);
  Eigen::MatrixXd schur = Eigen::MatrixXd::Zero(size, size);
  for (const Entry& e : separator_entries_) schur(e.row, e.col) = a.valuePtr()[e.source];
  for (const Half& h : halves_)
    schur.noalias() -= h.reduced.transpose() * h.plane_pivots.cwiseInverse().asDiagonal() * h.reduced;
  schur_.compute(schur);
  if (schur_.info() != Eigen::Success) throw std::runtime_error("LDLT of p': the matrix is not positive definite");
}

void BisectedLdlt::count_work() {
  const auto ns = static_cast<double>(separator_.size());
  double factor = 0, nonzeros = 0;
  for (const Half& h : halves_) {
    if (h.cells.empty()) continue;
    const ColMatrix& l = h.ldlt.matrixL().nestedExpression();  // strictly lower: D is apart
    for (Eigen::Index j = 0; j < l.outerSize(); ++j) {
      const auto c = static_cast<double>(l.outerIndexPtr()[j + 1] - l.outerIndexPtr()[j]);
      factor += c * c / 2;
    }
    nonzeros += static_cast<double>(l.nonZeros());
  }
  // Separator, per half: the plane's unit triangular solve with ns right-hand sides (ns^3 / 2)
  // and the Schur update M^T D^-1 M (ns^3); then the dense Cholesky (ns^3 / 6). A solve: M^T w
  // and M x_s per half (2 ns^2), the Cholesky's two triangles (ns^2).
  factorisation_work_ = factor + 3 * ns * ns * ns + ns * ns * ns / 6;
  solve_work_ = 2 * nonzeros + 5 * ns * ns;
}

void BisectedLdlt::forward(std::size_t b, const Vector& rhs) const {
  const Half& h = halves_[b];
  h.work.resize(static_cast<Eigen::Index>(h.cells.size()));
  if (h.cells.empty()) return;
  for (std::size_t q = 0; q < h.cells.size(); ++q) h.work[static_cast<Eigen::Index>(q)] = rhs[h.cells[q]];
  h.triangles.forward(h.work);
  h.work.array() /= h.ldlt.vectorD().array();
}

void BisectedLdlt::solve_separator(const Vector& rhs, Vector& x) const {
  const auto ns = static_cast<Eigen::Index>(separator_.size());
  if (ns == 0) return;
  Vector r(ns);
  for (Eigen::Index s = 0; s < ns; ++s) r[s] = rhs[separator_[static_cast<std::size_t>(s)]];
  for (const Half& h : halves_) r.noalias() -= h.reduced.transpose() * h.work.tail(ns);
  const Vector xs = schur_.solve(r);
  for (const Half& h : halves_) h.work.tail(ns) -= (h.reduced * xs).cwiseQuotient(h.plane_pivots);
  for (Eigen::Index s = 0; s < ns; ++s) x[separator_[static_cast<std::size_t>(s)]] = xs[s];
}

void BisectedLdlt::backward(std::size_t b, Vector& x) const {
  const Half& h = halves_[b];
  if (h.cells.empty()) return;
  h.triangles.backward(h.work);
  for (std::size_t q = 0; q < h.cells.size(); ++q) x[h.cells[q]] = h.work[static_cast<Eigen::Index>(q)];
}

Vector BisectedLdlt::solve(const Vector& b) const {
  Vector x(b.size());
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
#pragma omp for schedule(static, 1)
    for (int h = 0; h < 2; ++h) forward(static_cast<std::size_t>(h), b);
#pragma omp single
    solve_separator(b, x);
#pragma omp for schedule(static, 1)
    for (int h = 0; h < 2; ++h) backward(static_cast<std::size_t>(h), x);
  }
  return x;
}

}  // namespace cfddem::gas
