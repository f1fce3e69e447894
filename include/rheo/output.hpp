#pragma once
/// \file
/// Run outputs: ParaView time series (.vtu frames + .pvd index), per-frame
/// metrics CSV, final-state CSV. Every file is written to a temporary name
/// and renamed, so a failed or interrupted run never leaves a half-written file.

#include <cstdint>
#include <string>
#include <vector>

#include "rheo/model.hpp"
#include "rheo/result.hpp"

namespace rheo {

/// Writes `content` to `path` through `path.tmp` + rename.
Status writeFileAtomic(const std::string& path, const std::string& content);

/// Per-frame figures of a state, SI.
struct FrameMetrics {
  double time = 0.0;              ///< s
  double meanDisplacement = 0.0;  ///< m, mean |x - x_rest| over vertices
  double maxDisplacement = 0.0;   ///< m
  double kineticEnergy = 0.0;     ///< J, sum 1/2 m |v|^2
  double maxEdgeStrain = 0.0;     ///< |l - L| / L, largest over edges
};
FrameMetrics computeMetrics(const Model& model, const State& state);

/// One VTK XML UnstructuredGrid file for a state: points at x, the edges as
/// VTK_LINE cells; point data "displacement" and "velocity" (3 components),
/// cell data "voigt_extension" (l_v - L) and "damper_extension" (l - l_v).
/// Data are inline base64 (readable by ParaView, VTK and meshio).
std::string vtuText(const Model& model, const State& state);

/// The ParaView parallel header (.pvtu) of one frame written as pieces by
/// vtuText (same arrays), one file name per piece, relative to the .pvtu.
std::string pvtuText(const std::vector<std::string>& pieceFiles);

/// A ParaView series in a directory: frames frame_000000.vtu ... and an index
/// `<name>.pvd` rewritten (atomically) after every frame, so it always lists
/// exactly the frames that are complete.
class PvdSeries {
 public:
  PvdSeries(std::string directory, std::string name);
  /// Writes a frame at time t and updates the index.
  Status addFrame(double time, const Model& model, const State& state);
  /// Lists a frame file written by the caller (a .pvtu and its pieces) at
  /// time t and updates the index.
  Status addWrittenFrame(double time, const std::string& file);
  /// "frame_000012": the name of the next frame without extension.
  std::string nextFrameName() const;
  const std::string& directory() const { return directory_; }
  const std::string& indexPath() const { return indexPath_; }
  std::size_t frameCount() const { return frames_.size(); }

 private:
  std::string directory_;
  std::string indexPath_;
  std::vector<std::pair<double, std::string>> frames_;
};

/// Header line of metrics.csv.
inline constexpr const char* kMetricsHeader =
    "time,mean_displacement,max_displacement,kinetic_energy,max_edge_strain";
/// One CSV row for metrics, 17 significant digits.
std::string metricsRow(const FrameMetrics& m);

/// Final-state CSV: header `id,x,y,z,vx,vy,vz`, one row per vertex, 17 significant digits.
std::string finalStateCsv(const State& state);

}  // namespace rheo
