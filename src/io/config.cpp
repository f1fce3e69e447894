// Typed access to a tool section of a scenario, with used-key tracking.
#include <algorithm>
#include <cctype>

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
  if (it != values_.end() && !it->second.setBy.empty()) return it->second.setBy + " " + name_ + "." + key;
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

namespace {

/// A word a shell leaves of "half_even" or that a user types bare: letters,
/// digits, '-', '_', '.', starting with a letter.
bool bareWord(const std::string& text) {
  if (text.empty() || !std::isalpha(static_cast<unsigned char>(text[0]))) return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
}

}  // namespace

Status ConfigSection::setFromText(const std::string& key, const std::string& valueText, const std::string& option) {
  if (key.empty()) return Error{option + " " + name_ + ".=" + valueText + ": expected a key before '='"};
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + valueText, std::string_view{"--set"});
  } catch (const toml::parse_error& e) {
    if (bareWord(valueText)) {
      ConfigValue word{valueText, 0, option};
      values_[key] = word;
      return okStatus();
    }
    return Error{option + " " + name_ + "." + key + "=" + valueText + ": not a TOML value (" + std::string(e.description()) + ")"};
  }
  auto value = detail::configValue(*parsed.get("v"));
  if (!value) return Error{option + " " + name_ + "." + key + ": " + value.error().message};
  value->line = 0;
  value->setBy = option;
  values_[key] = *value;
  return okStatus();
}

}  // namespace rheo
