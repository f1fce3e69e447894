// Device and circuit descriptions: defaults, files, overrides, derived figures.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "rheo/hw/device.hpp"

namespace rheo::hw {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Device, PaperDefaults) {
  const Hardware hw = paperHardware();
  EXPECT_EQ(hw.device.name, "XC2V6000");
  EXPECT_EQ(hw.device.bramCount, 144);
  EXPECT_EQ(hw.device.multipliers, 144);
  EXPECT_EQ(hw.device.slices, 33792);
  EXPECT_EQ(hw.circuit.dTe, 90);
  EXPECT_EQ(hw.circuit.dMm, 8);
  EXPECT_EQ(bramPerSet(hw), 30);
  EXPECT_EQ(wordsPerRam(hw), 1024);
  EXPECT_EQ(modulesPerChip(hw), 4);  // min(144 / 30, 144 / 25, 33792 / 6875)
  EXPECT_TRUE(validateHardware(hw));
}

TEST(Device, ModulesPerChipFollowsTheScarcestResource) {
  Hardware hw = paperHardware();
  ASSERT_TRUE(setHardwareValue(hw, "device.bram_count=300"));
  EXPECT_EQ(modulesPerChip(hw), 4);  // slices still limit
  ASSERT_TRUE(setHardwareValue(hw, "device.slices=100000"));
  EXPECT_EQ(modulesPerChip(hw), 5);  // now multipliers: 144 / 25
  ASSERT_TRUE(setHardwareValue(hw, "circuit.modules_per_chip=2"));
  EXPECT_EQ(modulesPerChip(hw), 2);
  ASSERT_TRUE(setHardwareValue(hw, "device.bram_bits=32"));
  EXPECT_EQ(wordsPerRam(hw), 2048);
}

TEST(Device, TomlRoundTrip) {
  Hardware hw = paperHardware();
  ASSERT_TRUE(setHardwareValue(hw, "device.name=\"XC7A200T\""));
  ASSERT_TRUE(setHardwareValue(hw, "device.bram_count=730"));
  ASSERT_TRUE(setHardwareValue(hw, "circuit.clock_hz=2e8"));
  ASSERT_TRUE(setHardwareValue(hw, "circuit.ram_layout=\"exact\""));
  const std::string path = writeTemp("hw_roundtrip.toml", hardwareToml(hw));
  auto loaded = loadHardwareFile(path, paperHardware());
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded->device.name, "XC7A200T");
  EXPECT_EQ(loaded->device.bramCount, 730);
  EXPECT_DOUBLE_EQ(loaded->circuit.clockHz, 2e8);
  EXPECT_EQ(loaded->circuit.ramLayout, RamLayout::Exact);
  EXPECT_EQ(hardwareToml(*loaded), hardwareToml(hw));
}

TEST(Device, JsonFile) {
  const std::string path =
      writeTemp("hw.json", R"({"device": {"name": "big", "bram_count": 288}, "circuit": {"clock_hz": 66e6, "d_te": 60}})");
  auto hw = loadHardwareFile(path, paperHardware());
  ASSERT_TRUE(hw) << hw.error().message;
  EXPECT_EQ(hw->device.bramCount, 288);
  EXPECT_EQ(hw->circuit.dTe, 60);
  EXPECT_DOUBLE_EQ(hw->circuit.clockHz, 66e6);
  EXPECT_EQ(hw->device.slices, 33792);  // untouched keys keep the base
}

TEST(Device, ErrorsNameFileLineAndKey) {
  auto unknown = loadHardwareFile(writeTemp("hw_bad.toml", "[device]\nbram_count = 10\nbram_size = 3\n"), paperHardware());
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("hw_bad.toml:3"), std::string::npos) << unknown.error().message;
  EXPECT_NE(unknown.error().message.find("device.bram_size"), std::string::npos) << unknown.error().message;
  auto type = loadHardwareFile(writeTemp("hw_type.toml", "[circuit]\nd_te = \"ninety\"\n"), paperHardware());
  ASSERT_FALSE(type);
  EXPECT_NE(type.error().message.find("circuit.d_te"), std::string::npos) << type.error().message;
  auto range = loadHardwareFile(writeTemp("hw_range.toml", "[circuit]\nclock_hz = 0.0\n"), paperHardware());
  ASSERT_FALSE(range);
  EXPECT_NE(range.error().message.find("circuit.clock_hz: must be > 0"), std::string::npos) << range.error().message;
  EXPECT_FALSE(loadHardwareFile("/nonexistent/hw.toml", paperHardware()));
  EXPECT_FALSE(loadHardwareFile(writeTemp("hw_syntax.json", "{\"device\": "), paperHardware()));
  Hardware hw = paperHardware();
  EXPECT_FALSE(setHardwareValue(hw, "circuit.ram_layout=\"banked\""));
  EXPECT_FALSE(setHardwareValue(hw, "no_equals_sign"));
  EXPECT_FALSE(setHardwareValue(hw, "circuit.bogus=1"));
}

TEST(Device, ValidationCatchesImpossibleValues) {
  Hardware hw = paperHardware();
  hw.circuit.modules = 0;
  EXPECT_FALSE(validateHardware(hw));
  hw = paperHardware();
  hw.device.bramBits = 8;
  hw.device.bramWords = 1;
  EXPECT_FALSE(validateHardware(hw));  // cannot hold one 16-bit word
}

}  // namespace
}  // namespace rheo::hw
