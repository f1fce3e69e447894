#pragma once
/// \file
/// A flat, typed key/value section of a scenario file (for example `[fixed]`),
/// handed to the engine or tool that owns it. Nested tables are flattened to
/// dotted keys ("formats.position"). Every read records the key, so the owner
/// can reject keys it does not know, naming file and line. The one way in for
/// configuration: scenario tables, configuration files (loadConfigFile) and
/// `--set` (applySet); each engine or tool reads its typed options from a
/// section in its own folder.

#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "rheo/result.hpp"

namespace rheo {

/// One value with the line it came from (0 = command line or built-in).
struct ConfigValue {
  std::variant<bool, std::int64_t, double, std::string, std::vector<double>> value;
  int line = 0;
  std::string setBy;  ///< the option that gave it ("--set"; errors name "--set section.key"), empty: a file
};

/// A section such as `[fixed]`: name, origin file and values by dotted key.
class ConfigSection {
 public:
  ConfigSection() = default;
  ConfigSection(std::string name, std::string origin) : name_(std::move(name)), origin_(std::move(origin)) {}

  const std::string& name() const { return name_; }
  const std::string& origin() const { return origin_; }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  void set(const std::string& key, ConfigValue value) { values_[key] = std::move(value); }
  const std::map<std::string, ConfigValue>& values() const { return values_; }

  /// Typed reads with a default when absent; a wrong type is an Error naming
  /// "origin:line: key 'section.key': ...". Integers are accepted as numbers.
  Result<double> number(const std::string& key, double fallback) const;
  Result<std::int64_t> integer(const std::string& key, std::int64_t fallback) const;
  Result<bool> boolean(const std::string& key, bool fallback) const;
  Result<std::string> string(const std::string& key, const std::string& fallback) const;
  Result<std::vector<double>> numbers(const std::string& key, const std::vector<double>& fallback) const;

  /// An Error for the first key that no read asked for (an unknown key).
  Status checkAllUsed() const;

  /// "origin:line: key 'section.key': what" for messages of the owner.
  std::string where(const std::string& key) const;

  /// Parses `key=value` (value as a TOML literal: 12, 0.5, true, "x", [16, 8];
  /// a bare word such as half-even or half_even is taken as a string) into
  /// this section, as `--set section.key=value` does on the command line.
  /// `option` names the command-line option in errors about the value.
  Status setFromText(const std::string& key, const std::string& valueText, const std::string& option = "--set");

 private:
  const ConfigValue* find(const std::string& key) const;
  std::string name_;
  std::string origin_;
  std::map<std::string, ConfigValue> values_;
  mutable std::set<std::string> used_;
};

/// Reads a configuration file into a section called `name` (its origin is the
/// path): TOML, tables flattened to dotted keys with their lines, or JSON for a
/// path ending in ".json" (line 0). With `table` given, only that top-level
/// table is read (keys without its name) and any other top-level key is an
/// Error naming file and line.
Result<ConfigSection> loadConfigFile(const std::string& path, const std::string& name, const std::string& table = "");

/// Applies `--set key=value` (value a TOML literal) to a section; an Error
/// "--set ...: expected key=value" when there is no key.
Status applySet(ConfigSection& section, const std::string& assignment);

/// Applies `--set section.key=value` to the section of that name in
/// `sections` (created with `origin` when absent). `allowed` lists the
/// section names it may name; others are an Error.
Status applySet(std::map<std::string, ConfigSection>& sections, const std::string& assignment,
                std::span<const char* const> allowed, const std::string& origin);

}  // namespace rheo
