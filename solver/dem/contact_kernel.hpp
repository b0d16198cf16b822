#pragma once
// The contact loops of Engine, compiled once per (tangential model, rolling model) pair: which pairs
// and walls touch, in what order their terms are summed, and by which thread. The physics of one
// contact is ContactLaw's (contact_law.hpp). Included by dem_engine.cpp only.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "solver/dem/contact_law.hpp"
#include "solver/dem/dem_engine.hpp"

namespace cfddem::dem {

// What both contact loops read and write for one span: the particle arrays, the contact sums, and
// where a term goes. Its pointers are copied into restrict-qualified locals by the loops (GCC honours
// restrict on locals, not on members), so the struct costs nothing in the loop.
template <bool kRotation>
struct Engine::ContactArrays {
  Vec3* force;
  Vec3* torque;  // null without rotation
  const Vec3 *x, *v, *w;  // w null without rotation
  const Real *r, *m;
  int ordered_below;
  std::vector<DeferredTerm>* deferred;

  // Particles below ordered_below get terms from earlier threads first (dem_engine.hpp); rare, so the
  // branch predicts.
  void add(Vec3* __restrict f_sum, Vec3* __restrict t_sum, int i, const Vec3& f, const Vec3& t) const {
    if (i >= ordered_below) {
      f_sum[i] += f;
      if constexpr (kRotation) t_sum[i] += t;
    } else {
      deferred->push_back({i, f, t});
    }
  }
};

template <bool kRotation>
Engine::ContactArrays<kRotation> Engine::contact_arrays(int span) {
  return {contact_force_.data(),
          kRotation ? contact_torque_.data() : nullptr,
          particles_.position.data(),
          particles_.velocity.data(),
          kRotation ? particles_.angular_velocity.data() : nullptr,
          particles_.radius.data(),
          particles_.mass.data(),
          threads_.spans()[static_cast<std::size_t>(span)].ordered_below,
          &deferred_[static_cast<std::size_t>(span)]};
}

template <bool kBuildNear, class T, class R>
long Engine::pair_forces(int k_begin, int k_end, int span, const T& tangential, const R& rolling) {
  constexpr bool kRotation = T::active || R::active;
  // Raw, restrict-qualified views: the force writes cannot alias the inputs.
  const auto a = contact_arrays<kRotation>(span);
  Vec3* __restrict force = a.force;
  Vec3* __restrict torque = a.torque;
  const Vec3 *__restrict x = a.x, *__restrict v = a.v, *__restrict w = a.w;
  const Real *__restrict r = a.r, *__restrict m = a.m;
  const int* __restrict owner = threads_.pair_owner().data();
  const int* __restrict partners = list_.partners().data();
  Vec3* __restrict springs = pair_history_.springs().data();
  std::uint8_t* __restrict was_touching = pair_history_.touching().data();
  const ContactLaw<T, R> law{tangential, rolling, settings_.normal_stiffness, settings_.time_step};
  const Real k_n = settings_.normal_stiffness;
  const Real mu = settings_.friction;
  const Vec3 no_spin = Vec3::Zero();
  const Real two_zeta_pp = 2.0 * zeta_pp_;
  const bool uniform = uniform_mass_;
  const Real gamma_uniform = uniform_gamma_pp_;
  const int* __restrict near = near_pairs_.data();
  int* __restrict near_out = kBuildNear ? near_scratch_.data() + k_begin : nullptr;
  const Real near_skin = this->near_skin();
  int near_count = 0;
  long pairs = 0;

  // Three passes over a chunk of pairs (every listed pair while the near list is built, else the near
  // list's), each one long loop whatever particles the pairs belong to (a loop per particle ends after
  // a few pairs, at a different count each time, and every such exit mispredicts): find the touching
  // pairs without a data-dependent branch, take all their distances and inverse distances at once
  // (independent square roots and divisions overlap), then resolve the contacts.
  constexpr int kChunk = 256;
  int touching[kChunk];
  Real distance[kChunk], inverse_distance[kChunk];  // distance holds the squared distance until the second pass
  for (int chunk = k_begin; chunk < k_end; chunk += kChunk) {
    const int chunk_end = std::min(k_end, chunk + kChunk);
    int count = 0;
    for (int c = chunk; c < chunk_end; ++c) {
      const int k = kBuildNear ? c : near[c];
      const int i = owner[k], j = partners[k];
      const Real reach = r[i] + r[j];
      const Real distance2 = (x[j] - x[i]).squaredNorm();
      const bool is_touching = distance2 < reach * reach;
      touching[count] = k;
      distance[count] = distance2;
      count += is_touching ? 1 : 0;
      if constexpr (kBuildNear) {
        const Real near_reach = reach + near_skin;
        near_out[near_count] = k;
        near_count += distance2 < near_reach * near_reach ? 1 : 0;
      }
      if constexpr (T::history) {
        if (is_touching & !was_touching[k]) springs[k].setZero();  // a new contact: history starts afresh
        was_touching[k] = is_touching;
      }
    }
    pairs += count;
    for (int c = 0; c < count; ++c) {
      distance[c] = std::sqrt(distance[c]);
      inverse_distance[c] = 1.0 / distance[c];
    }
    for (int c = 0; c < count; ++c) {
      const int k = touching[c];
      const int i = owner[k], j = partners[k];
      const Real dist = distance[c];
      const Vec3 n = (x[j] - x[i]) * inverse_distance[c];
      const Real gamma = uniform ? gamma_uniform : two_zeta_pp * std::sqrt(k_n * m[i] * m[j] / (m[i] + m[j]));
      Vec3* spring = nullptr;
      if constexpr (T::history) spring = springs + k;
      const auto terms = law.pair(n, r[i] + r[j] - dist, gamma, mu, r[i], r[j], v[i] - v[j], kRotation ? w[i] : no_spin,
                                  kRotation ? w[j] : no_spin, spring);
      a.add(force, torque, i, terms.force, terms.torque_i);
      a.add(force, torque, j, -terms.force, terms.torque_j);
    }
  }
  if constexpr (kBuildNear) near_built_[static_cast<std::size_t>(span)] = near_count;
  return pairs;
}

template <class T, class R>
long Engine::wall_forces(int lo, int hi, int span, const T& tangential, const R& rolling) {
  constexpr bool kRotation = T::active || R::active;
  const auto a = contact_arrays<kRotation>(span);
  Vec3* __restrict force = a.force;
  Vec3* __restrict torque = a.torque;
  const Vec3 *__restrict x = a.x, *__restrict v = a.v, *__restrict w = a.w;
  const Real *__restrict r = a.r, *__restrict m = a.m;
  Vec3* __restrict wall_springs = T::history ? wall_springs_.data() : nullptr;
  std::uint8_t* __restrict wall_touching = T::history ? wall_touching_.data() : nullptr;
  const ContactLaw<T, R> law{tangential, rolling, settings_.normal_stiffness, settings_.time_step};
  const Vec3 no_spin = Vec3::Zero();
  const BoxWalls& box = settings_.walls;
  const bool uniform = uniform_mass_;
  const Real gamma_uniform = uniform_gamma_pw_, two_zeta_sqrt_k = two_zeta_pw_sqrt_k_;
  long walls = 0;
  // On each axis only the nearer face can touch (the box is wider than a diameter), so a particle
  // keeps one wall spring per axis, wall_springs[3 i + axis], and bit `axis` of wall_touching[i].
  // As for pairs, a screening loop without data-dependent branches lists the touching (particle,
  // axis) contacts of a chunk, and a second loop resolves them: most particles touch no wall, and
  // those that touch one (about a third in the reference bed, on the near and far faces) come in no
  // pattern a branch predictor could learn.
  static const Vec3 unit[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  static const Vec3 tangential_part[3] = {Vec3(0.0, 1.0, 1.0), Vec3(1.0, 0.0, 1.0), Vec3(1.0, 1.0, 0.0)};
  constexpr int kChunk = 256;
  int contact[3 * kChunk];  // 2 (3 i + axis) + 1 on the upper face
  Real gap[3 * kChunk];
  for (int chunk = lo; chunk < hi; chunk += kChunk) {
    const int chunk_end = std::min(hi, chunk + kChunk);
    int count = 0;
    for (int i = chunk; i < chunk_end; ++i) {
      unsigned touched = 0;
      for (int axis = 0; axis < 3; ++axis) {
        const Real gap_lo = x[i][axis] - box.lo[axis], gap_hi = box.hi[axis] - x[i][axis];
        const bool upper = gap_hi < gap_lo;
        const Real g = upper ? gap_hi : gap_lo;
        const bool is_touching = g < r[i];
        contact[count] = 2 * (3 * i + axis) + (upper ? 1 : 0);
        gap[count] = g;
        count += is_touching ? 1 : 0;
        touched |= (is_touching ? 1u : 0u) << axis;
      }
      if constexpr (T::history) {
        for (unsigned fresh = touched & ~unsigned{wall_touching[i]}; fresh != 0; fresh &= fresh - 1)
          wall_springs[3 * static_cast<std::size_t>(i) + static_cast<unsigned>(__builtin_ctz(fresh))].setZero();  // a new contact: history starts afresh
        wall_touching[i] = static_cast<std::uint8_t>(touched);
      }
    }
    walls += count;
    for (int c = 0; c < count; ++c) {
      const int code = contact[c];
      const int i = code / 6, axis = (code / 2) % 3;
      const bool upper = (code & 1) != 0;
      const Real gamma_wall = uniform ? gamma_uniform : two_zeta_sqrt_k * std::sqrt(m[i]);
      // n and the tangential mask are read from tables, not built by a store into one component
      // (a store at a variable index, then a vector load of the same vector, stalls store-to-load
      // forwarding).
      const Real sign = upper ? 1.0 : -1.0;
      const Vec3 n = sign * unit[axis];
      Vec3* spring = nullptr;
      if constexpr (T::history) spring = wall_springs + code / 2;
      const auto terms = law.wall(n, tangential_part[axis], r[i] - gap[c], v[i][axis] * sign, gamma_wall, box.friction[2 * axis + (upper ? 1 : 0)],
                                  r[i], v[i], kRotation ? w[i] : no_spin, spring);
      a.add(force, torque, i, terms.force, terms.torque);
    }
  }
  return walls;
}

template <class T, class R>
void Engine::compute_forces(const T& tangential, const R& rolling) {
  constexpr bool kRotation = T::active || R::active;
  long pairs = 0, walls = 0;
  // Half list: a pair is visited once, by the thread owning its particle i, which adds the force to
  // both particles, or logs it for a particle an earlier thread writes too (dem_engine.hpp): no
  // atomics, no races, one summation order for any split.
  const auto& spans = threads_.spans();
  const int threads = static_cast<int>(spans.size());
  const bool build_near = !near_valid_;
  if (build_near) {
    near_scratch_.resize(list_.pair_count());
    near_built_.assign(static_cast<std::size_t>(threads), 0);
  }
#pragma omp parallel num_threads(threads) reduction(+ : pairs, walls)
  {
    const int first_span = omp_get_thread_num(), stride = omp_get_num_threads();  // one span per thread
    for (int t = first_span; t < threads; t += stride) {
      const ThreadSpan span = spans[t];
      std::fill(contact_force_.begin() + span.lo, contact_force_.begin() + span.hi, Vec3::Zero());
      if constexpr (kRotation) std::fill(contact_torque_.begin() + span.lo, contact_torque_.begin() + span.hi, Vec3::Zero());
      deferred_[t].clear();
    }
#pragma omp barrier
    for (int t = first_span; t < threads; t += stride) {
      const double start = omp_get_wtime();
      const ThreadSpan span = spans[t];
      const auto& first = list_.first();
      if (build_near) {
        pairs += pair_forces<true>(first[span.lo], first[span.hi], t, tangential, rolling);
      } else {  // the near list is in list order: the span's pairs are one run of it
        const auto lo = std::lower_bound(near_pairs_.begin(), near_pairs_.end(), first[span.lo]);
        const auto hi = std::lower_bound(lo, near_pairs_.end(), first[span.hi]);
        pairs += pair_forces<false>(static_cast<int>(lo - near_pairs_.begin()), static_cast<int>(hi - near_pairs_.begin()),
                                    t, tangential, rolling);
      }
      walls += wall_forces(span.lo, span.hi, t, tangential, rolling);
      threads_.record(t, omp_get_wtime() - start);
    }
#pragma omp barrier
#pragma omp single
    {
      for (int t = 1; t < threads; ++t)
        for (const DeferredTerm& term : deferred_[t]) {
          contact_force_[term.particle] += term.force;
          if constexpr (kRotation) contact_torque_[term.particle] += term.torque;
        }
      if (build_near) collect_near_list();
    }
  }
  pair_contacts_ = pairs;
  wall_contacts_ = walls;
}

}  // namespace cfddem::dem
