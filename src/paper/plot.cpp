// gnuplot driver (see plot.hpp).
#include "paper/plot.hpp"

#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "rheo/output.hpp"

namespace rheo::plot {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

namespace {

std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

}  // namespace

Status renderScript(const std::string& body, const std::string& pngPath, int width, int height) {
  const std::string tmp = pngPath + ".tmp";
  const std::string script = fmt::format(
      "# written by rheo; rerun with: gnuplot {}\n"
      "set terminal pngcairo size {},{} enhanced font 'DejaVu Sans,11'\nset output {}\n{}\nunset output\n",
      std::filesystem::path(pngPath).replace_extension(".gp").string(), width, height, quoted(tmp), body);
  const std::string scriptPath = std::filesystem::path(pngPath).replace_extension(".gp").string();
  if (auto s = writeFileAtomic(scriptPath, script); !s) return s;
  const std::string cmd = "gnuplot " + shellQuoted(scriptPath) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0 || !std::filesystem::exists(tmp)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return Error{fmt::format("gnuplot failed on {} (exit {}); is gnuplot-nox installed?", scriptPath, rc)};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, pngPath, ec);
  if (ec) return Error{pngPath + ": cannot write (" + ec.message() + ")"};
  return okStatus();
}

Status render(const Figure& f, const std::string& pngPath) {
  std::string body = "set datafile separator ','\nset key top left\nset grid\n";
  body += "set title " + quoted(f.title) + "\n";
  body += "set xlabel " + quoted(f.xLabel) + "\nset ylabel " + quoted(f.yLabel) + "\n";
  if (f.logY) body += "set logscale y\n";
  if (f.logX) body += "set logscale x\n";
  for (const std::string& e : f.extra) body += e + "\n";
  body += "plot ";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const Series& s = f.series[i];
    body += fmt::format("{}{} using {}:{} skip 1 with {} title {}", i ? ", \\\n     " : "", quoted(s.dataPath),
                        s.xColumn, s.yColumn, s.style, quoted(s.title));
  }
  body += "\n";
  return renderScript(body, pngPath, f.width, f.height);
}

}  // namespace rheo::plot
