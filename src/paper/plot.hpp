#pragma once
// A small plotting helper: writes a gnuplot script next to the PNG and runs
// gnuplot (gnuplot-nox, terminal pngcairo, headless). Data come from CSV
// files the caller wrote. The PNG is produced under a temporary name and
// renamed, like every other output file.
#include <string>
#include <vector>

#include "rheo/result.hpp"

namespace rheo::plot {

/// One curve: columns of a CSV file (1-based, as gnuplot counts).
struct Series {
  std::string dataPath;
  int xColumn = 1;
  int yColumn = 2;
  std::string title;
  std::string style = "lines lw 2";
};

/// A 2D line or point plot.
struct Figure {
  std::string title;
  std::string xLabel;
  std::string yLabel;
  bool logY = false;
  bool logX = false;
  int width = 960;
  int height = 600;
  std::vector<Series> series;
  std::vector<std::string> extra;  ///< more gnuplot commands before `plot`
};

/// Escapes a string for a double-quoted gnuplot string.
std::string quoted(const std::string& text);

/// Renders a figure to `pngPath` (script kept as `pngPath` with .gp).
Status render(const Figure& figure, const std::string& pngPath);

/// Runs a complete gnuplot script body (set terminal/output are added) that
/// draws into `pngPath`; for layouts render() does not cover (multiplot).
Status renderScript(const std::string& body, const std::string& pngPath, int width, int height);

}  // namespace rheo::plot
