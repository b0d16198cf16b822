#pragma once
// Tangential springs of particle pairs, one per entry of the half Verlet list (same index), so the
// contact loop reads and writes them in list order with no lookup. When the list is rebuilt the
// springs of pairs still listed are carried over to their new slots (matched by particle pair);
// pairs that left the list had opened long before (the list holds every pair within the skin), and
// their springs are dropped. Each pair also keeps one byte, "touching at the last force evaluation",
// so the contact loop reads a byte, not a spring, for the listed pairs that do not touch, and zeroes
// a spring only when its contact closes again: a stale spring of an open contact is never used.
#include <cstdint>
#include <vector>

#include "solver/core/types.hpp"
#include "solver/neighbor/verlet_list.hpp"

namespace cfddem::dem {

class PairHistory {
 public:
  std::vector<core::Vec3>& springs() noexcept { return springs_; }
  const std::vector<core::Vec3>& springs() const noexcept { return springs_; }
  std::vector<std::uint8_t>& touching() noexcept { return touching_; }
  const std::vector<std::uint8_t>& touching() const noexcept { return touching_; }

  // Call before the list is rebuilt: remembers the current pairs and springs.
  void save(const neighbor::VerletList& list);
  // Call after the rebuild. old_of[k] is the old index of particle k when particles were reordered
  // in between (empty: same order).
  void carry_over(const neighbor::VerletList& list, const std::vector<int>& old_of);

 private:
  std::vector<core::Vec3> springs_;
  std::vector<std::uint8_t> touching_;
  std::vector<core::Vec3> old_springs_;
  std::vector<std::uint8_t> old_touching_;
  std::vector<int> old_first_;
  std::vector<int> old_partners_;
};

}  // namespace cfddem::dem
