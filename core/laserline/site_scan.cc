#include "core/laserline/site_scan.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace colorscan::core {
namespace {

std::uint8_t MaxSitePlain(const std::uint8_t* row, int stride, int begin, int end) {
  std::uint8_t best = 0;
  for (int i = begin; i < end; ++i) best = std::max(best, row[std::size_t(i) * stride]);
  return best;
}

int FirstSiteAtLeastPlain(const std::uint8_t* row, int stride, int begin, int end, std::uint8_t value) {
  for (int i = begin; i < end; ++i)
    if (row[std::size_t(i) * stride] >= value) return i;
  return end;
}

#if defined(__SSE2__)
std::uint8_t HorizontalMax(__m128i v) {
  alignas(16) std::uint8_t lanes[16];
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes), v);
  return *std::max_element(lanes, lanes + 16);
}

// 16 sites per load.
std::uint8_t MaxSiteStride1(const std::uint8_t* row, int begin, int end) {
  __m128i best = _mm_setzero_si128();
  int i = begin;
  for (; i + 16 <= end; i += 16)
    best = _mm_max_epu8(best, _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + i)));
  return std::max(HorizontalMax(best), MaxSitePlain(row, 1, i, end));
}

// 8 red sites per load: the even bytes are the low bytes of 16-bit words, so masking the
// high bytes leaves the red values as words (0..255, so the signed word maximum is exact).
std::uint8_t MaxSiteStride2(const std::uint8_t* row, int begin, int end) {
  const __m128i low_bytes = _mm_set1_epi16(0x00FF);
  __m128i best = _mm_setzero_si128();
  int i = begin;
  for (; i + 8 <= end; i += 8) {
    const __m128i words = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + 2 * i));
    best = _mm_max_epi16(best, _mm_and_si128(words, low_bytes));
  }
  return std::max(HorizontalMax(best), MaxSitePlain(row, 2, i, end));
}

int FirstSiteAtLeastStride1(const std::uint8_t* row, int begin, int end, std::uint8_t value) {
  const __m128i target = _mm_set1_epi8(static_cast<char>(value));
  int i = begin;
  for (; i + 16 <= end; i += 16) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + i));
    // x >= value exactly where max(x, value) == x.
    const int mask = _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(x, target), x));
    if (mask) return i + __builtin_ctz(unsigned(mask));
  }
  return FirstSiteAtLeastPlain(row, 1, i, end, value);
}

int FirstSiteAtLeastStride2(const std::uint8_t* row, int begin, int end, std::uint8_t value) {
  const __m128i low_bytes = _mm_set1_epi16(0x00FF);
  const __m128i target = _mm_set1_epi16(value);
  int i = begin;
  for (; i + 8 <= end; i += 8) {
    const __m128i x = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row + 2 * i)), low_bytes);
    const int mask = _mm_movemask_epi8(_mm_cmpeq_epi16(_mm_max_epi16(x, target), x));
    if (mask) return i + __builtin_ctz(unsigned(mask)) / 2;  // two mask bits per word
  }
  return FirstSiteAtLeastPlain(row, 2, i, end, value);
}
#endif

}  // namespace

std::uint8_t MaxSite(const std::uint8_t* row, int stride, int begin, int end) {
  if (begin >= end) return 0;
#if defined(__SSE2__)
  if (stride == 1) return MaxSiteStride1(row, begin, end);
  if (stride == 2) return MaxSiteStride2(row, begin, end);
#endif
  return MaxSitePlain(row, stride, begin, end);
}

int FirstSiteAtLeast(const std::uint8_t* row, int stride, int begin, int end, std::uint8_t value) {
  if (begin >= end) return end;
#if defined(__SSE2__)
  if (stride == 1) return FirstSiteAtLeastStride1(row, begin, end, value);
  if (stride == 2) return FirstSiteAtLeastStride2(row, begin, end, value);
#endif
  return FirstSiteAtLeastPlain(row, stride, begin, end, value);
}

}  // namespace colorscan::core
