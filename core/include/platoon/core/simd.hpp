#pragma once
// Two-lane double vectors, one lane per axis (x, y), and exp, expm1 and tanh on them.
//
// Why: the paper's right-hand side evaluates the same laws on both axes (docs/model.md §6–§8),
// and its libm calls — four exp and two tanh per evaluation — were ~40 % of a `linear` run
// (docs/benchmarks.md, "Speed"). Lanes let both axes share each instruction. The vectors are
// GCC/Clang vector extensions: 16 bytes are SSE2, which every x86-64 has, so the binaries need
// no -march (core/isa.hpp adds an AVX2 build of the hot loops, with the same results), and every
// lane operation is the IEEE operation of the scalar code, so results do not depend on the CPU.
//
// exp follows Tang's table method: x = k ln2/128 + r with |r| ≤ ln2/256, e^x = 2^(k/128) e^r,
// with 2^(j/128) from a 128-entry table (core/src/exp_table.inc, computed to 60 digits by
// scripts/gen_exp_table.py) and e^r − 1 from its Taylor polynomial of degree 6 (the first
// omitted term, r⁷/7!, is below 10⁻²⁰ |r|). expm1 is the same sum without its leading 1, and
// tanh comes from the same parts (below). Largest errors against long double over 3·10⁶
// arguments: exp 0.75 ulp, expm1 1.00, tanh 2.17 (glibc's: ~0.5, 0.84, 2.16); the tests
// (tests/core/test_simd.cpp) assert 1, 1.5 and 2.5.
//
// Lanes whose argument is outside [−708, 708] (or NaN) are evaluated by libm instead, so the
// functions are defined everywhere, and only the common case is branch-free.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace platoon::core::simd {

typedef double Lanes __attribute__((vector_size(16)));
typedef std::uint64_t Bits __attribute__((vector_size(16)));
typedef std::int64_t Mask __attribute__((vector_size(16)));  // a comparison: −1 true, 0 false
// Four lanes: two pairs at once (exp2 below), or two vehicles' axes (the fused pair of
// core/src/controller.cpp). One 256-bit register under AVX2, two 128-bit ones under SSE2, the
// same IEEE operations either way. Only used inside always-inlined code, so no function passes
// one by value (which would depend on the instruction set's calling convention).
typedef double Lanes4 __attribute__((vector_size(32)));
typedef std::uint64_t Bits4 __attribute__((vector_size(32)));
typedef std::int64_t Mask4 __attribute__((vector_size(32)));

// The bit vector of a lane vector V (Lanes or Lanes4).
template <class V>
using BitsOf = std::conditional_t<sizeof(V) == sizeof(Lanes), Bits, Bits4>;
template <class V>
inline constexpr unsigned kLanesOf = sizeof(V) / sizeof(double);

namespace detail {
// The lane maths' constants, each in four lanes, read from memory the compiler cannot see into
// (core/src/simd.cpp). Why: GCC 12 loads a vector constant {c, c} it knows by broadcasting c
// (vmovddup, vbroadcastsd), one instruction per use, where a constant read from memory folds
// into the arithmetic instruction as its operand; ~40 of a right-hand side's ~550
// instructions were such broadcasts (docs/benchmarks.md, "Speed, third pass"). The values are
// the named constants below; the operations and so the results are the same.
enum class K : unsigned {
  inv_ln2n,
  shift,
  ln2n_hi,
  ln2n_lo,
  limit,
  half,
  sixth,
  c24,   // 1/24
  c120,  // 1/120
  c720,  // 1/720
  one,
  two,
  minus_two,
  forty,
  half_ln2,     // ln 2/2
  tanh_taylor,  // 1/32
  t3,           // −1/3
  t5,           // 2/15
  t7,           // −17/315
  t9,           // 62/2835
  sign,         // the sign bit (a bit pattern: read as k<Bits> or k<Bits4>)
  not_sign,     // every bit but the sign
  count
};
// A union, so that a two- or four-lane constant is read as its own type (GCC defines reading
// a union member other than the one written), and k returns a reference: a vector returned by
// value would make every file including this header note -Wpsabi.
union alignas(32) Splat {
  double v[4];
  Lanes l2;
  Lanes4 l4;
  Bits b2;
  Bits4 b4;
};
inline constexpr std::size_t kConstants = static_cast<std::size_t>(K::count);
extern const std::array<Splat, kConstants> kSplats;
// Constant i in every lane of V (Lanes, Lanes4 or their bit vectors).
template <class V>
[[gnu::always_inline]] inline const V& k(K i) noexcept {
  const Splat& c = kSplats[static_cast<std::size_t>(i)];
  if constexpr (std::is_same_v<V, Lanes>)
    return c.l2;
  else if constexpr (std::is_same_v<V, Lanes4>)
    return c.l4;
  else if constexpr (std::is_same_v<V, Bits>)
    return c.b2;
  else
    return c.b4;
}
}  // namespace detail
// Every lane v (a broadcast: V{} + v would be an addition, and turn −0 into +0).
template <class V>
[[gnu::always_inline]] inline V splat(double v) noexcept {
  if constexpr (sizeof(V) == sizeof(Lanes))
    return V{v, v};
  else
    return V{v, v, v, v};
}

inline Lanes pair(const double (&v)[2]) noexcept {
  return Lanes{v[0], v[1]};
}
// Whether every lane of a comparison (each lane all ones or all zeros) is true.
template <class M>
[[gnu::always_inline]] inline bool all(const M& m) noexcept {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  // movmskpd gathers a two-lane half's sign bits in one instruction, SSE2 so valid under both
  // instruction sets (core/isa.hpp); ANDing the extracted lanes took ~8 for four lanes, and the
  // range and recurrence checks run several times per right-hand side.
  if constexpr (sizeof(M) == sizeof(Lanes)) {
    return __builtin_ia32_movmskpd((Lanes)m) == 3;
  } else {
    const Mask lo = __builtin_shufflevector(m, m, 0, 1), hi = __builtin_shufflevector(m, m, 2, 3);
    return (__builtin_ia32_movmskpd((Lanes)lo) & __builtin_ia32_movmskpd((Lanes)hi)) == 3;
  }
#else
  auto r = m[0];
  for (unsigned j = 1; j < sizeof(M) / sizeof(r); ++j) r &= m[j];
  return r != 0;
#endif
}
template <class V>
[[gnu::always_inline]] inline V abs(V x) noexcept {
  return (V)((BitsOf<V>)x & detail::k<BitsOf<V>>(detail::K::not_sign));
}
// |a| with the sign of s.
template <class V>
[[gnu::always_inline]] inline V copysign(V a, V s) noexcept {
  using B = BitsOf<V>;
  return (V)(((B)a & detail::k<B>(detail::K::not_sign)) | ((B)s & detail::k<B>(detail::K::sign)));
}

namespace detail {

struct ExpEntry {
  std::uint64_t scale_bits;  // bits(2^(j/128)) − (j << 45)
  double tail;               // (2^(j/128) − double(2^(j/128))) / double(2^(j/128))
};
extern const ExpEntry kExpTable[128];

inline constexpr double kInvLn2N = 0x1.71547652b82fep+7;  // 128/ln 2
inline constexpr double kLn2NHi = 0x1.62e42fef80000p-8;   // ln 2/128, 35 significant bits
inline constexpr double kLn2NLo = 0x1.1cf79abc9e3b4p-43;  // ln 2/128 − kLn2NHi
inline constexpr double kShift = 0x1.8p52;  // adding it rounds to an integer, kept in the low bits
inline constexpr double kLimit = 708.0;     // 2^(k/128) stays a normal double

// e^x = scale (1 + tail + p), the parts shared by exp and expm1, for |x| ≤ kLimit.
template <class V>
struct PartsOf {
  V scale, correction;  // correction = tail + p, p = e^r − 1
};
using Parts = PartsOf<Lanes>;
// V is Lanes or Lanes4 and B its bit vector; every lane is computed alike, so a lane's result
// does not depend on the width it was computed in.
template <class V, class B = BitsOf<V>>
[[gnu::always_inline]] inline void parts_of(const V& x, PartsOf<V>& out) noexcept {
  const V shift = k<V>(K::shift);
  const V kd = x * k<V>(K::inv_ln2n) + shift;
  const B n128 = (B)kd - (B)shift;  // round(x·128/ln 2), two's complement (folded)
  const V n = kd - shift;
  const V r = (x - n * k<V>(K::ln2n_hi)) - n * k<V>(K::ln2n_lo);
  // e^r − 1 to degree 6 in Estrin's form: half the dependent operations of Horner's, and the
  // right-hand side's critical path (v̂ → Ψ → v̂̇, every RK4 stage) runs through it.
  const V r2 = r * r, r4 = r2 * r2;
  const V p = r + r2 * (k<V>(K::half) + r * k<V>(K::sixth)) +
              r4 * ((k<V>(K::c24) + r * k<V>(K::c120)) + r2 * k<V>(K::c720));
  B scale_bits;
  V tail;
  for (unsigned j = 0; j < sizeof(V) / sizeof(double); ++j) {
    const ExpEntry& e = kExpTable[n128[j] & 127];
    scale_bits[j] = e.scale_bits;
    tail[j] = e.tail;
  }
  out = {(V)(scale_bits + (n128 << 45)), tail + p};
}
inline Parts parts(Lanes x) noexcept {
  Parts e;
  parts_of(x, e);
  return e;
}

template <class V>
[[gnu::always_inline]] inline bool in_range(const V& x) noexcept {
  return all(abs(x) <= k<V>(K::limit));  // false for NaN
}

// Lane by lane through libm: the fallback outside the table's range.
template <class V, class F>
[[gnu::always_inline]] inline V each_lane(V x, F f) noexcept {
  for (unsigned j = 0; j < kLanesOf<V>; ++j) x[j] = f(x[j]);
  return x;
}

template <class V>
[[gnu::always_inline]] inline V exp_of(V x) noexcept {
  if (!in_range(x)) [[unlikely]]
    return each_lane(x, [](double v) { return std::exp(v); });
  PartsOf<V> e;
  parts_of(x, e);
  return e.scale + e.scale * e.correction;
}

// tanh|y| = (1 − E)/(1 + E) with E = e^(−2|y|): below |y| = 1/32 its Taylor polynomial of
// degree 9 (first omitted term below 10⁻¹⁷ |y|); up to ln2/2 as −t/(t + 2) with
// t = E − 1 = expm1(−2|y|) (where 1 − E would cancel); above it from E (where t → −1 would
// double t's relative error). One evaluation of the parts serves both.
template <class V>
[[gnu::always_inline]] inline V tanh_of(V y) noexcept {
  V a = abs(y);
  const V forty = k<V>(K::forty), one = k<V>(K::one);
  a = a > forty ? forty : a;  // tanh(40) is 1 in double; NaN stays NaN
  const V x = k<V>(K::minus_two) * a;
  if (!in_range(x)) [[unlikely]]
    return each_lane(y, [](double v) { return std::tanh(v); });  // NaN
  PartsOf<V> e;
  parts_of(x, e);
  const V sc = e.scale * e.correction;
  const V t = (e.scale - one) + sc, big = e.scale + sc;  // E − 1 and E
  const auto middle = a < k<V>(K::half_ln2);
  const V num = middle ? -t : one - big, den = middle ? t + k<V>(K::two) : one + big;
  const V a2 = a * a;
  const V taylor =
      a + a * a2 * ((k<V>(K::t3) + a2 * k<V>(K::t5)) + a2 * a2 * (k<V>(K::t7) + a2 * k<V>(K::t9)));
  return copysign(a < k<V>(K::tanh_taylor) ? taylor : num / den, y);
}

// e^x − 1 from the parts: for |x| < 1/64 the Taylor polynomial of degree 8 (first omitted
// term below 10⁻²⁰ |x|), because near k = ±1, ±2 the table's sum cancels to a result in the
// binade of its terms (2 ulp); elsewhere (scale − 1) + scale·correction, where scale − 1 is
// exact for scale in [1/2, 2] (Sterbenz).
inline Lanes expm1_from(Lanes x, const Parts& e) noexcept {
  const Lanes taylor =
      x + x * x *
              (0.5 + x * (1.0 / 6.0 +
                          x * (1.0 / 24.0 +
                               x * (1.0 / 120.0 + x * (1.0 / 720.0 + x * (1.0 / 5040.0 +
                                                                          x * (1.0 / 40320.0)))))));
  return abs(x) < 1.0 / 64.0 ? taylor : (e.scale - 1.0) + e.scale * e.correction;
}

}  // namespace detail

inline Lanes exp(Lanes x) noexcept {
  return detail::exp_of(x);
}

// e^a and e^b in one evaluation of four lanes (the RBF's two exponentials of both axes): the
// same bits as exp(a) and exp(b). Under AVX2 the four lanes share each instruction (~5 % of a
// right-hand side, docs/benchmarks.md "Speed").
[[gnu::always_inline]] inline void exp2(Lanes a, Lanes b, Lanes& ea, Lanes& eb) noexcept {
  if (!detail::in_range(a) || !detail::in_range(b)) [[unlikely]] {
    ea = exp(a);
    eb = exp(b);
    return;
  }
  detail::PartsOf<Lanes4> e;
  detail::parts_of(__builtin_shufflevector(a, b, 0, 1, 2, 3), e);
  const Lanes4 v = e.scale + e.scale * e.correction;
  ea = __builtin_shufflevector(v, v, 0, 1);
  eb = __builtin_shufflevector(v, v, 2, 3);
}

inline Lanes expm1(Lanes x) noexcept {
  if (!detail::in_range(x)) [[unlikely]]
    return Lanes{std::expm1(x[0]), std::expm1(x[1])};
  return detail::expm1_from(x, detail::parts(x));
}

// tanh on every lane (detail::tanh_of; four lanes through it directly).
inline Lanes tanh(Lanes y) noexcept {
  return detail::tanh_of(y);
}

// e^a and e^b for a lane vector of any width: one four-lane evaluation for two pairs (exp2),
// two for two four-lane vectors. A template, so that a four-lane instantiation happens only
// where one is used (core/src/controller.cpp), not in every file that includes this header.
template <class V>
[[gnu::always_inline]] inline void exp_two(const V& a, const V& b, V& ea, V& eb) noexcept {
  if constexpr (kLanesOf<V> == 2) {
    exp2(a, b, ea, eb);
  } else {
    ea = detail::exp_of(a);
    eb = detail::exp_of(b);
  }
}

// The scalar forms: lane 0 of the same computation, so a scalar caller and a lane caller get
// the same bits.
inline double exp(double x) noexcept {
  return exp(Lanes{x, x})[0];
}
inline double expm1(double x) noexcept {
  return expm1(Lanes{x, x})[0];
}
inline double tanh(double x) noexcept {
  return tanh(Lanes{x, x})[0];
}

}  // namespace platoon::core::simd
