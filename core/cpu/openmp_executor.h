// The CPU executor of the step recipe (core/step.h): OpenMP loops with a static schedule and a
// serial counting sort, each call timed by its label. It offers SIMD lanes (core/step.h, top): the
// neighbour passes then run on blocks of Lanes<Real>::width consecutive particles, one per lane.
#pragma once

#include <emmintrin.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace gs::cpu {

class OpenMpExecutor {
 public:
  // Below this many items a loop runs on the calling thread: forking costs more than it saves.
  static constexpr int kParallelMin = 512;

  explicit OpenMpExecutor(int threads) : threads_(threads) {}

  // One 16-byte SSE2 vector (the x86-64 baseline): 4 floats or 2 doubles, and a lane mask of the
  // same width (GCC vector extensions; their operations round per lane like scalar code).
  template <typename Real>
  struct Lanes {
    using Int = std::conditional_t<sizeof(Real) == 4, std::int32_t, std::int64_t>;
    typedef Real value __attribute__((vector_size(16)));
    typedef Int mask __attribute__((vector_size(16)));
    static constexpr int width = 16 / sizeof(Real);
    // Bit l set where lane l of the mask is (movmskps / movmskpd).
    static int bits(mask m) {
      if constexpr (sizeof(Real) == 4)
        return _mm_movemask_ps(_mm_castsi128_ps(reinterpret_cast<__m128i>(m)));
      else
        return _mm_movemask_pd(_mm_castsi128_pd(reinterpret_cast<__m128i>(m)));
    }
    // out[q] = base + offset[q] for q < 8, widened from bytes in registers.
    static void store8(int* out, int base, const std::uint8_t* offset) {
      const __m128i zero = _mm_setzero_si128(), b = _mm_set1_epi32(base);
      const __m128i w =
          _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(offset)), zero);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out),
                       _mm_add_epi32(_mm_unpacklo_epi16(w, zero), b));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 4),
                       _mm_add_epi32(_mm_unpackhi_epi16(w, zero), b));
    }
  };

  template <typename Fn>
  void parallel_for(const char* label, int n, const Fn& fn) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static) num_threads(threads_) if (n >= kParallelMin)
    for (int i = 0; i < n; ++i) fn(i);
    record(label, t0);
  }

  // block(i0) for i0 = 0, width, 2 width, ... below n; each call handles `width` particles from i0.
  template <typename Fn>
  void parallel_for_blocks(const char* label, int n, int width, const Fn& block) {
    const auto t0 = std::chrono::steady_clock::now();
    const int blocks = (n + width - 1) / width;
#pragma omp parallel for schedule(static) num_threads(threads_) if (n >= kParallelMin)
    for (int b = 0; b < blocks; ++b) block(b * width);
    record(label, t0);
  }

  // Counting sort by (cell, id): count -> exclusive prefix sum with a guard -> scatter in id order.
  void sort_by_cell(const char* label, int n, int cells, const int* cell, const std::int32_t* id,
                    int* cell_start, int* order) {
    const auto t0 = std::chrono::steady_clock::now();
    counting_sort(n, cells, cell, id, cell_start, order);
    record(label, t0);
  }

  // The recipe's grid call (core/step.h): the cells, the counting sort, then the moves.
  template <typename CellOf, typename Move>
  void sort_by_cell(const char* label, int n, int cells, const CellOf& cell_of,
                    const std::int32_t* id, int* cell, int* cell_start, int* order,
                    const Move& move) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static) num_threads(threads_) if (n >= kParallelMin)
    for (int i = 0; i < n; ++i) cell[i] = cell_of(i);
    counting_sort(n, cells, cell, id, cell_start, order);
#pragma omp parallel for schedule(static) num_threads(threads_) if (n >= kParallelMin)
    for (int k = 0; k < n; ++k) move(k, order[k]);
    record(label, t0);
  }

  int threads() const {
    return threads_;
  }
  // Accumulated seconds per label, in first-call order.
  const std::vector<std::pair<std::string, double>>& times() const {
    return times_;
  }

 private:
  void record(const char* label, std::chrono::steady_clock::time_point t0);
  void counting_sort(int n, int cells, const int* cell, const std::int32_t* id, int* cell_start,
                     int* order);

  int threads_;
  std::vector<std::pair<std::string, double>> times_;
  std::vector<const char*> labels_;  // label pointers seen, parallel to times_, for a fast lookup
  std::vector<int> slot_of_id_;      // scratch of sort_by_cell, sized once
  std::vector<int> cursor_;  // scratch of sort_by_cell: per occupied cell, count then cursor
};

}  // namespace gs::cpu
