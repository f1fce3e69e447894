// Typed access to a tool section of a scenario, with used-key tracking.
#include <toml++/toml.h>

#include "io/toml_values.hpp"
#include "rheo/config.hpp"

namespace rheo {

const ConfigValue* ConfigSection::find(const std::string& key) const {
  used_.insert(key);
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

std::string ConfigSection::where(const std::string& key) const {
  const auto it = values_.find(key);
  const int line = it == values_.end() ? 0 : it->second.line;
  std::string place = origin_;
  if (line > 0) place += ":" + std::to_string(line);
  return place + ": key '" + name_ + "." + key + "'";
}

Result<double> ConfigSection::number(const std::string& key, double fallback) const {
  const ConfigValue* v = find(key);
  if (!v) return fallback;
  if (const auto* d = std::get_if<double>(&v->value)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v->value)) return static_cast<double>(*i);
  return Error{where(key) + ": expected a number"};
}

Result<std::int64_t> ConfigSection::integer(const std::string& key, std::int64_t fallback) const {
  const ConfigValue* v = find(key);
  if (!v) return fallback;
  if (const auto* i = std::get_if<std::int64_t>(&v->value)) return *i;
  return Error{where(key) + ": expected an integer"};
}

Result<bool> ConfigSection::boolean(const std::string& key, bool fallback) const {
  const ConfigValue* v = find(key);
  if (!v) return fallback;
  if (const auto* b = std::get_if<bool>(&v->value)) return *b;
  return Error{where(key) + ": expected true or false"};
}

Result<std::string> ConfigSection::string(const std::string& key, const std::string& fallback) const {
  const ConfigValue* v = find(key);
  if (!v) return fallback;
  if (const auto* s = std::get_if<std::string>(&v->value)) return *s;
  return Error{where(key) + ": expected a string"};
}

Result<std::vector<double>> ConfigSection::numbers(const std::string& key, const std::vector<double>& fallback) const {
  const ConfigValue* v = find(key);
  if (!v) return fallback;
  if (const auto* a = std::get_if<std::vector<double>>(&v->value)) return *a;
  if (const auto* d = std::get_if<double>(&v->value)) return std::vector<double>{*d};
  if (const auto* i = std::get_if<std::int64_t>(&v->value)) return std::vector<double>{static_cast<double>(*i)};
  return Error{where(key) + ": expected an array of numbers"};
}

Status ConfigSection::checkAllUsed() const {
  for (const auto& [key, value] : values_) {
    if (!used_.count(key)) return Error{where(key) + ": unknown key"};
  }
  return okStatus();
}

Status ConfigSection::setFromText(const std::string& key, const std::string& valueText) {
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + valueText, std::string_view{"--set"});
  } catch (const toml::parse_error& e) {
    return Error{"--set " + name_ + "." + key + "=" + valueText + ": not a TOML value (" + std::string(e.description()) + ")"};
  }
  auto value = detail::configValue(*parsed.get("v"));
  if (!value) return Error{"--set " + name_ + "." + key + ": " + value.error().message};
  value->line = 0;
  values_[key] = *value;
  return okStatus();
}

}  // namespace rheo
