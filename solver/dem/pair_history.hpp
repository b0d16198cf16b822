#pragma once
// Tangential springs of particle pairs, one per entry of the half Verlet list (same index), so the
// contact loop reads and writes them in list order with no lookup. When the list is rebuilt the
// springs of pairs still listed are carried over to their new slots (matched by particle pair);
// pairs that left the list had opened long before (the list holds every pair within the skin), and
// their springs are dropped. An open contact's spring is zeroed by the contact loop itself.
#include <vector>

#include "solver/core/types.hpp"
#include "solver/neighbor/verlet_list.hpp"

namespace cfddem::dem {

class PairHistory {
 public:
  std::vector<core::Vec3>& springs() noexcept { return springs_; }
  const std::vector<core::Vec3>& springs() const noexcept { return springs_; }

  // Call before the list is rebuilt: remembers the current pairs and springs.
  void save(const neighbor::VerletList& list);
  // Call after the rebuild. old_of[k] is the old index of particle k when particles were reordered
  // in between (empty: same order).
  void carry_over(const neighbor::VerletList& list, const std::vector<int>& old_of);

 private:
  std::vector<core::Vec3> springs_;
  std::vector<core::Vec3> old_springs_;
  std::vector<int> old_first_;
  std::vector<int> old_partners_;
};

}  // namespace cfddem::dem
