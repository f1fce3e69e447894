#pragma once
// The trace writer of the fixed engine: every stored word of every step as
// text (docs/trace-format.md). Written to PATH.tmp and renamed to PATH when
// the engine is destroyed, so a trace on disk is always complete.
#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "rheo/fixed/datapath.hpp"
#include "rheo/result.hpp"

namespace rheo::fixed::detail {

/// Registers of one edge in TEM order, as traced (23 words).
struct TemRecord {
  std::array<std::int64_t, 3> xrel, vrel;
  std::int64_t lensq, len, linv;
  std::array<std::int64_t, 3> e;
  std::int64_t dl, uq, au, bdl, dlv, slip, f;
  std::array<std::int64_t, 3> fe;
  std::int64_t du;
};

/// Registers of one vertex in MPM order (15 words).
struct MpmRecord {
  std::array<std::int64_t, 3> fsum, acc, dv, vq, dx;
};

static_assert(sizeof(TemRecord) == 23 * sizeof(std::int64_t) && sizeof(MpmRecord) == 15 * sizeof(std::int64_t));

class TraceWriter {
 public:
  static Result<std::unique_ptr<TraceWriter>> open(const std::string& path, const DatapathConfig& config,
                                                   const std::vector<std::string>& header);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  /// "name id w0 w1 ..." with each word in hex of its register's width.
  void words(const char* name, std::size_t id, const std::int64_t* w, int count, const Format& f);
  void words(const char* name, std::size_t id, const std::int64_t* w, const Reg* regs, int count);
  void line(const std::string& text);
  const DatapathConfig& config() const { return config_; }

 private:
  TraceWriter(std::FILE* file, std::string path, const DatapathConfig& config)
      : file_(file), path_(std::move(path)), config_(config) {}
  std::FILE* file_;
  std::string path_;
  DatapathConfig config_;
};

/// A word of format f as ceil(width/4) hex digits of its two's complement bits.
std::string hexWord(std::int64_t raw, const Format& f);

}  // namespace rheo::fixed::detail
