#include "sightline/perception/index_list.hpp"

#include <array>

#include "sightline/perception/fast_math.hpp"

#if SIGHTLINE_X86_CLONES
#include <immintrin.h>
#endif

namespace sightline::perception {
namespace {

using Lister = IndexListKernel::Lister;

struct Above {
  static bool pass(std::int32_t v, std::int32_t reference) { return v > reference; }
#if SIGHTLINE_X86_CLONES
  [[gnu::target("arch=x86-64-v4")]] static __mmask16 pass(__m512i v, __m512i reference) {
    return _mm512_cmpgt_epi32_mask(v, reference);
  }
#endif
};

struct Equal {
  static bool pass(std::int32_t v, std::int32_t reference) { return v == reference; }
#if SIGHTLINE_X86_CLONES
  [[gnu::target("arch=x86-64-v4")]] static __mmask16 pass(__m512i v, __m512i reference) {
    return _mm512_cmpeq_epi32_mask(v, reference);
  }
#endif
};

// Every position is stored, and the count only advances past the ones that pass: a store and
// an add per element, with the count a chain through the loop (about 2 cycles an element).
template <class Test>
std::size_t list_scalar(const std::int32_t* __restrict values, std::size_t n,
                        std::int32_t reference, std::int32_t first, std::int32_t* __restrict out) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out[count] = first + static_cast<std::int32_t>(i);
    count += Test::pass(values[i], reference) ? 1 : 0;
  }
  return count;
}

#if SIGHTLINE_X86_CLONES
// 16 elements a step: compare into a mask, compress the passing positions to the front of a
// register, store all 16 lanes at the count (the ones past it are overwritten by the next step
// or are scratch; they stay below i + 16 <= n). The register form of vpcompressd: published
// instruction tables list the memory form as microcoded and slow on AMD Zen 4 (not measured
// here).
template <class Test>
[[gnu::target("arch=x86-64-v4")]] std::size_t list_avx512(const std::int32_t* __restrict values,
                                                          std::size_t n, std::int32_t reference,
                                                          std::int32_t first,
                                                          std::int32_t* __restrict out) {
  const __m512i against = _mm512_set1_epi32(reference);
  __m512i position =
      _mm512_add_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                       _mm512_set1_epi32(first));
  const __m512i step = _mm512_set1_epi32(16);
  std::size_t count = 0;
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __mmask16 pass = Test::pass(_mm512_loadu_si512(values + i), against);
    _mm512_storeu_si512(out + count, _mm512_maskz_compress_epi32(pass, position));
    count += static_cast<std::size_t>(__builtin_popcount(pass));
    position = _mm512_add_epi32(position, step);
  }
  return count + list_scalar<Test>(values + i, n - i, reference,
                                   first + static_cast<std::int32_t>(i), out + count);
}
#endif

#if SIGHTLINE_X86_CLONES
// The positions 0..7 of the lanes set in an 8-bit mask, in order, packed 4 bits each from the
// low end: the permutation that moves those lanes to the front (AVX2 has no compress).
constexpr std::array<std::uint32_t, 256> compress_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t mask = 0; mask < 256; ++mask) {
    std::uint32_t packed = 0;
    int slot = 0;
    for (std::uint32_t lane = 0; lane < 8; ++lane) {
      if ((mask >> lane & 1U) != 0) packed |= lane << (4 * slot++);
    }
    table[mask] = packed;
  }
  return table;
}
constexpr std::array<std::uint32_t, 256> kCompress = compress_table();

template <class Test>
[[gnu::target("avx2")]] inline __m256i pass_mask_avx2(__m256i v, __m256i reference);
template <>
[[gnu::target("avx2")]] inline __m256i pass_mask_avx2<Above>(__m256i v, __m256i reference) {
  return _mm256_cmpgt_epi32(v, reference);
}
template <>
[[gnu::target("avx2")]] inline __m256i pass_mask_avx2<Equal>(__m256i v, __m256i reference) {
  return _mm256_cmpeq_epi32(v, reference);
}

// 8 elements a step, as the AVX-512 kernel does 16: the passing lanes' positions are permuted
// to the front by the table's permutation (unpacked with a variable shift) and all 8 lanes
// stored at the count.
template <class Test>
[[gnu::target("avx2")]] std::size_t list_avx2(const std::int32_t* __restrict values, std::size_t n,
                                              std::int32_t reference, std::int32_t first,
                                              std::int32_t* __restrict out) {
  const __m256i against = _mm256_set1_epi32(reference);
  const __m256i nibble_shift = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
  const __m256i nibble = _mm256_set1_epi32(0xF);
  __m256i position =
      _mm256_add_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(first));
  const __m256i step = _mm256_set1_epi32(8);
  std::size_t count = 0;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(values + i));
    const auto pass = static_cast<std::uint32_t>(
        _mm256_movemask_ps(_mm256_castsi256_ps(pass_mask_avx2<Test>(v, against))));
    const __m256i order = _mm256_and_si256(
        _mm256_srlv_epi32(_mm256_set1_epi32(static_cast<int>(kCompress[pass])), nibble_shift),
        nibble);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + count),
                        _mm256_permutevar8x32_epi32(position, order));
    count += static_cast<std::size_t>(__builtin_popcount(pass));
    position = _mm256_add_epi32(position, step);
  }
  return count + list_scalar<Test>(values + i, n - i, reference,
                                   first + static_cast<std::int32_t>(i), out + count);
}
#endif

template <class Test>
Lister pick_lister() {
#if SIGHTLINE_X86_CLONES
  __builtin_cpu_init();  // (this runs during static initialisation, before main)
  if (__builtin_cpu_supports("x86-64-v4")) return list_avx512<Test>;
  if (__builtin_cpu_supports("avx2")) return list_avx2<Test>;
#endif
  return list_scalar<Test>;
}

// Chosen once, during static initialisation: no lock or check on the frame path. (No other
// static initialiser runs a frame stage, so nothing calls these before they are set.)
const Lister kListAbove = pick_lister<Above>();
const Lister kListEqual = pick_lister<Equal>();

}  // namespace

std::vector<IndexListKernel> index_list_kernels() {
  std::vector<IndexListKernel> kernels{{"portable", list_scalar<Above>, list_scalar<Equal>}};
#if SIGHTLINE_X86_CLONES
  if (__builtin_cpu_supports("avx2"))
    kernels.push_back({"avx2", list_avx2<Above>, list_avx2<Equal>});
  if (__builtin_cpu_supports("x86-64-v4")) {
    kernels.push_back({"avx512", list_avx512<Above>, list_avx512<Equal>});
  }
#endif
  return kernels;
}

std::size_t list_indices_above(const std::int32_t* __restrict values, std::size_t n,
                               std::int32_t threshold, std::int32_t first,
                               std::int32_t* __restrict out) {
  return kListAbove(values, n, threshold, first, out);
}

std::size_t list_indices_equal(const std::int32_t* __restrict values, std::size_t n,
                               std::int32_t value, std::int32_t first,
                               std::int32_t* __restrict out) {
  return kListEqual(values, n, value, first, out);
}

}  // namespace sightline::perception
