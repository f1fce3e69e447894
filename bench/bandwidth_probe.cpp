// A STREAM-like memory bandwidth probe (after McCalpin's STREAM, written
// anew): copy a[i] = b[i] and triad a[i] = b[i] + s c[i] over float arrays
// far larger than the caches, on 1..T threads (each thread a contiguous
// share), best of R repetitions. Bytes are counted as STREAM counts them
// (copy 8 B, triad 12 B per element: reads plus writes, no write-allocate);
// with the read-for-ownership of each written line the memory traffic is
// 12 and 16 B. The figure the fast engine's large objects are held against
// (docs/fast-engine.md). It also estimates the core clock from a chain of
// dependent integer additions (one cycle each on x86-64; this VM exposes no
// cycle counter), to turn step times into cycles per edge, and times
// AVX-512 gathers of 16 floats from an L1-resident table (the cost of a
// vector of indexed loads, against which the fast engine's general path
// weighs gathers) and the exact 1/sqrt of its edge law (vsqrtps + vdivps on
// 16 floats, 8 independent chains: the throughput the kernels see).
//   bandwidth_probe [--mb MB_PER_ARRAY] [--threads T] [--reps R] [--json FILE]
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace {

struct Options {
  std::size_t mb = 128;  ///< per array
  int threads = 2;
  int reps = 10;
  std::string json;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return false;
    const char* v = argv[++i];
    if (a == "--mb") o.mb = std::strtoul(v, nullptr, 10);
    else if (a == "--threads") o.threads = std::atoi(v);
    else if (a == "--reps") o.reps = std::atoi(v);
    else if (a == "--json") o.json = v;
    else return false;
  }
  return o.mb >= 1 && o.threads >= 1 && o.reps >= 1;
}

/// Runs kernel(begin, end) on `threads` threads over [0, n); seconds taken.
template <class Kernel>
double timed(std::size_t n, int threads, Kernel kernel) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(kernel, n * t / threads, n * (t + 1) / threads);
  kernel(0, n / threads);
  for (auto& th : pool) th.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Core clock in GHz, best of `reps`: 2^22 dependent 64-bit additions (1
/// cycle of latency each, about a millisecond, short enough for some tries
/// to run without being descheduled on a shared machine), timed; 0 where
/// not x86-64.
double clockGhz(int reps) {
#if defined(__x86_64__)
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    std::uint64_t x = 0, loops = std::uint64_t{1} << 16;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t i = 0; i < loops; ++i)  // 64 dependent adds per iteration; the loop runs beside them
      asm volatile(".rept 64\n\tadd $1, %0\n\t.endr" : "+r"(x));
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (x != loops * 64) return 0;
  }
  return static_cast<double>(std::uint64_t{1} << 22) / best / 1e9;
#else
  (void)reps;
  return 0;
#endif
}

#if defined(__x86_64__)
/// 16-float gathers from a 4 KB table, 4 independent chains; nanoseconds
/// per gather, best of `reps` tries of 2^16 gathers.
__attribute__((target("avx512f"))) double gatherNs(int reps) {
  alignas(64) float table[1024];
  alignas(64) std::int32_t index[16 * 64];
  for (int i = 0; i < 1024; ++i) table[i] = static_cast<float>(i & 7);
  for (int i = 0; i < 16 * 64; ++i) index[i] = (i * 389 + 17) & 1023;  // scattered over the table's 64 lines
  double best = 1e30;
  float total = 0;
  for (int r = 0; r < reps; ++r) {
    __m512 acc[4] = {_mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps()};
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < (1 << 14); ++i)
      for (int c = 0; c < 4; ++c) {
        const __m512i idx = _mm512_load_si512(index + 16 * ((i * 4 + c) & 63));
        acc[c] = _mm512_add_ps(acc[c], _mm512_i32gather_ps(idx, table, 4));
      }
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    for (const __m512 a : acc) total += _mm512_reduce_add_ps(a);
  }
  if (total < 0) return 0;  // keeps the sums alive
  return best / (1 << 16) * 1e9;
}

/// Nanoseconds per 1 / sqrt(x) on 16 floats (exact square root, then exact
/// division), best of `reps` tries of 2^16.
__attribute__((target("avx512f"))) double invSqrtNs(int reps) {
  double best = 1e30;
  float total = 0;
  const __m512 one = _mm512_set1_ps(1.0f);
  for (int r = 0; r < reps; ++r) {
    __m512 a[8];
    for (int c = 0; c < 8; ++c) a[c] = _mm512_set1_ps(1.5f + static_cast<float>(c));
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < (1 << 13); ++i)
      for (int c = 0; c < 8; ++c) a[c] = _mm512_div_ps(one, _mm512_sqrt_ps(a[c]));
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    for (const __m512 x : a) total += _mm512_reduce_add_ps(x);
  }
  if (total < 0) return 0;  // keeps the values alive
  return best / (1 << 16) * 1e9;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: bandwidth_probe [--mb MB_PER_ARRAY] [--threads T] [--reps R] [--json FILE]\n");
    return 2;
  }
  const std::size_t n = o.mb * 1024 * 1024 / sizeof(float);
  std::vector<float> a(n, 0.0f), b(n, 1.0f), c(n, 2.0f);  // touched once: pages mapped before timing
  const float s = 3.0f;
  std::string rows;
  std::printf("bandwidth_probe: 3 arrays of %zu MB, best of %d\n%-6s %7s %12s %22s\n", o.mb, o.reps, "kernel",
              "threads", "GB/s", "GB/s with RFO");
  for (int threads = 1; threads <= o.threads; ++threads) {
    for (const bool triad : {false, true}) {
      double best = 1e30;
      for (int r = 0; r < o.reps; ++r)
        best = std::min(best, timed(n, threads, [&](std::size_t i0, std::size_t i1) {
          if (triad) {
            for (std::size_t i = i0; i < i1; ++i) a[i] = b[i] + s * c[i];
          } else {
            for (std::size_t i = i0; i < i1; ++i) a[i] = b[i];
          }
        }));
      const double bytes = static_cast<double>(n) * sizeof(float) * (triad ? 3 : 2);
      const double rfo = static_cast<double>(n) * sizeof(float) * (triad ? 4 : 3);
      const char* name = triad ? "triad" : "copy";
      std::printf("%-6s %7d %12.1f %22.1f\n", name, threads, bytes / best / 1e9, rfo / best / 1e9);
      rows += std::string(rows.empty() ? "" : ",\n") + "    {\"kernel\": \"" + name + "\", \"threads\": " +
              std::to_string(threads) + ", \"gb_per_s\": " + std::to_string(bytes / best / 1e9) +
              ", \"gb_per_s_with_rfo\": " + std::to_string(rfo / best / 1e9) + "}";
    }
  }
  if (a[n / 2] != b[n / 2] + s * c[n / 2]) return 1;  // the last kernel ran (and is not optimised away)
  const double ghz = clockGhz(200 * o.reps);
  std::printf("clock  %7d %12.2f GHz (dependent additions)\n", 1, ghz);
  double gather = 0, invSqrt = 0;
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx512f")) {
    gather = gatherNs(20 * o.reps);
    invSqrt = invSqrtNs(20 * o.reps);
  }
#endif
  if (gather > 0) {
    std::printf("gather %7d %12.2f ns = %.1f cycles per 16-float AVX-512 gather (L1)\n", 1, gather, gather * ghz);
    std::printf("1/sqrt %7d %12.2f ns = %.1f cycles per 16-float sqrt + division\n", 1, invSqrt, invSqrt * ghz);
  }
  if (!o.json.empty()) {
    std::ofstream out(o.json);
    out << "{\n  \"mb_per_array\": " << o.mb << ",\n  \"reps\": " << o.reps << ",\n  \"clock_ghz\": " << ghz
        << ",\n  \"gather16_ns\": " << gather << ",\n  \"inv_sqrt16_ns\": " << invSqrt << ",\n  \"results\": [\n"
        << rows << "\n  ]\n}\n";
    if (!out) {
      std::fprintf(stderr, "bandwidth_probe: cannot write '%s'\n", o.json.c_str());
      return 2;
    }
  }
  return 0;
}
