// The system benches' harness (harness.hpp).
#include "harness.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "rheo/fixed/engine.hpp"

namespace rheo::rtl::bench {

Scenario load(const std::string& file) {
  auto sc = loadScenario(std::string(RHEO_SCENARIO_DIR) + "/" + file);
  EXPECT_TRUE(sc.ok()) << sc.error().message;
  return std::move(*sc);
}

Scenario loadEdited(const std::string& file, const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(std::string(RHEO_SCENARIO_DIR) + "/" + file);
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  for (const auto& [from, to] : edits) {
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << file << ": no " << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
  }
  // One name per process and call: the benches run in parallel.
  static int calls = 0;
  const std::string path = ::testing::TempDir() + "/rheo_rtl_bench_" + std::to_string(::getpid()) + "_" +
                           std::to_string(++calls) + "_" + file;
  std::ofstream(path) << t;
  auto sc = loadScenario(path);
  std::filesystem::remove(path);
  EXPECT_TRUE(sc.ok()) << sc.error().message;
  return std::move(*sc);
}

Scenario pokeScaled(const std::string& force) {
  return loadEdited("poke.toml", {{"total_force = [0.0, 0.0, -270.0]", "total_force = [0.0, 0.0, " + force + "]"}});
}

Outcome compareWithFixed(const Model& model, const fixed::DatapathConfig& config, RtlEngine& r, std::int64_t steps) {
  auto fx = fixed::makeFixedEngine(model, config, fixed::FixedEngineOptions{1, false});
  EXPECT_TRUE(fx.ok()) << (fx ? "" : fx.error().message);
  Outcome o;
  if (!fx) return o;
  auto& f = **fx;
  const std::size_t nm = model.vertexCount(), ne = model.edgeCount();
  std::vector<std::int64_t> x0(nm * 3), u0(ne);
  for (std::size_t i = 0; i < nm; ++i)
    for (int c = 0; c < 3; ++c) x0[3 * i + c] = f.positionWord(i, c);
  for (std::size_t k = 0; k < ne; ++k) u0[k] = f.voigtWord(k);
  for (std::int64_t s = 0; s < steps; ++s) {
    f.advance(1);
    r.advance(1);
    std::uint64_t bad = 0;
    for (std::size_t i = 0; i < nm; ++i) {
      for (int c = 0; c < 3; ++c) {
        const std::int64_t x = f.positionWord(i, c), v = f.velocityWord(i, c);
        bad += x != r.positionWord(i, c) ? 1 : 0;
        bad += v != r.velocityWord(i, c) ? 1 : 0;
        o.words += 2;
        o.maxDeltaX = std::max(o.maxDeltaX, std::abs(x - x0[3 * i + c]));
        o.maxDeltaV = std::max(o.maxDeltaV, std::abs(v));
      }
    }
    for (std::size_t k = 0; k < ne; ++k) {
      const std::int64_t u = f.voigtWord(k);
      bad += u != r.voigtWord(k) ? 1 : 0;
      ++o.words;
      o.maxDeltaU = std::max(o.maxDeltaU, std::abs(u - u0[k]));
    }
    if (bad != 0 && o.firstBadStep < 0) o.firstBadStep = s;
    o.mismatches += bad;
    if (s == 0) o.cycles = r.cyclesLastStep();
    EXPECT_EQ(r.cyclesLastStep(), o.cycles) << "clocks per step vary at step " << s;
  }
  EXPECT_EQ(f.stateHash(), r.stateHash());
  for (std::size_t i = 0; i < nm; ++i)
    for (int c = 0; c < 3; ++c) o.xMoved += x0[3 * i + c] != f.positionWord(i, c) ? 1 : 0;
  return o;
}

}  // namespace rheo::rtl::bench
