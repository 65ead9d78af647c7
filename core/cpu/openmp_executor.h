// The CPU executor of the step recipe (core/step.h): OpenMP loops with a static schedule and a
// serial counting sort, deterministic reductions, each call timed by its label. It offers SIMD
// lanes (core/step.h, top): the neighbour passes then run on blocks of Lanes<Real>::width
// consecutive particles, one per lane.
#pragma once

#include <immintrin.h>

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

#if defined(__AVX2__)
  // One 32-byte AVX2 vector (a build for x86-64-v3, GLASSSIM_X86_64_V3): 8 floats or 4 doubles,
  // and a lane mask of the same width (GCC vector extensions; their operations round per lane
  // like scalar code, and the build turns off FMA contraction so both round alike).
  template <typename Real>
  struct Lanes {
    using Int = std::conditional_t<sizeof(Real) == 4, std::int32_t, std::int64_t>;
    typedef Real value __attribute__((vector_size(32)));
    typedef Int mask __attribute__((vector_size(32)));
    static constexpr int width = 32 / sizeof(Real);
    // Bit l set where lane l of the mask is (vmovmskps / vmovmskpd).
    static int bits(mask m) {
      if constexpr (sizeof(Real) == 4)
        return _mm256_movemask_ps(_mm256_castsi256_ps(reinterpret_cast<__m256i>(m)));
      else
        return _mm256_movemask_pd(_mm256_castsi256_pd(reinterpret_cast<__m256i>(m)));
    }
    // out[q] = base + offset[q] for q < 8, widened from bytes in registers.
    static void store8(int* out, int base, const std::uint8_t* offset) {
      const __m256i w =
          _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(offset)));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out),
                          _mm256_add_epi32(w, _mm256_set1_epi32(base)));
    }
    // out[f][l] = records[8 j[l] + f] for the 8 fields f of each lane's record (32 or 64 bytes,
    // aligned): whole-record loads transposed in registers.
    static void load_records(const Real* records, const int* j, value* out) {
      if constexpr (sizeof(Real) == 4) {
        __m256 r[8], t[8], s[8];
        for (int l = 0; l < 8; ++l) r[l] = _mm256_load_ps(records + 8 * j[l]);
        for (int q = 0; q < 8; q += 2) {
          t[q] = _mm256_unpacklo_ps(r[q], r[q + 1]);
          t[q + 1] = _mm256_unpackhi_ps(r[q], r[q + 1]);
        }
        for (int h = 0; h < 8; h += 4)
          for (int m = 0; m < 2; ++m) {
            s[h + 2 * m] = _mm256_shuffle_ps(t[h + m], t[h + m + 2], 0x44);
            s[h + 2 * m + 1] = _mm256_shuffle_ps(t[h + m], t[h + m + 2], 0xEE);
          }
        for (int f = 0; f < 4; ++f) {
          out[f] = reinterpret_cast<value>(_mm256_permute2f128_ps(s[f], s[f + 4], 0x20));
          out[f + 4] = reinterpret_cast<value>(_mm256_permute2f128_ps(s[f], s[f + 4], 0x31));
        }
      } else {
        for (int h = 0; h < 8; h += 4) {
          __m256d r[4];
          for (int l = 0; l < 4; ++l) r[l] = _mm256_load_pd(records + 8 * j[l] + h);
          const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]), t1 = _mm256_unpackhi_pd(r[0], r[1]),
                        t2 = _mm256_unpacklo_pd(r[2], r[3]), t3 = _mm256_unpackhi_pd(r[2], r[3]);
          out[h] = reinterpret_cast<value>(_mm256_permute2f128_pd(t0, t2, 0x20));
          out[h + 1] = reinterpret_cast<value>(_mm256_permute2f128_pd(t1, t3, 0x20));
          out[h + 2] = reinterpret_cast<value>(_mm256_permute2f128_pd(t0, t2, 0x31));
          out[h + 3] = reinterpret_cast<value>(_mm256_permute2f128_pd(t1, t3, 0x31));
        }
      }
    }
  };
#else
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
    // out[f][l] = records[8 j[l] + f] for the 8 fields f of each lane's record (32 or 64 bytes,
    // aligned): whole-record loads transposed in registers.
    static void load_records(const Real* records, const int* j, value* out) {
      if constexpr (sizeof(Real) == 4) {
        for (int h = 0; h < 8; h += 4) {
          __m128 r0 = _mm_load_ps(records + 8 * j[0] + h), r1 = _mm_load_ps(records + 8 * j[1] + h),
                 r2 = _mm_load_ps(records + 8 * j[2] + h), r3 = _mm_load_ps(records + 8 * j[3] + h);
          _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
          out[h] = reinterpret_cast<value>(r0);
          out[h + 1] = reinterpret_cast<value>(r1);
          out[h + 2] = reinterpret_cast<value>(r2);
          out[h + 3] = reinterpret_cast<value>(r3);
        }
      } else {
        for (int f = 0; f < 8; f += 2) {
          const __m128d a = _mm_load_pd(records + 8 * j[0] + f),
                        b = _mm_load_pd(records + 8 * j[1] + f);
          out[f] = reinterpret_cast<value>(_mm_unpacklo_pd(a, b));
          out[f + 1] = reinterpret_cast<value>(_mm_unpackhi_pd(a, b));
        }
      }
    }
  };
#endif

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

  // Chunk of parallel_reduce: a fixed index range, so the grouping of the sums never depends on the
  // thread count.
  static constexpr int kReduceChunk = 1024;

  // combine over map(i) for i in [0, n), starting from identity; combine must be associative.
  // Deterministic: each chunk of kReduceChunk indices is combined in index order, then the chunk
  // partials in chunk order, so 1 and N threads give the same bits.
  template <typename T, typename Map, typename Combine>
  T parallel_reduce(const char* label, int n, T identity, const Map& map, const Combine& combine) {
    const auto t0 = std::chrono::steady_clock::now();
    const int chunks = n > 0 ? (n + kReduceChunk - 1) / kReduceChunk : 0;
    std::vector<T> partial(static_cast<std::size_t>(chunks), identity);
#pragma omp parallel for schedule(static) num_threads(threads_) if (chunks > 1)
    for (int c = 0; c < chunks; ++c) {
      const int end = c * kReduceChunk + kReduceChunk < n ? c * kReduceChunk + kReduceChunk : n;
      T acc = identity;
      for (int i = c * kReduceChunk; i < end; ++i) acc = combine(acc, map(i));
      partial[static_cast<std::size_t>(c)] = acc;
    }
    T result = identity;
    for (const T& part : partial) result = combine(result, part);
    record(label, t0);
    return result;
  }

  // Scratch of the lane passes: `count` Reals, 64-byte aligned, kept (and reused) between calls.
  template <typename Real>
  Real* lane_scratch(std::size_t count) {
    std::vector<Real>& v = scratch<Real>();
    constexpr std::size_t kAlign = 64 / sizeof(Real);
    if (v.size() < count + kAlign) v.resize(count + kAlign);
    const std::size_t misalign = reinterpret_cast<std::uintptr_t>(v.data()) / sizeof(Real) % kAlign;
    return v.data() + (kAlign - misalign) % kAlign;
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
  template <typename Real>
  std::vector<Real>& scratch() {
    if constexpr (std::is_same_v<Real, float>)
      return scratch_float_;
    else
      return scratch_double_;
  }

  int threads_;
  std::vector<std::pair<std::string, double>> times_;
  std::vector<const char*> labels_;  // label pointers seen, parallel to times_, for a fast lookup
  std::vector<int> slot_of_id_;      // scratch of sort_by_cell, sized once
  std::vector<int> cursor_;  // scratch of sort_by_cell: per occupied cell, count then cursor
  std::vector<float> scratch_float_;    // lane_scratch<float>
  std::vector<double> scratch_double_;  // lane_scratch<double>
};

}  // namespace gs::cpu
