// Configuration files and --set assignments into sections (rheo/config.hpp):
// the one reader of tool tables outside scenario files.
#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "io/toml_values.hpp"
#include "rheo/config.hpp"
#include "rheo/input_file.hpp"

namespace rheo {
namespace {

/// A JSON document flattened into a section with dotted keys (line 0).
Status flattenJson(const nlohmann::json& j, const std::string& prefix, ConfigSection& section) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
    const auto& v = it.value();
    ConfigValue cv;
    if (v.is_object()) {
      if (auto s = flattenJson(v, name, section); !s) return s;
      continue;
    }
    if (v.is_boolean()) cv.value = v.get<bool>();
    else if (v.is_number_integer()) cv.value = v.get<std::int64_t>();
    else if (v.is_number()) cv.value = v.get<double>();
    else if (v.is_string()) cv.value = v.get<std::string>();
    else return Error{section.origin() + ": key '" + name + "': unsupported value type"};
    section.set(name, cv);
  }
  return okStatus();
}

Status readJson(const std::string& path, const std::string& text, ConfigSection& section) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{path + ": not JSON (" + std::string(e.what()) + ")"};
  }
  if (!doc.is_object()) return Error{path + ": the top level must be an object"};
  return flattenJson(doc, "", section);
}

Status readToml(const std::string& path, const std::string& text, const std::string& table, ConfigSection& section) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view{path});
  } catch (const toml::parse_error& e) {
    return Error{path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description())};
  }
  if (table.empty()) return detail::flattenInto(root, "", section);
  for (auto&& [key, node] : root) {
    if (key.str() != table)
      return Error{path + ":" + std::to_string(key.source().begin.line) + ": unknown key '" + std::string(key.str()) +
                   "' (the file holds a [" + table + "] table only)"};
    if (!node.is_table()) return Error{path + ":" + std::to_string(node.source().begin.line) + ": '" + table + "' must be a table"};
  }
  const toml::table* t = root[table].as_table();
  return t == nullptr ? okStatus() : detail::flattenInto(*t, "", section);
}

}  // namespace

Result<ConfigSection> loadConfigFile(const std::string& path, const std::string& name, const std::string& table) {
  auto text = readInputFile(path, "configuration file");
  if (!text) return text.error();
  ConfigSection section(name, path);
  const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  if (auto s = json ? readJson(path, *text, section) : readToml(path, *text, table, section); !s)
    return s.error();
  return section;
}

Status applySet(ConfigSection& section, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) return Error{"--set " + assignment + ": expected key=value"};
  return section.setFromText(assignment.substr(0, eq), assignment.substr(eq + 1));
}

Status applySet(std::map<std::string, ConfigSection>& sections, const std::string& assignment,
                std::span<const char* const> allowed, const std::string& origin) {
  const std::string shape = allowed.size() == 1 ? std::string(allowed[0]) + ".key=value" : "section.key=value";
  const auto eq = assignment.find('='), dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    return Error{"--set " + assignment + ": expected " + shape};
  const std::string name = assignment.substr(0, dot);
  if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; })) {
    if (allowed.size() == 1) return Error{"--set " + assignment + ": expected " + shape};
    std::string known;
    for (const char* a : allowed) known += (known.empty() ? "" : ", ") + std::string(a);
    return Error{"--set " + assignment + ": unknown section '" + name + "' (" + known + ")"};
  }
  auto it = sections.find(name);
  if (it == sections.end()) it = sections.emplace(name, ConfigSection(name, origin)).first;
  return it->second.setFromText(assignment.substr(dot + 1, eq - dot - 1), assignment.substr(eq + 1));
}

}  // namespace rheo
