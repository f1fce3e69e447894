#pragma once
/// \file
/// The FPGA and the circuit as data (the paper's Sec. 3 and Table 2), so the
/// timing and memory model can be pointed at a newer part. Defaults are the
/// paper's Virtex-II XC2V6000 and its Main module (TEM + MPM + RAM module).
/// The same keys are read from a TOML or JSON file ([device], [circuit]
/// tables), from a scenario's [hw] section and from `--set key=value`;
/// docs/hardware-planner.md lists them.

#include <cstdint>
#include <string>

#include "rheo/config.hpp"
#include "rheo/result.hpp"

namespace rheo::hw {

/// How the RAM module sizes its Block RAMs (Sec. 3.5).
enum class RamLayout {
  Sets,   ///< the paper's: n_er fixed at edge_ram_ratio x n_mr, whole sets of 30 RAMs
  Exact,  ///< eq. (10) with n_mr and n_er each from its own count
};

/// An FPGA's resources.
struct Device {
  std::string name = "XC2V6000";
  std::int64_t bramCount = 144;    ///< Block RAMs
  std::int64_t bramWords = 1024;   ///< depth of one Block RAM at bram_bits width
  std::int64_t bramBits = 16;      ///< width of one Block RAM word
  std::int64_t multipliers = 144;  ///< MULT18X18 blocks
  std::int64_t slices = 33792;
  std::int64_t flipFlops = 67584;  ///< 2 per slice on Virtex-II
};

/// The Main module's constants (Sec. 3, 6 and Table 2).
struct Circuit {
  std::int64_t dTe = 90;            ///< TEM pipeline latency, clocks (CORDIC 33 + divider 32 + rest)
  std::int64_t dMm = 8;             ///< MPM pipeline latency, clocks
  double clockHz = 33e6;            ///< r_c; the paper ran 33 MHz, placed and routed 66 MHz
  double routedClockHz = 66e6;      ///< fastest clock the module met in place and route (ISE 5.1)
  std::int64_t modules = 1;         ///< P_m, Main modules working together
  std::int64_t modulesPerChip = 0;  ///< 0 = as many as the device's resources allow
  std::int64_t wordBits = 16;       ///< Q7.8 words (and vertex indices)
  std::int64_t massWords = 15;      ///< words per mass: x, v, f_R, f_S, F_ext, 3 each; one RAM column each
  std::int64_t edgeWords = 3;       ///< words per edge: l_v and the two end indices
  std::int64_t edgeRamRatio = 5;    ///< Sets layout: edge RAMs per mass RAM (n_er = 5 n_mr)
  RamLayout ramLayout = RamLayout::Sets;
  std::int64_t crossingClocks = 1;  ///< extra clocks a crossing edge costs (eq. (14): 2 n_et)
  std::int64_t transferWords = 9;   ///< words sent per crossing edge between chips (Fig. 11)
  std::int64_t slicesPerModule = 6875;     ///< Table 2, all modules
  std::int64_t multipliersPerModule = 25;  ///< Table 2
  std::int64_t flipFlopsPerModule = 8720;  ///< Table 2
};

/// A device and the circuit placed on it.
struct Hardware {
  Device device;
  Circuit circuit;
};

/// The paper's XC2V6000 with its Main module at 33 MHz, one module.
Hardware paperHardware();

/// Checks every number is in range; errors name the key ("circuit.clock_hz: must be > 0").
Status validateHardware(const Hardware& hw);

/// Applies the keys of a section ("device.bram_count", "circuit.d_te", ...);
/// unknown keys and wrong types are errors naming the section's file and line.
/// Keys under `ignoredPrefix` (e.g. "partition.") are left for the caller.
Status applyHardwareSection(const ConfigSection& section, Hardware& hw, const std::string& ignoredPrefix = "");

/// Reads a TOML (.toml) or JSON (.json) file with [device] / [circuit]
/// tables on top of `base`.
Result<Hardware> loadHardwareFile(const std::string& path, Hardware base);

/// Applies one `key=value` ("device.bram_count=288", TOML literal value).
Status setHardwareValue(Hardware& hw, const std::string& assignment);

/// The description as a TOML file that loadHardwareFile reads back.
std::string hardwareToml(const Hardware& hw);

/// Words of word_bits one Block RAM holds: bram_words * bram_bits / word_bits
/// (a RAM can be configured to any aspect ratio of the same bits).
std::int64_t wordsPerRam(const Hardware& hw);

/// Block RAMs of the smallest RAM module (one set: 30 on the paper's design).
std::int64_t bramPerSet(const Hardware& hw);

/// Main modules one chip holds, from its Block RAMs (one set each),
/// multipliers and slices, or circuit.modules_per_chip when set.
std::int64_t modulesPerChip(const Hardware& hw);

/// "sets" / "exact".
const char* ramLayoutName(RamLayout layout);

}  // namespace rheo::hw
