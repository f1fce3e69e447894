// libFuzzer target: `rheo fit`'s CSV reader (readFitCsv) on arbitrary bytes,
// written to a file of this process because the reader takes a path. What it
// accepts must keep the reader's promise (rheo/fit.hpp): one value per column
// per row, finite numbers, t >= 0 and increasing.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rheo/fit.hpp"

namespace {

bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/rheo_fuzz_fit_" + std::to_string(::getpid()) + ".csv";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  const auto d = rheo::readFitCsv(path);
  if (!d.ok()) return 0;
  const std::size_t n = d->t.size();
  const bool columns = d->force.size() == n || d->displacement.size() == n;
  const bool lengths = (d->force.empty() || d->force.size() == n) &&
                       (d->displacement.empty() || d->displacement.size() == n);
  bool increasing = n == 0 || d->t.front() >= 0;
  for (std::size_t i = 1; i < n; ++i) increasing = increasing && d->t[i] > d->t[i - 1];
  if (!columns || !lengths || !increasing || !finite(d->t) || !finite(d->force) || !finite(d->displacement))
    std::abort();  // the reader accepted what it promises to refuse
  return 0;
}
