// Guards of the step loop (guards.hpp).
#include "run/guards.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <regex>

#include "rheo/output.hpp"

namespace rheo::detail {

namespace fs = std::filesystem;

Status prepareOutputDirectory(const std::string& directory, const Scenario& scenario) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    return Error{directory + ": cannot create output directory (" + (ec ? ec.message() : "not a directory") + ")"};
  static const std::regex kTemporary(R"(.*\.tmp\.[0-9]+\.[0-9]+)");
  const std::string series = scenario.name + ".pvd";
  bool ours = false;
  std::string foreign;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory, ec)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, kTemporary)) {
      fs::remove(entry.path(), ec);  // left by a killed run: never a complete file
      continue;
    }
    if (name == series || name == series + PvdSeries::kSetAsideSuffix) ours = true;  // RunRecorder::open
    else if (entry.is_directory(ec)) continue;  // another run's own --out below this one
    else if (name != "metrics.csv" && name != "tools.csv" && foreign.empty()) foreign = name;
  }
  if (ec) return Error{directory + ": cannot list output directory (" + ec.message() + ")"};
  if (!ours && !foreign.empty())
    return Error{directory + ": output directory holds other files (" + foreign + ") and no " + series +
                 "; give --out a new or empty folder, or this scenario's earlier output"};
  return okStatus();
}

std::optional<BlowUp> SlicedAdvance::operator()(Engine& engine, std::int64_t n, const std::atomic<bool>* stop,
                                                double& seconds) {
  constexpr double kSliceSeconds = 0.02;
  std::int64_t done = 0;
  while (done < n && !(stop != nullptr && stop->load())) {
    const std::int64_t k = std::min(slice_, n - done);
    const auto t0 = std::chrono::steady_clock::now();
    auto blowUp = engine.advance(k);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    seconds += took;
    done += k;
    if (blowUp) return blowUp;
    if (k == slice_ && took < kSliceSeconds / 2) slice_ = std::min<std::int64_t>(slice_ * 2, std::int64_t{1} << 40);
    else if (took > 2 * kSliceSeconds && slice_ > 1) slice_ /= 2;
  }
  return std::nullopt;
}

}  // namespace rheo::detail
