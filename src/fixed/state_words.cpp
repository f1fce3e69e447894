// The F_ext words of the load schedule (rheo/fixed/state_words.hpp).
#include "rheo/fixed/state_words.hpp"

namespace rheo::fixed {

std::vector<Words3> externalForceWords(const Model& model, const DatapathConfig& config, double t,
                                       std::uint64_t* overflows) {
  std::vector<Vec3> sum(model.vertexCount(), Vec3{});
  accumulateLoads(model, t, sum);
  const double r2 = config.r * config.r;
  std::vector<Words3> words(model.vertexCount());
  std::uint64_t ovfs = 0;
  for (std::size_t i = 0; i < words.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      bool ovf = false;
      words[i][c] = fromDouble(sum[i][c] * r2, config.format(Reg::Fext), config.inputRounding, ovf);
      ovfs += ovf ? 1 : 0;
    }
  }
  if (overflows != nullptr) *overflows = ovfs;
  return words;
}

}  // namespace rheo::fixed
