#pragma once
// The plan of the fixed engine: every store of the datapath with its
// alignment, built once from the configuration and the constants, and the
// plan of the paper's default formats whose stores are compile-time
// constants. Internal to src/fixed.
#include <cstdint>
#include <type_traits>

#include "fixed/kernel.hpp"
#include "rheo/fixed/datapath.hpp"
#include "rheo/fixed/operators.hpp"

namespace rheo::fixed::detail {

/// Every store of the datapath with its alignment, built once.
struct Plan {
  Store xrel, vrel, lensq, e, dl, au, bdl, dlv, slip, f, fe, du, u;
  Store faccR, faccS, fsum, acc, dv, dx, v, x, uq, vq;
  SqrtOperator sqrt;
  ReciprocalOperator recip;
  Align dlvSum, slipSum, uSum, faccFe, fsumRS, fsumExt, vSum, xSum;
  std::int64_t cA = 0, cB = 0, cC2 = 0, cHt = 0, cMinv = 0, cH = 0;

  Plan(const DatapathConfig& c, const Constants& k) {
    const auto fmt = [&c](Reg r) { return c.format(r); };
    const auto st = [&](Reg r, int fin) { return Store::make(fmt(r), fin, r); };
    xrel = st(Reg::Xrel, fmt(Reg::X).frac);
    vrel = st(Reg::Vrel, fmt(Reg::V).frac);
    lensq = st(Reg::Lensq, 2 * fmt(Reg::Xrel).frac);
    sqrt = SqrtOperator::make(fmt(Reg::Lensq), fmt(Reg::Len));
    recip = ReciprocalOperator::make(fmt(Reg::Len), fmt(Reg::Linv));
    e = st(Reg::E, fmt(Reg::Linv).frac + fmt(Reg::Xrel).frac);
    dl = st(Reg::Dl, fmt(Reg::E).frac + fmt(Reg::Vrel).frac);
    uq = st(Reg::Uq, fmt(Reg::U).frac);
    au = st(Reg::Au, fmt(Reg::Uq).frac + k[Const::A].w);
    bdl = st(Reg::Bdl, fmt(Reg::Dl).frac + k[Const::B].w);
    dlvSum = Align::of(fmt(Reg::Au), fmt(Reg::Bdl));
    dlv = st(Reg::Dlv, dlvSum.frac);
    slipSum = Align::of(fmt(Reg::Dl), fmt(Reg::Dlv));
    slip = st(Reg::Slip, slipSum.frac);
    f = st(Reg::F, fmt(Reg::Slip).frac + k[Const::C2].w);
    fe = st(Reg::Fe, fmt(Reg::F).frac + fmt(Reg::E).frac);
    du = st(Reg::Du, fmt(Reg::Dlv).frac + k[Const::HTem].w);
    uSum = Align::of(fmt(Reg::U), fmt(Reg::Du));
    u = st(Reg::U, uSum.frac);
    faccFe = Align::of(fmt(Reg::Facc), fmt(Reg::Fe));
    faccR = st(Reg::Facc, faccFe.frac);
    faccS = faccR;
    fsumRS = Align::of(fmt(Reg::Facc), fmt(Reg::Facc));
    fsumExt = Align::of(Format{fmt(Reg::Facc).width + 1, fmt(Reg::Facc).frac}, fmt(Reg::Fext));
    fsum = st(Reg::Fsum, fsumExt.frac);
    acc = st(Reg::Acc, fmt(Reg::Fsum).frac + k[Const::Minv].w);
    dv = st(Reg::Dv, fmt(Reg::Acc).frac + k[Const::H].w);
    vq = st(Reg::Vq, fmt(Reg::V).frac);
    dx = st(Reg::Dx, fmt(Reg::Vq).frac + k[Const::H].w);
    vSum = Align::of(fmt(Reg::V), fmt(Reg::Dv));
    v = st(Reg::V, vSum.frac);
    xSum = Align::of(fmt(Reg::X), fmt(Reg::Dx));
    x = st(Reg::X, xSum.frac);
    cA = k[Const::A].raw;
    cB = k[Const::B].raw;
    cC2 = k[Const::C2].raw;
    cHt = k[Const::HTem].raw;
    cMinv = k[Const::Minv].raw;
    cH = k[Const::H].raw;
  }
};

// The divider ROM's entries: the quotient word (at most 32 bits) in the low
// 32 bits, 1 in bit 32 when the division overflowed.
inline std::int64_t recipLookup(const std::int64_t* lut, std::int64_t len, bool& overflowed) {
  const std::int64_t entry = lut[len];
  overflowed = (entry >> 32) != 0;
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(entry & 0xFFFFFFFF));
}

/// A store whose shift and width are compile-time constants (the default
/// Q7.8 formats): the same words as Store with the given values.
template <int Shift, int Width>
struct StaticStore {
  Reg reg = Reg::X;
  Format f;
  static bool matches(const Store& s) { return s.shift == Shift && s.up == 0 && s.unused == 64 - Width; }
  template <int RM, int OM, bool Profile>
  [[gnu::always_inline]] std::int64_t put(std::int64_t raw, Counters& c) const {
    static_assert(RM >= 0 && OM >= 0 && !Profile, "static stores serve the fast path only");
    std::int64_t q = raw;
    if constexpr (Shift > 0) {
      if constexpr (RM == static_cast<int>(Rounding::HalfUp)) q = (raw + (std::int64_t{1} << (Shift - 1))) >> Shift;
      else q = roundShift(raw, Shift, static_cast<Rounding>(RM));
    }
    constexpr int kUnused = 64 - Width;
    const std::int64_t wrapped = static_cast<std::int64_t>(static_cast<std::uint64_t>(q) << kUnused) >> kUnused;
    if (wrapped != q) [[unlikely]] {
      ++c.overflows[static_cast<int>(reg)];
      if constexpr (OM == static_cast<int>(Overflow::Saturate)) return q < 0 ? f.minRaw() : f.maxRaw();
      return wrapped;
    }
    return q;
  }
};

/// The plan of the paper's default formats (Q7.8 words, 32-bit lensq): every
/// store whose shift does not depend on the model's constants is static.
struct PaperPlan : Plan {
  StaticStore<0, 16> xrel, vrel, uq, dlv, slip, u, faccR, faccS, fsum, vq, v, x;
  StaticStore<0, 32> lensq;
  StaticStore<8, 16> e, dl, fe, au, bdl, f, du;  // au..du: TEM constants plain (w = 8)

  explicit PaperPlan(const Plan& p) : Plan(p) {
    const auto copy = [](auto& dst, const Store& src) {
      dst.reg = src.reg;
      dst.f = src.f;
      return std::remove_reference_t<decltype(dst)>::matches(src);
    };
    ok = copy(xrel, p.xrel) && copy(vrel, p.vrel) && copy(uq, p.uq) && copy(dlv, p.dlv) && copy(slip, p.slip) &&
         copy(u, p.u) && copy(faccR, p.faccR) && copy(faccS, p.faccS) && copy(fsum, p.fsum) && copy(vq, p.vq) &&
         copy(v, p.v) && copy(x, p.x) && copy(lensq, p.lensq) && copy(e, p.e) && copy(dl, p.dl) && copy(fe, p.fe) &&
         copy(au, p.au) && copy(bdl, p.bdl) && copy(f, p.f) && copy(du, p.du);
  }
  bool ok = false;  ///< every static store matches the runtime plan
};

}  // namespace rheo::fixed::detail
