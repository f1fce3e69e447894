// Trace writer of the fixed engine (docs/trace-format.md).
#include "fixed/trace.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

namespace rheo::fixed::detail {

std::string hexWord(std::int64_t raw, const Format& f) {
  const int digits = (f.width + 3) / 4;
  const std::uint64_t mask = f.width >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << f.width) - 1);
  return fmt::format("{:0{}x}", static_cast<std::uint64_t>(raw) & mask, digits);
}

Result<std::unique_ptr<TraceWriter>> TraceWriter::open(const std::string& path, const DatapathConfig& config,
                                                       const std::vector<std::string>& header) {
  const std::string tmp = path + ".tmp";
  std::FILE* file = std::fopen(tmp.c_str(), "w");
  if (file == nullptr) return Error{"fixed.trace: cannot write " + tmp + ": " + std::strerror(errno)};
  std::unique_ptr<TraceWriter> w(new TraceWriter(file, path, config));
  for (const std::string& h : header) w->line(h);
  return w;
}

TraceWriter::~TraceWriter() {
  const bool ok = std::fflush(file_) == 0 && std::ferror(file_) == 0;
  std::fclose(file_);
  std::error_code ec;
  if (ok) std::filesystem::rename(path_ + ".tmp", path_, ec);
  if (!ok || ec) std::fprintf(stderr, "rheo: fixed.trace: could not complete %s\n", path_.c_str());
}

void TraceWriter::words(const char* name, std::size_t id, const std::int64_t* w, int count, const Format& f) {
  std::string s = fmt::format("{} {}", name, id);
  for (int i = 0; i < count; ++i) {
    s += ' ';
    s += hexWord(w[i], f);
  }
  line(s);
}

void TraceWriter::words(const char* name, std::size_t id, const std::int64_t* w, const Reg* regs, int count) {
  std::string s = fmt::format("{} {}", name, id);
  for (int i = 0; i < count; ++i) {
    s += ' ';
    s += hexWord(w[i], config_.format(regs[i]));
  }
  line(s);
}

void TraceWriter::line(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), file_);
  std::fputc('\n', file_);
}

}  // namespace rheo::fixed::detail
