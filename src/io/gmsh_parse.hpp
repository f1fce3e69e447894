#pragma once
// The Gmsh reader's parts (internal to src/io; see gmsh_reader.cpp): the
// tokenizer over the file in memory, what the sections hold, and the section
// parsers (gmsh_sections.cpp) for formats 2.2 and 4.1, ASCII and binary.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "rheo/mesh.hpp"

namespace rheo::detail {

/// A parse failure: thrown inside the reader only, turned into readGmsh's Error.
struct ParseError {
  std::string message;
};

inline constexpr int kTriangle = 2;     // 3-node triangle
inline constexpr int kTetrahedron = 4;  // 4-node tetrahedron

/// Nodes per element of the Gmsh element types (reference manual, "MSH file
/// format"); 0 for a type this reader does not know.
int nodesPerElement(int type);

/// Reads values from the whole file held in memory: whitespace-separated
/// tokens (ASCII) or raw little- or big-endian values (binary).
class Cursor {
 public:
  Cursor(std::string path, std::string data) : path_(std::move(path)), data_(std::move(data)) {}

  bool binary = false;      ///< values are raw bytes (set by $MeshFormat)
  bool swap = false;        ///< file endianness differs from this machine's
  int sizeTBytes = 8;       ///< 4.1 binary: bytes of a size_t value
  std::string section;      ///< "$Nodes" etc., named in messages

  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }

  /// "file:line" (ASCII) or "file: byte offset" (binary) of a position.
  std::string where(std::size_t at) const {
    if (binary) return fmt::format("{}: byte {}", path_, at);
    return fmt::format("{}:{}", path_, 1 + std::count(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  }
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw ParseError{printable(fmt::format("{}: {}{}", where(at), section.empty() ? "" : "in " + section + ": ", what))};
  }
  [[noreturn]] void failHere(const std::string& what) const { fail(pos_, what); }
  /// An error about the file as a whole (no line or offset).
  [[noreturn]] void failFile(const std::string& what) const {
    throw ParseError{printable(fmt::format("{}: {}", path_, what))};
  }

  /// Skips whitespace and returns where the next value starts.
  std::size_t here() {
    if (!binary) skipSpace();
    return pos_;
  }
  bool atEnd() {
    skipSpace();
    return pos_ >= data_.size();
  }

  /// The next whitespace-separated token (ASCII, also the section markers of binary files).
  std::string_view token(std::string_view what) {
    skipSpace();
    if (pos_ >= data_.size()) failHere(fmt::format("file ends where {} was expected (truncated?)", what));
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !isSpace(data_[pos_])) ++pos_;
    tokenAt_ = start;
    return std::string_view(data_).substr(start, pos_ - start);
  }
  void expect(std::string_view marker) {
    const std::string_view t = token(marker);
    if (t != marker) fail(tokenAt_, fmt::format("expected {}, found '{}'", marker, clip(t)));
  }
  /// Moves past the end of the current line.
  void skipLine() {
    const std::size_t nl = data_.find('\n', pos_);
    pos_ = nl == std::string::npos ? data_.size() : nl + 1;
  }
  /// Consumes the line end that precedes binary data.
  void endHeaderLine() {
    while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\r')) ++pos_;
    if (pos_ >= data_.size() || data_[pos_] != '\n') failHere("expected a line end before binary data");
    ++pos_;
  }
  /// Moves past "$End<name>" at the start of a line.
  void skipSection(std::string_view name, std::size_t start) {
    const std::string marker = fmt::format("\n$End{}", name);
    const std::size_t at = data_.find(marker, pos_);
    if (at == std::string::npos) fail(start, fmt::format("section ${} has no $End{} (truncated?)", name, name));
    pos_ = at + marker.size();
  }

  /// An ASCII unsigned integer, also inside binary files (header counts).
  std::uint64_t asciiSize(std::string_view what) { return parseToken<std::uint64_t>(what); }
  std::int64_t asciiInt(std::string_view what) { return parseToken<std::int64_t>(what); }

  /// A size_t of format 4.1 (binary: sizeTBytes bytes).
  std::uint64_t size(std::string_view what) {
    if (!binary) return asciiSize(what);
    if (sizeTBytes == 4) return raw<std::uint32_t>(what);
    return raw<std::uint64_t>(what);
  }
  /// An int (binary: 4 bytes).
  std::int64_t integer(std::string_view what) {
    return binary ? raw<std::int32_t>(what) : asciiInt(what);
  }
  /// A double (binary: 8 bytes).
  double real(std::string_view what) { return binary ? raw<double>(what) : parseToken<double>(what); }

  /// A raw binary value of type T, byte-swapped when the file's endianness differs.
  template <class T>
  T raw(std::string_view what) {
    if (remaining() < sizeof(T)) failHere(fmt::format("file ends where {} was expected (truncated?)", what));
    std::array<char, sizeof(T)> bytes{};
    std::memcpy(bytes.data(), data_.data() + pos_, sizeof(T));
    if (swap) std::reverse(bytes.begin(), bytes.end());
    T value{};
    std::memcpy(&value, bytes.data(), sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  void skipBytes(std::size_t n, std::string_view what) {
    if (remaining() < n) failHere(fmt::format("file ends where {} was expected (truncated?)", what));
    pos_ += n;
  }

  /// At most 40 bytes of a token for a message, control and non-ASCII bytes
  /// as \xNN (a terminal must not receive raw bytes of a corrupt file).
  static std::string clip(std::string_view t) {
    std::string out;
    for (const char ch : t.substr(0, 40)) {
      const auto u = static_cast<unsigned char>(ch);
      out += u >= 0x20 && u < 0x7f ? std::string(1, ch) : fmt::format("\\x{:02x}", u);
    }
    return t.size() > 40 ? out + "..." : out;
  }
  /// `text` with control bytes as \xNN: every message goes through it.
  static std::string printable(std::string_view text) {
    std::string out;
    for (const char ch : text) {
      const auto u = static_cast<unsigned char>(ch);
      out += u >= 0x20 && u != 0x7f ? std::string(1, ch) : fmt::format("\\x{:02x}", u);
    }
    return out;
  }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  void skipSpace() {
    while (pos_ < data_.size() && isSpace(data_[pos_])) ++pos_;
  }
  template <class T>
  T parseToken(std::string_view what) {
    std::string_view t = token(what);
    if constexpr (std::is_floating_point_v<T>) {
      if (t.size() > 1 && t[0] == '+') t.remove_prefix(1);
    }
    T value{};
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size()) {
      fail(tokenAt_, fmt::format("expected {}, found '{}'", what, clip(t)));
    }
    return value;
  }

  std::string path_;
  std::string data_;
  std::size_t pos_ = 0;
  std::size_t tokenAt_ = 0;
};

/// A kept element as read: node tags, element tag and where it starts.
struct RawCell {
  std::array<std::uint64_t, 4> nodes{};
  std::uint64_t tag = 0;
  std::size_t at = 0;
};

/// What the sections hold, in file order.
struct Parsed {
  int version = 0;                                   ///< 22 or 41
  std::vector<Vec3> positions;                       ///< [nodes in file]
  std::vector<std::uint64_t> nodeTag;                ///< [nodes in file]
  std::vector<std::size_t> nodeAt;                   ///< [nodes in file] where the coordinates start
  std::unordered_map<std::uint64_t, std::uint32_t> index;  ///< node tag -> file index
  std::vector<RawCell> tets, triangles;
  std::set<int> skippedTypes;
  bool sawNodes = false, sawElements = false;
};

/// Reads $MeshFormat and every section after it into p (unknown sections are skipped).
void readMeshFormat(Cursor& c, Parsed& p);
void readSections(Cursor& c, Parsed& p);

}  // namespace rheo::detail
