#pragma once
/// \file
/// Checkpoints of a run (`rheo run --checkpoint FILE --checkpoint-every N`,
/// `rheo run --resume FILE`): the engine's native state words, where the
/// outputs stood and the run's own arguments, in a versioned binary file
/// with a checksum, written atomically. Layout in docs/reliability.md.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rheo/model.hpp"
#include "rheo/result.hpp"

namespace rheo {

/// The format version this build writes and reads.
inline constexpr std::uint32_t kCheckpointVersion = 1;

/// Where a run's outputs stood when the checkpoint was taken; a resumed run
/// cuts its files back to these sizes and continues them.
struct OutputMark {
  std::uint64_t frames = 0;        ///< frames recorded (index lines, CSV rows)
  std::uint64_t pvdBytes = 0;      ///< size of the .pvd (0: no series)
  std::uint64_t metricsBytes = 0;  ///< size of metrics.csv (0: none)
  std::uint64_t toolsBytes = 0;    ///< size of tools.csv (0: none)
  friend bool operator==(const OutputMark&, const OutputMark&) = default;
};

/// One checkpoint.
struct Checkpoint {
  std::string engine;                 ///< registry name of the engine that wrote it
  std::int64_t step = 0;              ///< n of the saved state
  std::int64_t stepsRequested = 0;    ///< length of the whole run
  std::uint64_t modelHash = 0;        ///< modelFingerprint() of the run's model
  /// The run's arguments as the command line gave them (key, value), so that
  /// `--resume` needs nothing else; the runner stores them unread.
  std::vector<std::pair<std::string, std::string>> run;
  OutputMark output;
  std::vector<std::uint64_t> words;   ///< Engine::nativeState()
  friend bool operator==(const Checkpoint&, const Checkpoint&) = default;
};

/// The file's bytes: magic, version, payload length, payload, checksum.
std::string encodeCheckpoint(const Checkpoint& checkpoint);

/// Parses a checkpoint; an Error starting with `origin` for a file that is
/// not a checkpoint, has another format version, is truncated, fails its
/// checksum or is malformed inside.
Result<Checkpoint> decodeCheckpoint(std::string_view bytes, const std::string& origin);

/// Writes a checkpoint atomically (temporary file, fsync, rename).
Status writeCheckpoint(const std::string& path, const Checkpoint& checkpoint);

/// Reads and decodes a checkpoint file.
Result<Checkpoint> readCheckpoint(const std::string& path);

/// FNV-1a over everything of a model the engines read: positions, edges,
/// masses, materials, rest lengths, fixed vertices, loads, step, integrator.
std::uint64_t modelFingerprint(const Model& model);

}  // namespace rheo
