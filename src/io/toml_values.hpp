#pragma once
// Conversions from toml++ nodes to rheo's config values (internal to src/io).
#include <toml++/toml.h>

#include "rheo/config.hpp"

namespace rheo::detail {

/// A scalar or an array of numbers as a ConfigValue (with its line); an
/// Error (without location) for other shapes.
inline Result<ConfigValue> configValue(const toml::node& node) {
  ConfigValue out;
  out.line = static_cast<int>(node.source().begin.line);
  if (auto b = node.value_exact<bool>()) out.value = *b;
  else if (auto i = node.value_exact<std::int64_t>()) out.value = *i;
  else if (auto f = node.value_exact<double>()) out.value = *f;
  else if (auto s = node.value_exact<std::string>()) out.value = *s;
  else if (const toml::array* a = node.as_array()) {
    std::vector<double> numbers;
    for (const toml::node& item : *a) {
      auto d = item.value<double>();
      if (!d || item.is_boolean()) return Error{"arrays in tool sections must hold numbers only"};
      numbers.push_back(*d);
    }
    out.value = std::move(numbers);
  } else {
    return Error{"unsupported value type"};
  }
  return out;
}

/// Flattens a table into a section with dotted keys.
inline Status flattenInto(const toml::table& table, const std::string& prefix, ConfigSection& section) {
  for (auto&& [key, node] : table) {
    const std::string name = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* sub = node.as_table()) {
      if (auto s = flattenInto(*sub, name, section); !s) return s;
      continue;
    }
    auto value = configValue(node);
    if (!value) {
      return Error{section.origin() + ":" + std::to_string(node.source().begin.line) + ": key '" + section.name() + "." +
                   name + "': " + value.error().message};
    }
    section.set(name, *value);
  }
  return okStatus();
}

}  // namespace rheo::detail
