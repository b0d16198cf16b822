#include "solver/dem/pair_history.hpp"

#include <algorithm>

namespace cfddem::dem {

void PairHistory::save(const neighbor::VerletList& list) {
  old_first_.assign(list.first().begin(), list.first().end());
  old_partners_.assign(list.partners().begin(), list.partners().end());
  old_springs_.swap(springs_);
  old_springs_.resize(old_partners_.size(), core::Vec3::Zero());
  old_touching_.swap(touching_);
  old_touching_.resize(old_partners_.size(), 0);
}

void PairHistory::carry_over(const neighbor::VerletList& list, const std::vector<int>& old_of) {
  const auto& first = list.first();
  const auto& partners = list.partners();
  springs_.assign(partners.size(), core::Vec3::Zero());
  touching_.assign(partners.size(), 0);
  if (old_partners_.empty()) return;
  const int n = static_cast<int>(first.size()) - 1;
  const int old_n = static_cast<int>(old_first_.size()) - 1;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    for (int k = first[i]; k < first[i + 1]; ++k) {
      int a = old_of.empty() ? i : old_of[i];
      int b = old_of.empty() ? partners[k] : old_of[partners[k]];
      // The spring is i's displacement relative to j (i < j): it changes sign if the order flipped.
      const bool flipped = a > b;
      if (flipped) std::swap(a, b);
      if (a >= old_n) continue;
      const auto begin = old_partners_.begin() + old_first_[a];
      const auto end = old_partners_.begin() + old_first_[a + 1];
      const auto hit = std::find(begin, end, b);
      if (hit == end) continue;
      const auto slot = static_cast<std::size_t>(hit - old_partners_.begin());
      const core::Vec3& old = old_springs_[slot];
      springs_[k] = flipped ? core::Vec3(-old) : old;
      touching_[k] = old_touching_[slot];
    }
  }
}

}  // namespace cfddem::dem
