// The executor contract of the step recipe (core/step.h) as concepts, so that an executor missing
// a member fails at the recipe with one error naming the requirement. A backend's executor
// satisfies Executor; the CPU's also LaneExecutor (SIMD lanes, core/cpu/), the GPU's
// GroupExecutor (warp lane groups, core/cuda/). Each executor's own source static_asserts its
// concept, so a broken executor fails where it is defined.
//
//   exec.parallel_for(label, n, fn)            fn(int i) for i in [0, n), GS_HD
//   exec.sort_by_cell(label, n, cells, cell_of, id, cell, cell_start, order, move)
//       takes the cell of slot i from cell_of(i) (GS_HD; kept in cell[i]), orders the particles
//       by (cell, id) and calls move(k, order[k]) (GS_HD) for every sorted slot k: cell_start
//       (cells + 1 entries) is the exclusive prefix sum of the cell counts with cell_start[cells]
//       = n, and order[k] is the current slot of the particle that goes to slot k. One call, so
//       that a GPU can compute cells while counting them and move particles as it ranks them.
//   T exec.parallel_reduce(label, n, identity, map, combine)
//       combine over i in [0, n) of map(i) (GS_HD T(int)), combine GS_HD T(T, T) associative;
//       the result on the host. CPU: the same bits for any thread count (chunks of 1024 indices
//       combined in index order, then the chunk partials in chunk order); GPU: a block tree and a
//       second pass (equal within rounding).
// Optional, for loops whose values stay where the passes run (the GPU's memory), with a fallback
// for executors without them (the free functions at the end of this file):
//   exec.reduce_into(label, n, identity, map, combine, finish)
//       finish(total) (GS_HD) with the total of parallel_reduce, run where the passes run; a GPU
//       captures it in a graph. Fallback: finish(parallel_reduce(...)) on the host.
//   exec.iterate(label, body, flag)   body() until flag->done (the executor's memory)
//   T exec.read(const T* value)       *value on the host
//   exec.run_fused(label, n, body)    body(e) with e an executor of its own choosing (for a loop
//       of passes over n items: a GPU may run the whole loop as one kernel, core/cuda/
//       persistent_executor.h). Fallback: body(exec).
// The loop functions below (parallel_for_groups, reduce_into, iterate, read_value) also take a
// PassExecutor (parallel_for alone): a device executor whose passes are phases of one kernel.
// The executor times each call by its label. Lambdas capture views and params by value
// (`[=] GS_HD`), never host objects, so the CUDA backend runs the same bodies as device lambdas.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>

#include "core/gs_hd.h"
#include "core/neighbor_groups.h"

namespace gs {

// Functors of the shapes the recipe passes, to state the contract with.
namespace probe {
struct Index {
  GS_HD void operator()(int) const {}
};
struct CellOf {
  GS_HD int operator()(int) const { return 0; }
};
struct Move {
  GS_HD void operator()(int, int) const {}
};
struct Map {
  GS_HD double operator()(int) const { return 0; }
};
struct Combine {
  GS_HD double operator()(double a, double b) const { return a + b; }
};
struct Group {
  template <LaneGroup G>
  GS_HD void operator()(int, G) const {}
};
struct Select {
  GS_HD bool operator()(int) const { return false; }
};
struct Finish {
  GS_HD void operator()(double) const {}
};
struct Body {
  GS_HD void operator()() const {}
};
}  // namespace probe

// What the solver loops need (core/conjugate_gradient.h): passes, nothing else.
template <typename E>
concept PassExecutor = requires(E& e) {
  e.parallel_for("label", 1, probe::Index{});
};

template <typename E>
concept Executor = PassExecutor<E> &&
    requires(E& e, const std::int32_t* id, int* cell, int* cell_start, int* order) {
  e.sort_by_cell("label", 1, 1, probe::CellOf{}, id, cell, cell_start, order, probe::Move{});
  { e.parallel_reduce("label", 1, 0.0, probe::Map{}, probe::Combine{}) } -> std::same_as<double>;
};

// SIMD lanes (the CPU, core/cpu/openmp_executor.h): Lanes<Real> holds `value` and `mask` vector
// types of `width` lanes and bits / store8 / load_records; blocks of `width` consecutive particles
// run one per lane (core/cpu/neighbor_lanes.h).
//   exec.parallel_for_blocks(label, n, width, block)  block(i0), host only
//   exec.lane_scratch<Real>(count)  the same 64-byte aligned buffer for the same count, host only
template <typename E, typename Real>
concept LaneExecutor = Executor<E> &&
    requires(E& e, typename E::template Lanes<Real>::mask m, int* out, const std::uint8_t* offset,
             const Real* records, const int* j, typename E::template Lanes<Real>::value* values) {
  typename E::template Lanes<Real>::value;
  { E::template Lanes<Real>::width } -> std::convertible_to<int>;
  { E::template Lanes<Real>::bits(m) } -> std::convertible_to<int>;
  E::template Lanes<Real>::store8(out, 0, offset);
  E::template Lanes<Real>::load_records(records, j, values);
  e.parallel_for_blocks("label", 1, 1, probe::Index{});
  { e.template lane_scratch<Real>(std::size_t{1}) } -> std::same_as<Real*>;
};

// Lane groups (the GPU's warp lane groups, core/cuda/): `Group`, a LaneGroup
// (core/neighbor_groups.h), and
//   exec.parallel_for_groups(label, n, fn)  fn(int i, Group g) for i in [0, n), GS_HD
template <typename E>
concept GroupExecutor = PassExecutor<E> && LaneGroup<typename E::Group> && requires(E& e) {
  e.parallel_for_groups("label", 1, probe::Group{});
};

// Block groups and a pair sort (the GPU's, core/cuda/), for work on items too large for a warp (a
// rigid piece): `BlockGroup`, a LaneGroup of a whole thread block, and
//   exec.parallel_for_selected(label, n, select, fn)  fn(int i, BlockGroup g) for every i in
//       [0, n) with select(i) (both GS_HD), one group per selected i
//   exec.sort_pairs(label, n, bits, keys, keys_sorted, values, values_sorted)  the pairs
//       (keys[i] >= 0, values[i]) ordered by the keys' low `bits` bits, stable
// An executor with a Group alone (a host one in tests) keeps the loops of one thread per item.
template <typename E>
concept BlockExecutor = Executor<E> && LaneGroup<typename E::BlockGroup> &&
    requires(E& e, const int* in, int* out) {
  e.parallel_for_selected("label", 1, probe::Select{}, probe::Group{});
  e.sort_pairs("label", 1, 1, in, out, in, out);
};

// Whether an executor says it offers lanes or groups; one that says so must satisfy the concept
// (the passes static_assert it, so a half-made one fails there, not by falling back silently).
template <typename Real, typename Exec>
inline constexpr bool kHasLanes = requires {
  typename Exec::template Lanes<Real>;
};
template <typename Exec>
inline constexpr bool kHasGroups = requires {
  typename Exec::Group;
};
template <typename Exec>
inline constexpr bool kHasBlocks = requires {
  typename Exec::BlockGroup;
};

// The group type parallel_for_groups hands its body: the executor's Group, or OneLane.
template <typename Exec>
struct GroupTypeOf {
  using type = OneLane;
};
template <typename Exec>
requires kHasGroups<Exec>
struct GroupTypeOf<Exec> {
  using type = typename Exec::Group;
};
template <typename Exec>
using GroupOf = typename GroupTypeOf<Exec>::type;

// fn(i, group) for i in [0, n), group a GroupOf<Exec>: the executor's groups, or one lane per
// particle.
GS_HD_TEMPLATE
template <PassExecutor Exec, typename Fn>
GS_HD void parallel_for_groups(Exec& exec, const char* label, int n, const Fn& fn) {
  if constexpr (kHasGroups<Exec>) {
    static_assert(GroupExecutor<Exec>, "an executor with a Group must offer parallel_for_groups");
    exec.parallel_for_groups(label, n, fn);
  } else {
    exec.parallel_for(label, n, [=](int i) { fn(i, OneLane{}); });
  }
}

// The group type parallel_for_selected hands its body: the executor's BlockGroup, or OneLane.
template <typename Exec>
struct BlockGroupTypeOf {
  using type = OneLane;
};
template <typename Exec>
requires kHasBlocks<Exec>
struct BlockGroupTypeOf<Exec> {
  using type = typename Exec::BlockGroup;
};
template <typename Exec>
using BlockGroupOf = typename BlockGroupTypeOf<Exec>::type;

// fn(i, group) for every i in [0, n) with select(i), group a BlockGroupOf<Exec>: one block group
// per selected i, or one lane per i.
template <Executor Exec, typename Select, typename Fn>
void parallel_for_selected(Exec& exec, const char* label, int n, const Select& select,
                           const Fn& fn) {
  if constexpr (kHasBlocks<Exec>) {
    static_assert(BlockExecutor<Exec>,
                  "an executor with a BlockGroup must offer parallel_for_selected and sort_pairs");
    exec.parallel_for_selected(label, n, select, fn);
  } else {
    exec.parallel_for(label, n, [=](int i) {
      if (select(i)) fn(i, OneLane{});
    });
  }
}

// The state of a loop run by iterate(): done non-zero stops it, count is its own count of
// iterations (a hint for the next loop of the same label: a GPU sizes its chunks by it).
struct LoopFlag {
  int done = 0;
  int count = 0;
};

template <typename Exec>
inline constexpr bool kKeepsValues = requires(Exec& e, const LoopFlag* flag) {
  e.reduce_into("label", 1, 0.0, probe::Map{}, probe::Combine{}, probe::Finish{});
  e.iterate("label", probe::Body{}, flag);
  { e.read(flag) } -> std::same_as<LoopFlag>;
};

// finish(total) with total = exec.parallel_reduce(label, n, identity, map, combine), on the
// executor where it keeps values there (the same bits either way on the host).
GS_HD_TEMPLATE
template <PassExecutor Exec, typename T, typename Map, typename Combine, typename Finish>
GS_HD void reduce_into(Exec& exec, const char* label, int n, T identity, const Map& map,
                       const Combine& combine, const Finish& finish) {
  if constexpr (kKeepsValues<Exec>)
    exec.reduce_into(label, n, identity, map, combine, finish);
  else
    finish(exec.parallel_reduce(label, n, identity, map, combine));
}

// body() until flag->done is non-zero. Every pass of body must do nothing once done is set: an
// executor may run a few bodies past it (a GPU runs chunks of them between reads of the flag).
GS_HD_TEMPLATE
template <PassExecutor Exec, typename Body>
GS_HD void iterate(Exec& exec, const char* label, const Body& body, const LoopFlag* flag) {
  if constexpr (kKeepsValues<Exec>) {
    exec.iterate(label, body, flag);
  } else {
    while (flag->done == 0) body();
  }
}

// *value on the host, from the executor's memory.
GS_HD_TEMPLATE
template <PassExecutor Exec, typename T>
GS_HD T read_value(Exec& exec, const T* value) {
  if constexpr (kKeepsValues<Exec>)
    return exec.read(value);
  else
    return *value;
}

// body(e) (body a functor with a template operator()(E&)) for a loop of passes over n items: on
// the executor of exec's choosing where it offers run_fused, else on exec itself.
template <Executor Exec, typename Body>
void run_fused(Exec& exec, const char* label, int n, const Body& body) {
  if constexpr (requires { exec.run_fused(label, n, body); })
    exec.run_fused(label, n, body);
  else
    body(exec);
}

}  // namespace gs
