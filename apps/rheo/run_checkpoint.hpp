#pragma once
// `rheo run --checkpoint FILE --checkpoint-every N` and `rheo run --resume
// FILE`: the run's arguments stored in a checkpoint and read back from it.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cli_common.hpp"
#include "rheo/checkpoint.hpp"

namespace rheo::cli {

/// The checkpoint options of `rheo run`.
struct CheckpointArgs {
  std::string path;          ///< --checkpoint FILE
  std::int64_t every = 0;    ///< --checkpoint-every N (steps)
  std::string resume;        ///< --resume FILE
};

/// Adds --checkpoint, --checkpoint-every and --resume to `rheo run`.
void addCheckpointOptions(CLI::App* cmd, CheckpointArgs& args);

/// Checks the options together (--checkpoint-every needs --checkpoint and
/// N > 0; --resume takes no other option) before anything runs.
Status checkCheckpointOptions(const CLI::App& cmd, const CheckpointArgs& args);

/// The run's arguments as a checkpoint stores them (paths made absolute,
/// plus a hash of the scenario's text).
std::vector<std::pair<std::string, std::string>> storedArguments(const RunArgs& run, const CheckpointArgs& ck);

/// The arguments of the run a checkpoint continues; an Error when they are
/// malformed or the scenario file's text changed since.
Result<std::pair<RunArgs, CheckpointArgs>> argumentsOf(const Checkpoint& checkpoint, const std::string& origin);

}  // namespace rheo::cli
