#pragma once
// The DEM engine: soft-sphere contacts (linear spring-dashpot normal force, a tangential model,
// optional rolling resistance), planar box walls, gravity and the coupling's external forces,
// advanced by leapfrog (kick-drift; the velocity-Verlet trajectory with velocities stored at half
// steps), which is symplectic, second order in positions and bit-for-bit reproducible on any
// number of threads (the summation order below).
//   v^{n+1/2} = v^{n-1/2} + F(x^n, v^{n-1/2}) dt / m   (with the implicit drag of Eq. 13 when enabled)
//   x^{n+1}   = x^n + v^{n+1/2} dt
// Models are chosen once per run() (std::visit) and the step loop is compiled for that choice.
// Never sees the gas grid (solver/README.md section 9).
#include <algorithm>
#include <cstdint>
#include <utility>
#include <variant>
#include <vector>

#include "solver/core/state_archive.hpp"
#include "solver/dem/dem_settings.hpp"
#include "solver/dem/external_forces.hpp"
#include "solver/dem/pair_history.hpp"
#include "solver/dem/particles.hpp"
#include "solver/dem/rolling_models.hpp"
#include "solver/dem/tangential_models.hpp"
#include "solver/dem/thread_plan.hpp"
#include "solver/neighbor/verlet_list.hpp"

namespace cfddem::dem {

class Engine {
 public:
  // Validates settings and particles (core::InputError on bad input, see validate_dem_input).
  Engine(Particles particles, const DemSettings& settings);

  void run(long steps);

  // Checkpoint (engine_state.cpp): everything later steps depend on, in the current particle
  // order. load_state takes a state saved by an engine built from the same scene (sizes checked)
  // and continues bit for bit as the saved engine would have.
  void save_state(core::StateWriter& out) const;
  void load_state(core::StateReader& in);

  const Particles& particles() const noexcept { return particles_; }
  // Positions and velocities may be edited between runs; the list is rebuilt if they moved far.
  Particles& particles() noexcept { return particles_; }
  const DemSettings& settings() const noexcept { return settings_; }
  // Allocates the coupling's arrays (zero) on first use; indices follow particles(), which the engine
  // reorders only inside run() (look particles up by id after a run).
  ExternalForces& external_forces();
  const ExternalForces& external_forces() const noexcept { return external_; }  // empty until enabled

  Real time() const noexcept { return time_; }
  long step_count() const noexcept { return steps_; }
  long list_builds() const noexcept { return list_.builds(); }
  std::size_t listed_pairs() const noexcept { return list_.pair_count(); }
  long near_list_builds() const noexcept { return near_builds_; }
  std::size_t near_pairs() const noexcept { return near_pairs_.size(); }  // at its last build
  // Touching particle pairs and particle-wall contacts at the last force evaluation.
  long pair_contacts() const noexcept { return pair_contacts_; }
  long wall_contacts() const noexcept { return wall_contacts_; }
  // With tangential history: the touching pairs themselves at the last force evaluation, as
  // particle ids (lower first), in list order; empty without history (nothing is recorded).
  std::vector<std::pair<int, int>> touching_pairs() const;
  Real shortest_collision_time() const noexcept { return shortest_collision_time_; }

 private:
  using Tangential = std::variant<NoTangentialForce, ViscousCoulombFriction, CundallStrackFriction>;
  using Rolling = std::variant<NoRollingResistance, ConstantTorqueRolling>;

  template <class T, class R>
  void run_typed(long steps, const T& tangential, const R& rolling);
  template <class T, class R>
  void compute_forces(const T& tangential, const R& rolling);
  // A contact term for a particle an earlier thread also writes (ThreadSpan::ordered_below), kept
  // until those threads are done.
  struct DeferredTerm {
    int particle;
    Vec3 force;
    Vec3 torque;
  };
  // Contact forces of the listed pairs [k_begin, k_end) of span `span` and of its particles with
  // the walls, added to contact_force_/contact_torque_ or logged in deferred_[span]; each returns
  // the number of contacts.
  template <bool kRotation>
  struct ContactArrays;  // contact_kernel.hpp
  template <bool kRotation>
  ContactArrays<kRotation> contact_arrays(int span);
  // kBuildNear: screen every listed pair of [k_begin, k_end) and write those near touching to
  // near_scratch_ from k_begin on; else screen the near list's pairs [k_begin, k_end) only.
  template <bool kBuildNear, class T, class R>
  long pair_forces(int k_begin, int k_end, int span, const T& tangential, const R& rolling);
  template <class T, class R>
  long wall_forces(int lo, int hi, int span, const T& tangential, const R& rolling);
  // Kick-drift of every particle (leapfrog_step.hpp); true if the list must be rebuilt. `record`: store the contact forces
  // and torques in particles_ (only the last step of run() does: nothing reads them in between).
  template <bool kRotation>
  bool integrate(bool record);
  // Kick-drift of particles [lo, hi) under the given contact forces; the largest squared
  // displacements since the list build and since the near list's.
  struct Moved {
    Real since_list2, since_near2;
  };
  template <bool kRotation, bool kCoupled>
  Moved advance(int lo, int hi, const Vec3* __restrict force, const Vec3* __restrict torque);
  void rebuild_list(bool history);

  Particles particles_;
  DemSettings settings_;
  Tangential tangential_;
  Rolling rolling_;
  Real zeta_pp_;
  Real zeta_pw_;
  Real shortest_collision_time_;
  neighbor::VerletList list_;
  PairHistory pair_history_;
  std::vector<Vec3> wall_springs_;  // one per particle and axis, only with tangential history
  std::vector<std::uint8_t> wall_touching_;  // per particle, bit a: touching the wall of axis a
  bool uniform_mass_ = false;       // all particles alike: one pair dashpot for all contacts
  Real uniform_gamma_pp_ = 0.0;
  Real uniform_gamma_pw_ = 0.0;
  Real two_zeta_pw_sqrt_k_ = 0.0;
  ExternalForces external_;
  // The split of the contact work between threads (thread_plan.hpp), planned after each list build.
  ThreadPlan threads_;
  void plan_threads(bool rotation);
  // A particle's contact terms are added in one order whatever the thread count: its pairs in list
  // order (as owner and as partner alike), then its walls, as one thread adds them. Each thread
  // visits its pairs in list order and its walls after them; the terms it owes particles that
  // earlier threads write too (the few just above their cut) go to its log, added in thread order
  // after all threads are done. So 1, 2 or N threads, and any balance of them, give the same bytes.
  std::vector<Vec3> contact_force_;  // per particle
  std::vector<Vec3> contact_torque_;
  std::vector<std::vector<DeferredTerm>> deferred_;  // per span
  std::vector<int> order_;
  std::vector<int> old_of_;
  Real time_ = 0.0;
  long steps_ = 0;
  long pair_contacts_ = 0;
  long wall_contacts_ = 0;
  bool list_valid_ = false;
  // The near list: of the listed pairs, those within near_skin of touching when it was built, as
  // list indices in list order. Valid until some particle moved near_skin/2 since (near_positions_)
  // or the list is rebuilt; until then no other listed pair can touch, so the force loop screens
  // only these (about half the list in a packed bed is out of reach). A step that finds it invalid
  // screens the whole list, as without it, and builds it from the same pass. Touching pairs are
  // visited in list order either way: the same sums, the same bytes.
  std::vector<int> near_pairs_;
  std::vector<int> near_scratch_;  // a build's per-span output, span t from first[span.lo]
  std::vector<int> near_built_;    // its count per span
  std::vector<Vec3> near_positions_;
  bool near_valid_ = false;
  long near_builds_ = 0;
  Real near_skin() const noexcept { return std::min(settings_.near_skin, settings_.skin); }
  void collect_near_list();  // after a build: the spans' outputs joined, positions kept
};

}  // namespace cfddem::dem
