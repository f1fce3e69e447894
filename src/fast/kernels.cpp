// The fast engine's SIMD kernels, compiled once per Highway target and chosen
// at run time (HWY_EXPORT / dynamic dispatch). The edge law is the shared
// rheo::threeElementRates, instantiated on the wide float type W below; the
// kernels are HWY_FLATTEN so that the template, whose definition lies outside
// the per-target region, is inlined into target code with W's operators.
// Only IEEE operations are used (no FMA, exact sqrt and division), so every
// lane computes what scalar float code of the same shape computes, on every
// target; `[fast] sqrt = "approx"` trades that for an approximate reciprocal
// square root (target-dependent estimate + one Newton step).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fast/kernels.hpp"
#include "rheo/three_element.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fast/kernels.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/cache_control.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace rheo::fast {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// AVX-512 (x86): the sweep's transpositions in registers (registerDifferences, storeForces).
#undef RHEO_FAST_REGISTER_TRANSPOSE
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
#define RHEO_FAST_REGISTER_TRANSPOSE
#endif

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using MF = hn::Mask<DF>;
using D4 = hn::CappedTag<float, 4>;  // a 4-float vertex record part (1 lane on HWY_SCALAR)

/// The wide float: one SIMD vector with the arithmetic threeElementRates needs.
struct W {
  VF v;
};
inline W operator+(W a, W b) { return {hn::Add(a.v, b.v)}; }
inline W operator-(W a, W b) { return {hn::Sub(a.v, b.v)}; }
inline W operator*(W a, W b) { return {hn::Mul(a.v, b.v)}; }
inline W operator-(W a) { return {hn::Neg(a.v)}; }

/// Force on the end vertex and new Voigt length of one vector of edges.
struct EdgeOut {
  VF fx, fy, fz;  ///< f e, N; zero where the lane is no edge
  VF lv;          ///< l_v(t + h), m; unchanged where the lane is no edge
  MF bad;         ///< lanes whose length is zero or overflows, or whose new l_v is not finite
};

/// Stages (1)-(9) of the TEM for edges with relative position d and velocity dv.
HWY_INLINE EdgeOut edgeMath(DF df, VF dx, VF dy, VF dz, VF dvx, VF dvy, VF dvz, VF lv, VF rest,
                            const EdgeCoefficients<W>& k, VF h, MF valid, bool approxSqrt) {
  const VF one = hn::Set(df, 1.0f);
  VF r2 = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
  const MF collapsed = hn::AndNot(hn::And(hn::Gt(r2, hn::Zero(df)), hn::IsFinite(r2)), valid);
  r2 = hn::IfThenElse(valid, r2, one);                    // no-edge lanes: any length
  VF inv;                                                 // (3) 1 / |x_rel|
  // Estimate, then one Newton step y (1.5 - r2 y^2 / 2): within 8 u where the
  // estimate has 12 bits or more (SSE/AVX: 12, AVX-512: 14); HWY_SCALAR's
  // estimate is coarser, so it stays exact.
  if (approxSqrt && HWY_TARGET != HWY_SCALAR) {
    const VF y = hn::ApproximateReciprocalSqrt(r2);
    inv = hn::Mul(y, hn::Sub(hn::Set(df, 1.5f), hn::Mul(hn::Mul(hn::Set(df, 0.5f), r2), hn::Mul(y, y))));
  } else {
    inv = hn::Div(one, hn::Sqrt(r2));
  }
  const VF ex = hn::Mul(dx, inv), ey = hn::Mul(dy, inv), ez = hn::Mul(dz, inv);  // (4) e
  const VF dldt = hn::Add(hn::Add(hn::Mul(ex, dvx), hn::Mul(ey, dvy)), hn::Mul(ez, dvz));  // (5)
  const EdgeRates<W> r = threeElementRates(W{lv}, W{rest}, W{dldt}, k);  // (6)-(7)
  const VF f = hn::IfThenElseZero(valid, r.force.v);
  const VF lvNew = hn::Add(lv, hn::Mul(h, r.dlv.v));      // (9)
  EdgeOut out;
  out.fx = hn::Mul(f, ex);                                // (8) F = f e
  out.fy = hn::Mul(f, ey);
  out.fz = hn::Mul(f, ez);
  out.lv = hn::IfThenElse(valid, lvNew, lv);
  out.bad = hn::Or(collapsed, hn::AndNot(hn::IsFinite(lvNew), valid));
  return out;
}

/// Explicit Euler (or symplectic) update of one vector of vertices.
HWY_INLINE MF integrate(DF df, VF h, VF hm, bool symplectic, VF fx, VF fy, VF fz, const float* const x[3],
                        const float* const v[3], float* const xOut[3], float* const vOut[3], std::int64_t i,
                        bool stream = false) {
  const MF fixed = hn::Eq(hm, hn::Zero(df));
  const VF f[3] = {fx, fy, fz};
  MF bad = hn::FirstN(df, 0);
  for (int c = 0; c < 3; ++c) {
    const VF x0 = hn::LoadU(df, x[c] + i), v0 = hn::LoadU(df, v[c] + i);
    const VF v1 = hn::Add(v0, hn::Mul(hm, f[c]));
    const VF x1 = hn::Add(x0, hn::Mul(h, symplectic ? v1 : v0));
    const VF xs = hn::IfThenElse(fixed, x0, x1), vs = hn::IfThenElseZero(hn::Not(fixed), v1);
    if (stream) {  // i is a multiple of the lanes and the arrays are 64-byte aligned
      hn::Stream(xs, df, xOut[c] + i);
      hn::Stream(vs, df, vOut[c] + i);
    } else {
      hn::StoreU(xs, df, xOut[c] + i);
      hn::StoreU(vs, df, vOut[c] + i);
    }
    bad = hn::Or(bad, hn::Not(hn::And(hn::IsFinite(xs), hn::IsFinite(vs))));
  }
  return bad;
}

HWY_INLINE EdgeCoefficients<W> coefficients(DF df, const Coefficients& c) {
  return {W{hn::Set(df, c.a)}, W{hn::Set(df, c.b)}, W{hn::Set(df, c.c2)}};
}

// A, B, c2 of the vector of edges at index i of per-edge arrays, or
// `uniform` where there are none (coef[0] null).
HWY_INLINE EdgeCoefficients<W> coefficientsAt(DF df, const float* const coef[3], std::int64_t i,
                                              const EdgeCoefficients<W>& uniform) {
  if (coef[0] == nullptr) return uniform;
  return {W{hn::LoadU(df, coef[0] + i)}, W{hn::LoadU(df, coef[1] + i)}, W{hn::LoadU(df, coef[2] + i)}};
}

// Lattice step of vertices [begin, end): for each vector of start vertices,
// (a) the edge pass over every class writes f e into this thread's ring and
// sums the start-vertex share -f e in registers; (b) the mass pass gathers
// the end-vertex shares from the ring at the classes' fixed offsets and
// integrates. Vertices in [begin - halo, begin) only feed the ring.
// kClasses > 0: that many classes, unrolled; kUniform: rest lengths and
// coefficients are the per-class constants (no per-slot arrays).
template <int kClasses, bool kUniform>
HWY_INLINE bool LatticeStepT(const LatticeArgs& a, std::int64_t begin, std::int64_t end) {
  const int classes = kClasses > 0 ? kClasses : a.classes;
  const DF df;
  const DU du;
  const std::int64_t lanes = static_cast<std::int64_t>(hn::Lanes(df));
  const VF h = hn::Set(df, a.h);
  const EdgeCoefficients<W> kConst = coefficients(df, a.coefConst);
  const std::int64_t base = begin - a.halo;
  MF bad = hn::FirstN(df, 0);
  for (std::int64_t v = base; v < end; v += lanes) {
    const std::int64_t i = v + a.pad;
    const bool own = v >= begin;
    const VF xa = hn::LoadU(df, a.x[0] + i), ya = hn::LoadU(df, a.x[1] + i), za = hn::LoadU(df, a.x[2] + i);
    const VF ua = hn::LoadU(df, a.v[0] + i), va = hn::LoadU(df, a.v[1] + i), wa = hn::LoadU(df, a.v[2] + i);
    const auto bits = hn::LoadU(du, a.mask + i);
    VF sx = hn::Zero(df), sy = hn::Zero(df), sz = hn::Zero(df);
#pragma GCC unroll 9
    for (int c = 0; c < classes; ++c) {
      if (!own && v + lanes + a.offset[c] <= begin) continue;  // halo edges that end below the range
      const std::int64_t j = i + a.offset[c];
      const MF valid = hn::RebindMask(df, hn::TestBit(bits, hn::Set(du, 1u << c)));
      const VF rest = (!kUniform && a.rest[c]) ? hn::LoadU(df, a.rest[c] + i) : hn::Set(df, a.restConst[c]);
      const EdgeCoefficients<W> k = kUniform ? kConst : coefficientsAt(df, a.coef[c], i, kConst);
      const EdgeOut e = edgeMath(df, hn::Sub(hn::LoadU(df, a.x[0] + j), xa), hn::Sub(hn::LoadU(df, a.x[1] + j), ya),
                                 hn::Sub(hn::LoadU(df, a.x[2] + j), za), hn::Sub(hn::LoadU(df, a.v[0] + j), ua),
                                 hn::Sub(hn::LoadU(df, a.v[1] + j), va), hn::Sub(hn::LoadU(df, a.v[2] + j), wa),
                                 hn::LoadU(df, a.lvIn[c] + i), rest, k, h, valid, a.approxSqrt);
      const std::int64_t size = a.ringSize[c], stride = size + kBlock, p = (v - base) & (size - 1);
      float* ring = a.ring + a.ringStart[c] + p;
      hn::StoreU(e.fx, df, ring);
      hn::StoreU(e.fy, df, ring + stride);
      hn::StoreU(e.fz, df, ring + 2 * stride);
      if (p < kBlock) {  // mirror the ring's head past its end
        hn::StoreU(e.fx, df, ring + size);
        hn::StoreU(e.fy, df, ring + stride + size);
        hn::StoreU(e.fz, df, ring + 2 * stride + size);
      }
      sx = hn::Add(sx, e.fx);
      sy = hn::Add(sy, e.fy);
      sz = hn::Add(sz, e.fz);
      if (own) {
        if (a.stream) {
          hn::Stream(e.lv, df, a.lvOut[c] + i);
        } else {
          hn::StoreU(e.lv, df, a.lvOut[c] + i);
        }
        bad = hn::Or(bad, e.bad);
      }
    }
    if (!own) continue;
    // Mass pass: sum of end shares (class order), minus the start shares.
    VF fx = hn::Zero(df), fy = hn::Zero(df), fz = hn::Zero(df);
#pragma GCC unroll 9
    for (int c = 0; c < classes; ++c) {
      const std::int64_t size = a.ringSize[c], stride = size + kBlock;
      const float* ring = a.ring + a.ringStart[c] + ((v - a.offset[c] - base) & (size - 1));
      fx = hn::Add(fx, hn::LoadU(df, ring));
      fy = hn::Add(fy, hn::LoadU(df, ring + stride));
      fz = hn::Add(fz, hn::LoadU(df, ring + 2 * stride));
    }
    fx = hn::Sub(fx, sx);
    fy = hn::Sub(fy, sy);
    fz = hn::Sub(fz, sz);
    if (a.fext[0]) {
      fx = hn::Add(fx, hn::LoadU(df, a.fext[0] + i));
      fy = hn::Add(fy, hn::LoadU(df, a.fext[1] + i));
      fz = hn::Add(fz, hn::LoadU(df, a.fext[2] + i));
    }
    bad = hn::Or(bad, integrate(df, h, hn::LoadU(df, a.hm + i), a.symplectic, fx, fy, fz, a.x, a.v, a.xOut,
                                a.vOut, i, a.stream));
  }
  if (a.stream) hwy::FlushStream();  // order the streamed stores before the barrier
  return !hn::AllFalse(df, bad);
}

HWY_FLATTEN bool LatticeStep(const LatticeArgs& a, std::int64_t begin, std::int64_t end) {
  bool uniform = true;
  for (int c = 0; c < a.classes; ++c) uniform = uniform && !a.rest[c] && !a.coef[c][0];
  if (uniform && a.classes == 9) return LatticeStepT<9, true>(a, begin, end);  // 3D lattices
  if (uniform && a.classes == 4) return LatticeStepT<4, true>(a, begin, end);  // 2D lattices
  return LatticeStepT<0, false>(a, begin, end);
}

// Completes vertex w of the general sweep: +0 plus its end shares in edge
// order (push: its slot of the ring of sums, then cleared; pull: its
// in-edges' f e from the ring of forces) minus its start shares in edge
// order, each start share added to its end vertex's sum when pushing;
// integrates it (x, y, z in one 128-bit vector) and adds x1 - x1 and v1 - v1
// to `check`, which stays +0 unless a value is not finite (then it is NaN
// from there on). `nextLoaded`: the first entry of GeneralArgs::loaded not
// below w, moved past w when w is listed. kSymplectic, kStream, kPull:
// GeneralArgs::symplectic, stream and pull, as constants.
template <bool kSymplectic, bool kStream, bool kPull>
HWY_INLINE void GeneralVertex(const GeneralArgs& a, std::int64_t w, hn::Vec<D4>& check,
                              const std::uint32_t*& nextLoaded) {
  // Locals, not a.*: the stores below could alias the argument block.
  const D4 d4;
  float* const sums = a.sum;
  const float* const ring = a.force;
  const std::uint32_t k0 = a.startBegin[w], k1 = a.startBegin[w + 1];
  const float* const force = ring + 4 * (k0 & (a.forceSize - 1));  // w's edges, read on past the end into the mirror
  const std::int32_t* const endSlot = kPull ? nullptr : a.endSlot + k0;  // push only (null when pulling)
  const std::int64_t degree = static_cast<std::int64_t>(k1) - k0;
  const std::int32_t* const inSlot = kPull ? a.inSlot + a.inBegin[w] : nullptr;
  const std::int64_t inDegree = kPull ? static_cast<std::int64_t>(a.inBegin[w + 1]) - a.inBegin[w] : 0;
  const float hmw = a.hm[w];
  const auto h = hn::Set(d4, a.h), hm = hn::Set(d4, hmw);
  const float* const fext = a.fext;
  const bool loaded = fext && *nextLoaded == static_cast<std::uint32_t>(w);
  const float* rec = a.xv + 8 * w;
  float* out = a.xvOut + 8 * w;
  for (std::size_t o = 0; o < 4; o += hn::Lanes(d4)) {  // one pass on 128-bit targets
    auto f = hn::Zero(d4);
    if (kPull) {
#pragma GCC unroll 4
      for (std::int64_t j = 0; j < inDegree; ++j) f = hn::Add(f, hn::Load(d4, ring + inSlot[j] + o));
#pragma GCC unroll 4
      for (std::int64_t k = 0; k < degree; ++k) f = hn::Sub(f, hn::Load(d4, force + 4 * k + o));
    } else {
      float* sum = sums + 4 * (w & (a.sumSize - 1));
      f = hn::Load(d4, sum + o);
      hn::Store(hn::Zero(d4), d4, sum + o);
#pragma GCC unroll 4  // 3-4 % on 15x15x16 and 60x60x52 (1 thread)
      for (std::int64_t k = 0; k < degree; ++k) {
        const auto fk = hn::Load(d4, force + 4 * k + o);
        f = hn::Sub(f, fk);
        float* end = sums + endSlot[k] + o;
        hn::Store(hn::Add(hn::Load(d4, end), fk), d4, end);
      }
    }
    if (fext) f = hn::Add(f, loaded ? hn::Load(d4, fext + 4 * w + o) : hn::Zero(d4));  // +0: its row's bits
    const auto x0 = hn::Load(d4, rec + o), vel0 = hn::Load(d4, rec + 4 + o);
    const bool fixed = hmw == 0.0f;  // fixed: stays, at rest
    const auto vel1 = fixed ? hn::Zero(d4) : hn::Add(vel0, hn::Mul(hm, f));
    const auto x1 = fixed ? x0 : hn::Add(x0, hn::Mul(h, kSymplectic ? vel1 : vel0));
    if (kStream) {  // records are 32-byte aligned
      hn::Stream(x1, d4, out + o);
      hn::Stream(vel1, d4, out + 4 + o);
    } else {
      hn::Store(x1, d4, out + o);
      hn::Store(vel1, d4, out + 4 + o);
    }
    if (!fixed) check = hn::Add(check, hn::Add(hn::Sub(x1, x1), hn::Sub(vel1, vel1)));
  }
  if (loaded) ++nextLoaded;
}

#ifdef RHEO_FAST_REGISTER_TRANSPOSE
// One row of GeneralArgs::quadSlot: the four (fx, fy, fz, 0) at ring + s[0..3], a 128-bit block each.
HWY_INLINE __m512 ringRow(const float* ring, const std::int32_t* s) {
  __m512 r = _mm512_castps128_ps512(_mm_load_ps(ring + s[0]));
  r = _mm512_insertf32x4(r, _mm_load_ps(ring + s[1]), 1);
  r = _mm512_insertf32x4(r, _mm_load_ps(ring + s[2]), 2);
  return _mm512_insertf32x4(r, _mm_load_ps(ring + s[3]), 3);
}

// Pull, AVX-512: completes quad q of the block of vertices from w (none of
// them loaded): GeneralVertex's float operations, lane for lane, four
// vertices per vector. Their shares come a row of GeneralArgs::quadSlot at a
// time, each vertex's in its own 128-bit block, where GeneralVertex walks one
// vertex's lists; their chains of additions then run side by side, and the
// loops' trip counts vary per quad, not per vertex.
template <bool kSymplectic, bool kStream>
HWY_INLINE void GeneralQuad(const GeneralArgs& a, std::int64_t w, const VertexQuad& q, __m512 h, __m512& check) {
  const float* const ring = a.force;
  const std::int32_t* s = a.quadSlot + q.begin;
  __m512 f = _mm512_setzero_ps();
  for (std::uint32_t j = 0; j < q.in; ++j, s += 4) f = _mm512_add_ps(f, ringRow(ring, s));
  for (std::uint32_t j = 0; j < q.out; ++j, s += 4) f = _mm512_sub_ps(f, ringRow(ring, s));
  if (a.fext) f = _mm512_add_ps(f, _mm512_setzero_ps());  // the +0 of their load rows
  // The four records (x, y, z, 0, vx, vy, vz, 0), by pairs; their x and v parts.
  alignas(64) static constexpr std::int32_t kIdx[4][16] = {
      {0, 1, 2, 3, 8, 9, 10, 11, 16, 17, 18, 19, 24, 25, 26, 27},       // x from two record pairs
      {4, 5, 6, 7, 12, 13, 14, 15, 20, 21, 22, 23, 28, 29, 30, 31},     // v
      {0, 1, 2, 3, 16, 17, 18, 19, 4, 5, 6, 7, 20, 21, 22, 23},         // records 0, 1 from x and v
      {8, 9, 10, 11, 24, 25, 26, 27, 12, 13, 14, 15, 28, 29, 30, 31}};  // records 2, 3
  const float* rec = a.xv + 8 * w;
  const std::int64_t i0 = 8 * q.lane[0], i1 = 8 * q.lane[4], i2 = 8 * q.lane[8], i3 = 8 * q.lane[12];
  const __m512 r0 = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_load_ps(rec + i0)), _mm256_load_ps(rec + i1), 1);
  const __m512 r1 = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_load_ps(rec + i2)), _mm256_load_ps(rec + i3), 1);
  const __m512 x0 = _mm512_permutex2var_ps(r0, _mm512_load_si512(kIdx[0]), r1);
  const __m512 v0 = _mm512_permutex2var_ps(r0, _mm512_load_si512(kIdx[1]), r1);
  const __m512i lane = _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q.lane)));
  const __m512 hm = _mm512_permutexvar_ps(lane, _mm512_load_ps(a.hm + w));            // h/m of each, 4 lanes
  const __mmask16 moving = _mm512_cmp_ps_mask(hm, _mm512_setzero_ps(), _CMP_NEQ_UQ);  // fixed: stays, at rest
  const __m512 v1 = _mm512_maskz_add_ps(moving, v0, _mm512_mul_ps(hm, f));
  const __m512 x1 = _mm512_mask_add_ps(x0, moving, x0, _mm512_mul_ps(h, kSymplectic ? v1 : v0));
  const __m512 o0 = _mm512_permutex2var_ps(x1, _mm512_load_si512(kIdx[2]), v1);
  const __m512 o1 = _mm512_permutex2var_ps(x1, _mm512_load_si512(kIdx[3]), v1);
  float* out = a.xvOut + 8 * w;
  if (kStream) {  // records are 32-byte aligned
    _mm256_stream_ps(out + i0, _mm512_castps512_ps256(o0));
    _mm256_stream_ps(out + i1, _mm512_extractf32x8_ps(o0, 1));
    _mm256_stream_ps(out + i2, _mm512_castps512_ps256(o1));
    _mm256_stream_ps(out + i3, _mm512_extractf32x8_ps(o1, 1));
  } else {
    _mm256_store_ps(out + i0, _mm512_castps512_ps256(o0));
    _mm256_store_ps(out + i1, _mm512_extractf32x8_ps(o0, 1));
    _mm256_store_ps(out + i2, _mm512_castps512_ps256(o1));
    _mm256_store_ps(out + i3, _mm512_extractf32x8_ps(o1, 1));
  }
  check = _mm512_add_ps(check, _mm512_add_ps(_mm512_sub_ps(x1, x1), _mm512_sub_ps(v1, v1)));
}
#endif

// (1)-(2) for the edges [e, e + lanes): the endpoint records' differences
// into `diff` ([8 kBlock] floats), which loadDifferences de-interleaves.
// 512-bit targets: two edges per subtraction (record pairs side by side,
// edge l's 8 floats at 8 l); narrower: position parts at 4 l, velocity parts
// at 4 (kBlock + l) (one 256-bit subtraction where the target has 8 lanes,
// else per 4 or 1).
HWY_INLINE void fetchDifferences(const float* xv, const std::int32_t* ea, const std::int32_t* eb, std::int64_t lanes,
                                 float* diff) {
#if HWY_MAX_BYTES >= 64
  const hn::FixedTag<float, 16> d16;
  const hn::FixedTag<float, 8> d8;
  for (std::int64_t l = 0; l < lanes; l += 2) {
    const auto pa = hn::Combine(d16, hn::Load(d8, xv + ea[l + 1]), hn::Load(d8, xv + ea[l]));
    const auto pb = hn::Combine(d16, hn::Load(d8, xv + eb[l + 1]), hn::Load(d8, xv + eb[l]));
    hn::Store(hn::Sub(pb, pa), d16, diff + 8 * l);
  }
#elif HWY_MAX_BYTES >= 32
  const hn::FixedTag<float, 8> d8;
  const hn::Half<decltype(d8)> d4;
  for (std::int64_t l = 0; l < lanes; ++l) {
    const auto r = hn::Sub(hn::Load(d8, xv + eb[l]), hn::Load(d8, xv + ea[l]));
    hn::Store(hn::LowerHalf(d4, r), d4, diff + 4 * l);
    hn::Store(hn::UpperHalf(d4, r), d4, diff + 4 * (kBlock + l));
  }
#else
  const D4 d4;
  for (std::int64_t l = 0; l < lanes; ++l) {
    const float *pa = xv + ea[l], *pb = xv + eb[l];
    for (std::size_t o = 0; o < 4; o += hn::Lanes(d4)) {
      hn::Store(hn::Sub(hn::Load(d4, pb + o), hn::Load(d4, pa + o)), d4, diff + 4 * l + o);
      hn::Store(hn::Sub(hn::Load(d4, pb + 4 + o), hn::Load(d4, pa + 4 + o)), d4, diff + 4 * (kBlock + l) + o);
    }
  }
#endif
}

/// Relative positions and velocities of a vector of edges, in x/y/z lanes.
struct Differences {
  VF dx, dy, dz, dvx, dvy, dvz;
};

// De-interleaves what fetchDifferences wrote.
HWY_INLINE Differences loadDifferences(DF df, const float* diff) {
  Differences r;
  VF w0, w1;
#if HWY_MAX_BYTES >= 64
  // Lanes alternate position and velocity parts: records 0-7, then 8-15.
  VF x0, y0, z0, x1, y1, z1;
  hn::LoadInterleaved4(df, diff, x0, y0, z0, w0);
  hn::LoadInterleaved4(df, diff + 4 * hn::Lanes(df), x1, y1, z1, w1);
  r.dx = hn::ConcatEven(df, x1, x0);
  r.dy = hn::ConcatEven(df, y1, y0);
  r.dz = hn::ConcatEven(df, z1, z0);
  r.dvx = hn::ConcatOdd(df, x1, x0);
  r.dvy = hn::ConcatOdd(df, y1, y0);
  r.dvz = hn::ConcatOdd(df, z1, z0);
#else
  hn::LoadInterleaved4(df, diff, r.dx, r.dy, r.dz, w0);
  hn::LoadInterleaved4(df, diff + 4 * kBlock, r.dvx, r.dvy, r.dvz, w1);
#endif
  return r;
}

// AVX-512: fetchDifferences' eight registers of two edges each, transposed
// in registers instead of through memory: 8 two-source permutes give four
// edges' dx, dy, dz, dvx (a) and dvy, dvz (b) per register, 12 block
// shuffles the sixteen edges' components (20 shuffles and no stores, where
// the buffer's round trip took 16 memory operations and 38 shuffles).
#ifdef RHEO_FAST_REGISTER_TRANSPOSE
HWY_INLINE Differences registerDifferences(const float* xv, const std::int32_t* ea, const std::int32_t* eb) {
  const hn::FixedTag<float, 16> d16;
  const hn::FixedTag<float, 8> d8;
  const hn::RebindToSigned<decltype(d16)> di16;
  // Lane j: component {0, 1, 2, 4}[j / 4] (b: {5, 6}) of edge j % 4 of the pair of pairs.
  alignas(64) static constexpr std::int32_t kA[16] = {0, 8, 16, 24, 1, 9, 17, 25, 2, 10, 18, 26, 4, 12, 20, 28};
  alignas(64) static constexpr std::int32_t kB[16] = {5, 13, 21, 29, 6, 14, 22, 30, 5, 13, 21, 29, 6, 14, 22, 30};
  const __m512i ia = hn::Load(di16, kA).raw, ib = hn::Load(di16, kB).raw;
  __m512 a[4], b[4];
#pragma GCC unroll 4
  for (int m = 0; m < 4; ++m) {
    __m512 p[2];
    for (int h = 0; h < 2; ++h) {
      const int l = 4 * m + 2 * h;
      const auto pa = hn::Combine(d16, hn::Load(d8, xv + ea[l + 1]), hn::Load(d8, xv + ea[l]));
      const auto pb = hn::Combine(d16, hn::Load(d8, xv + eb[l + 1]), hn::Load(d8, xv + eb[l]));
      p[h] = hn::Sub(pb, pa).raw;
    }
    a[m] = _mm512_permutex2var_ps(p[0], ia, p[1]);
    b[m] = _mm512_permutex2var_ps(p[0], ib, p[1]);
  }
  // Blocks of four edges: c = dx dy dx dy, e = dz dvx dz dvx, f = dvy dvz dvy dvz (edges 8 n to 8 n + 7).
  __m512 c[2], e[2], f[2];
  for (int n = 0; n < 2; ++n) {
    c[n] = _mm512_shuffle_f32x4(a[2 * n], a[2 * n + 1], _MM_SHUFFLE(1, 0, 1, 0));
    e[n] = _mm512_shuffle_f32x4(a[2 * n], a[2 * n + 1], _MM_SHUFFLE(3, 2, 3, 2));
    f[n] = _mm512_shuffle_f32x4(b[2 * n], b[2 * n + 1], _MM_SHUFFLE(1, 0, 1, 0));
  }
  Differences r;
  r.dx.raw = _mm512_shuffle_f32x4(c[0], c[1], _MM_SHUFFLE(2, 0, 2, 0));
  r.dy.raw = _mm512_shuffle_f32x4(c[0], c[1], _MM_SHUFFLE(3, 1, 3, 1));
  r.dz.raw = _mm512_shuffle_f32x4(e[0], e[1], _MM_SHUFFLE(2, 0, 2, 0));
  r.dvx.raw = _mm512_shuffle_f32x4(e[0], e[1], _MM_SHUFFLE(3, 1, 3, 1));
  r.dvy.raw = _mm512_shuffle_f32x4(f[0], f[1], _MM_SHUFFLE(2, 0, 2, 0));
  r.dvz.raw = _mm512_shuffle_f32x4(f[0], f[1], _MM_SHUFFLE(3, 1, 3, 1));
  return r;
}
#endif

// f e of a vector of edges as (fx, fy, fz, 0) per edge at `out` (64-byte aligned).
HWY_INLINE void storeForces([[maybe_unused]] DF df, VF fx, VF fy, VF fz, float* out) {
#ifdef RHEO_FAST_REGISTER_TRANSPOSE
  // Two block shuffles, then per four edges one two-source permute whose
  // fourth lanes are zeroed by its mask (6 shuffles against 16).
  const hn::RebindToSigned<DF> di;
  alignas(64) static constexpr std::int32_t kIdx[4][16] = {{0, 8, 16, 0, 1, 9, 17, 0, 2, 10, 18, 0, 3, 11, 19, 0},
                                                           {4, 12, 20, 0, 5, 13, 21, 0, 6, 14, 22, 0, 7, 15, 23, 0},
                                                           {0, 8, 24, 0, 1, 9, 25, 0, 2, 10, 26, 0, 3, 11, 27, 0},
                                                           {4, 12, 28, 0, 5, 13, 29, 0, 6, 14, 30, 0, 7, 15, 31, 0}};
  const __m512 lo = _mm512_shuffle_f32x4(fx.raw, fy.raw, _MM_SHUFFLE(1, 0, 1, 0));  // fx 0-7, fy 0-7
  const __m512 hi = _mm512_shuffle_f32x4(fx.raw, fy.raw, _MM_SHUFFLE(3, 2, 3, 2));  // fx 8-15, fy 8-15
#pragma GCC unroll 4
  for (int q = 0; q < 4; ++q) {
    const __m512 v = _mm512_maskz_permutex2var_ps(0x7777, q < 2 ? lo : hi, hn::Load(di, kIdx[q]).raw, fz.raw);
    _mm512_store_ps(out + 16 * q, v);
  }
#else
  hn::StoreInterleaved4(fx, fy, fz, hn::Zero(df), df, out);
#endif
}

// Lanes [0, n) of a vector, n clamped to [0, lanes].
HWY_INLINE MF FirstLanes(DF df, std::int64_t n) { return hn::FirstN(df, n <= 0 ? 0 : static_cast<std::size_t>(n)); }

// The edges of the halo that reach the range (GeneralArgs::haloEdge), a
// vector at a time: their endpoint records, Voigt lengths and rest lengths
// fetched by edge id, the edge law, then each end share added to its end
// vertex's sum in edge order, as the sweep over their start vertices adds
// them (pull: stored at its edge's slot of the ring of forces, where the
// range's vertices take it). The same float operations per lane as the sweep's.
template <bool kPull>
HWY_INLINE void generalHalo(const GeneralArgs& a, const EdgeCoefficients<W>& kConst, VF h) {
  const DF df;
  const D4 d4;
  const std::int64_t lanes = static_cast<std::int64_t>(hn::Lanes(df));
  HWY_ALIGN std::int32_t ea[kBlock], eb[kBlock];
  HWY_ALIGN float lv[kBlock], rest[kBlock], coef[3][kBlock], force[4 * kBlock];
#ifndef RHEO_FAST_REGISTER_TRANSPOSE
  HWY_ALIGN float diff[8 * kBlock];
#endif
  for (std::int64_t e = 0; e < a.haloEdges; e += lanes) {
    const std::int64_t n = std::min(lanes, a.haloEdges - e);
    for (std::int64_t l = 0; l < lanes; ++l) {
      const std::int32_t k = a.haloEdge[l < n ? e + l : e];  // lanes past the end repeat the first edge
      ea[l] = a.ea[k];
      eb[l] = a.eb[k];
      lv[l] = a.lvIn[k];
      rest[l] = a.rest[k];
      if (a.coef[0])
        for (int c = 0; c < 3; ++c) coef[c][l] = a.coef[c][k];
    }
#ifdef RHEO_FAST_REGISTER_TRANSPOSE
    const Differences d = registerDifferences(a.xv, ea, eb);
#else
    fetchDifferences(a.xv, ea, eb, lanes, diff);
    const Differences d = loadDifferences(df, diff);
#endif
    const float* const gathered[3] = {coef[0], coef[1], coef[2]};
    const EdgeCoefficients<W> k = coefficientsAt(df, a.coef[0] ? gathered : a.coef, 0, kConst);
    const EdgeOut out = edgeMath(df, d.dx, d.dy, d.dz, d.dvx, d.dvy, d.dvz, hn::Load(df, lv), hn::Load(df, rest), k, h,
                                 FirstLanes(df, n), a.approxSqrt);
    storeForces(df, out.fx, out.fy, out.fz, force);
    for (std::int64_t l = 0; l < n; ++l) {
      const std::int32_t id = a.haloEdge[e + l];
      float* end = kPull ? a.force + 4 * (id & (a.forceSize - 1)) : a.sum + a.endSlot[id];
      for (std::size_t o = 0; o < 4; o += hn::Lanes(d4)) {
        const auto fk = hn::Load(d4, force + 4 * l + o);
        hn::Store(kPull ? fk : hn::Add(hn::Load(d4, end + o), fk), d4, end + o);
      }
    }
  }
}

// Objects larger than the caches (GeneralArgs::stream): the lines the
// sweep reads kPrefetchEdges edges and kPrefetchVertices vertices ahead of
// the vector at edge e, one line of each per-edge stream (a vector's worth)
// and the start vertices' records, h/m and CSR offsets. Each stream restarts
// the hardware prefetchers at every 4 KiB page, and with ten of them the
// sweep waited on their first lines (1 thread, in one process: 60x60x52
// 17 % faster with these, the 1.18 M-edge gmsh mesh 13 %; objects that stay
// in the caches 2-11 % slower, so they go without; docs/fast-engine.md,
// session 10).
constexpr std::int64_t kPrefetchEdges = 512, kPrefetchVertices = 64;

HWY_INLINE void prefetchStreams(const GeneralArgs& a, std::int64_t e) {
  if (const std::int64_t f = e + kPrefetchEdges; f < a.edges) {
    hwy::Prefetch(a.ea + f);
    hwy::Prefetch(a.eb + f);
    hwy::Prefetch(a.lvIn + f);
    hwy::Prefetch(a.rest + f);
    if (a.endSlot) hwy::Prefetch(a.endSlot + f);
    if (a.coef[0])
      for (const float* c : a.coef) hwy::Prefetch(c + f);
  }
  if (const std::int64_t r = a.ea[e] / 8 + kPrefetchVertices; r + 2 < a.vertices) {
    hwy::Prefetch(a.xv + 8 * r);  // two records per line: the next vector's start vertices are 2-5 of them
    hwy::Prefetch(a.xv + 8 * (r + 2));
    hwy::Prefetch(a.hm + r);
    hwy::Prefetch(a.startBegin + r);
  }
}

// General step of vertices [begin, end): first the halo's edges that reach
// the range (generalHalo) into the sums or the force ring, then vectors of edges in id order
// from the vector holding begin's first edge; per lane the endpoint records
// are loaded and differenced, the block of differences de-interleaved into
// x/y/z lanes, and the forces interleaved back into the thread's force ring.
// After each kGeneralChunk edges, every vertex whose edges are all computed
// is completed (GeneralVertex). The edges of that first vector that start
// below `begin` are computed again (pull: the halo pass's bits at the same
// slots) or unused.
template <bool kSymplectic, bool kStream, bool kPull>
HWY_INLINE bool generalStepT(const GeneralArgs& args, std::int64_t begin, std::int64_t end) {
  const GeneralArgs a = args;  // a local copy: no store below can alias it, so its fields stay in registers
  const DF df;
  const D4 d4;
  const std::int64_t lanes = static_cast<std::int64_t>(hn::Lanes(df));
  const VF h = hn::Set(df, a.h);
  const EdgeCoefficients<W> kConst = coefficients(df, a.coefConst);
  const std::int64_t eOwn = a.startBegin[begin], eEnd = a.startBegin[end];
  if (!kPull) std::memset(a.sum, 0, sizeof(float) * 4 * static_cast<std::size_t>(a.sumSize));
  generalHalo<kPull>(a, kConst, h);
  const float* const xv = a.xv;
  const std::int32_t* const ea = a.ea;
  const std::int32_t* const eb = a.eb;
  const std::uint32_t* const startBegin = a.startBegin;
#ifndef RHEO_FAST_REGISTER_TRANSPOSE
  // Two difference buffers: the records of the next vector are fetched while
  // this one is computed, so its narrow stores have retired before the wide
  // loads read them (a wide load of several narrow stores cannot be forwarded).
  HWY_ALIGN float diff[2][8 * kBlock];
  const auto fetch = [&](std::int64_t e, int buf) { fetchDifferences(xv, ea + e, eb + e, lanes, diff[buf]); };
#endif
  MF bad = hn::FirstN(df, 0);
  auto check = hn::Zero(d4);  // +0 while every integrated value is finite
#ifdef RHEO_FAST_REGISTER_TRANSPOSE
  __m512 checkQuad = _mm512_setzero_ps();  // the same for GeneralQuad
#endif
  std::int64_t w = begin;     // the next vertex to complete
  const std::uint32_t* nextLoaded =
      a.fext ? std::lower_bound(a.loaded, a.loaded + a.loadedCount, static_cast<std::uint32_t>(begin)) : nullptr;
  const std::int64_t eFirst = eOwn / kBlock * kBlock;
#ifndef RHEO_FAST_REGISTER_TRANSPOSE
  if (eFirst < eEnd) fetch(eFirst, 0);
#endif
  for (std::int64_t e = eFirst, cur = 0; e < eEnd;) {
    for (const std::int64_t stop = std::min(eEnd, e + kGeneralChunk); e < stop; e += lanes, cur ^= 1) {
#ifdef RHEO_FAST_REGISTER_TRANSPOSE
      const Differences d = registerDifferences(xv, ea + e, eb + e);
#else
      const Differences d = loadDifferences(df, diff[cur]);
      if (e + lanes < eEnd) fetch(e + lanes, static_cast<int>(cur ^ 1));
#endif
      const MF valid = FirstLanes(df, a.edges - e);
      const MF own = hn::AndNot(FirstLanes(df, eOwn - e), FirstLanes(df, eEnd - e));  // l_v stored by its owner only
      const EdgeCoefficients<W> k = coefficientsAt(df, a.coef, e, kConst);
      const EdgeOut out = edgeMath(df, d.dx, d.dy, d.dz, d.dvx, d.dvy, d.dvz, hn::LoadU(df, a.lvIn + e),
                                   hn::LoadU(df, a.rest + e), k, h, valid, a.approxSqrt);
      const std::int64_t p = e & (a.forceSize - 1);
      storeForces(df, out.fx, out.fy, out.fz, a.force + 4 * p);
      if (p < a.forceMirror)  // mirror the ring's head past its end
        storeForces(df, out.fx, out.fy, out.fz, a.force + 4 * (p + a.forceSize));
      if (kStream && e >= eOwn && e + lanes <= eEnd) {
        hn::Stream(out.lv, df, a.lvOut + e);  // e is a multiple of the lanes, the array 64-byte aligned
      } else {
        hn::BlendedStore(out.lv, own, df, a.lvOut + e);
      }
      bad = hn::Or(bad, hn::And(out.bad, own));
      // The records at the band's far end, which the next vectors' edges reach
      // first: on an irregular mesh they are new lines that only indexed loads
      // touch, and the hardware prefetchers do not fetch them in time (gmsh
      // ellipsoid of 1.18 M edges: 1.8x faster with these on 1 thread). The
      // vector's first start vertex stands for the sweep's position.
      if (const std::int64_t ahead = ea[e] / 8 + a.halo + kBlock; ahead + 6 <= a.vertices)
        for (std::int64_t r = 0; r < 6; r += 2) hwy::Prefetch(xv + 8 * (ahead + r));  // two records per line
      if (kStream) prefetchStreams(a, e);
    }
#ifdef RHEO_FAST_REGISTER_TRANSPOSE
    if (kPull) {  // whole blocks: w stays a multiple of kBlock, as begin is
      for (; w + kBlock <= end && startBegin[w + kBlock] <= e; w += kBlock) {
        if (a.fext && *nextLoaded < w + kBlock) {  // a loaded vertex among them
          for (std::int64_t i = w; i < w + kBlock; ++i)
            GeneralVertex<kSymplectic, kStream, kPull>(a, i, check, nextLoaded);
        } else {
          for (const VertexQuad* q = a.quad + w / 4; q < a.quad + w / 4 + 4; ++q)
            GeneralQuad<kSymplectic, kStream>(a, w, *q, h.raw, checkQuad);
        }
      }
      continue;
    }
#endif
    for (; w < end && startBegin[w + 1] <= e; ++w) GeneralVertex<kSymplectic, kStream, kPull>(a, w, check, nextLoaded);
  }
  for (; w < end; ++w)
    GeneralVertex<kSymplectic, kStream, kPull>(a, w, check, nextLoaded);  // vertices without edges left
  if (kStream) hwy::FlushStream();  // order the streamed stores before the barrier
#ifdef RHEO_FAST_REGISTER_TRANSPOSE
  if (_mm512_cmp_ps_mask(checkQuad, _mm512_setzero_ps(), _CMP_NEQ_UQ) != 0) return true;
#endif
  return !hn::AllFalse(df, bad) || !hn::AllTrue(d4, hn::Eq(check, hn::Zero(d4)));
}

template <bool kPull>
HWY_INLINE bool generalStepP(const GeneralArgs& a, std::int64_t begin, std::int64_t end) {
  if (a.symplectic)
    return a.stream ? generalStepT<true, true, kPull>(a, begin, end) : generalStepT<true, false, kPull>(a, begin, end);
  return a.stream ? generalStepT<false, true, kPull>(a, begin, end) : generalStepT<false, false, kPull>(a, begin, end);
}

HWY_FLATTEN bool GeneralStep(const GeneralArgs& a, std::int64_t begin, std::int64_t end) {
  return a.pull ? generalStepP<true>(a, begin, end) : generalStepP<false>(a, begin, end);
}

const KernelTable* GetTable() {
#ifdef RHEO_FAST_REGISTER_TRANSPOSE
  static const KernelTable table{hwy::TargetName(HWY_TARGET), &LatticeStep, &GeneralStep, true};
#else
  static const KernelTable table{hwy::TargetName(HWY_TARGET), &LatticeStep, &GeneralStep, false};
#endif
  return &table;
}

}  // namespace HWY_NAMESPACE
}  // namespace rheo::fast
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace rheo::fast {

HWY_EXPORT(GetTable);

const KernelTable* kernelTable(const char* target) {
  if (target == nullptr || *target == '\0') return HWY_DYNAMIC_DISPATCH(GetTable)();
  for (const std::int64_t t : hwy::SupportedAndGeneratedTargets()) {
    if (std::strcmp(hwy::TargetName(t), target) != 0) continue;
    // Highway chooses through its supported-target mask; narrow it to the
    // one target for this lookup, then restore the CPU's real set.
    hwy::SetSupportedTargetsForTest(t);
    const KernelTable* table = HWY_DYNAMIC_DISPATCH(GetTable)();
    hwy::SetSupportedTargetsForTest(0);
    return table;
  }
  return nullptr;
}

}  // namespace rheo::fast
#endif
