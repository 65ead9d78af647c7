// docs/scenario.schema.json: a JSON Schema (draft-07) of the scenario format, written from the
// same tables as the loader and docs/scenario.md, so that editors check what the loader checks.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/material_presets.h"
#include "io/scenario_schema.h"

namespace gs {
namespace {

using schema::EntryTable;
using schema::KeyShape;
using schema::Shape;

// A JSON value that keeps its members in the order they were added.
struct Json {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  std::string text;  // bool ("true", "false"), number (as written) or string
  std::vector<Json> items;
  // Not std::pair<std::string, Json>: clang cannot instantiate that pair while Json is still being
  // completed (its copy assignment asks whether Json is assignable).
  struct Member;
  std::vector<Member> members;

  Json& operator[](const std::string& key);  // the member, added (null) when absent
  bool has(const std::string& key) const;
};

struct Json::Member {
  std::string first;
  Json second;
};

Json& Json::operator[](const std::string& key) {
  kind = Kind::kObject;
  for (Member& member : members)
    if (member.first == key) return member.second;
  members.push_back({key, Json()});
  return members.back().second;
}

bool Json::has(const std::string& key) const {
  for (const Member& member : members)
    if (member.first == key) return true;
  return false;
}

Json scalar(Json::Kind kind, std::string text) {
  Json j;
  j.kind = kind;
  j.text = std::move(text);
  return j;
}
Json string_value(std::string text) {
  return scalar(Json::Kind::kString, std::move(text));
}
Json number_value(double v) {
  return scalar(Json::Kind::kNumber, schema::format_number(v));
}
Json bool_value(bool v) {
  return scalar(Json::Kind::kBool, v ? "true" : "false");
}
Json array_of(const std::vector<std::string>& words) {
  Json j;
  j.kind = Json::Kind::kArray;
  for (const std::string& w : words) j.items.push_back(string_value(w));
  return j;
}
Json object() {
  Json j;
  j.kind = Json::Kind::kObject;
  return j;
}

void write_string(const std::string& text, std::string& out) {
  out += '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned char>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  out += '"';
}

// Objects one member per line; arrays of scalars (enums, type lists) on one line.
void write_json(const Json& j, int depth, std::string& out) {
  const std::string indent(2 * (depth + 1), ' ');
  switch (j.kind) {
    case Json::Kind::kNull:
      out += "null";
      return;
    case Json::Kind::kBool:
    case Json::Kind::kNumber:
      out += j.text;
      return;
    case Json::Kind::kString:
      write_string(j.text, out);
      return;
    case Json::Kind::kArray: {
      bool flat = true;
      for (const Json& item : j.items)
        flat = flat && item.kind != Json::Kind::kArray && item.kind != Json::Kind::kObject;
      out += '[';
      for (std::size_t i = 0; i < j.items.size(); ++i) {
        out += i ? "," : "";
        out += flat ? (i ? " " : "") : "\n" + indent;
        write_json(j.items[i], depth + 1, out);
      }
      out += flat || j.items.empty() ? "]" : "\n" + std::string(2 * depth, ' ') + "]";
      return;
    }
    case Json::Kind::kObject:
      out += '{';
      for (std::size_t i = 0; i < j.members.size(); ++i) {
        out += (i ? ",\n" : "\n") + indent;
        write_string(j.members[i].first, out);
        out += ": ";
        write_json(j.members[i].second, depth + 1, out);
      }
      out += j.members.empty() ? "}" : "\n" + std::string(2 * depth, ' ') + "}";
      return;
  }
}

// A default as the resolved YAML writes it: quoted scalars are strings, plain ones numbers or
// booleans where they read as such (as a YAML 1.2 reader takes them).
Json json_of(const TreeNode& node) {
  switch (node.kind) {
    case TreeNode::Kind::kNull:
      return Json();
    case TreeNode::Kind::kScalar: {
      if (node.quoted) return string_value(node.scalar);
      if (node.scalar == "true" || node.scalar == "false") return bool_value(node.scalar == "true");
      double v = 0;
      const char* end = node.scalar.data() + node.scalar.size();
      const auto [ptr, ec] = std::from_chars(node.scalar.data(), end, v);
      if (ec == std::errc() && ptr == end && std::isfinite(v)) return number_value(v);
      return string_value(node.scalar);
    }
    case TreeNode::Kind::kSequence: {
      Json j;
      j.kind = Json::Kind::kArray;
      for (const TreeNode& item : node.items) j.items.push_back(json_of(item));
      return j;
    }
    case TreeNode::Kind::kMap: {
      Json j = object();
      for (const TreeEntry& e : node.entries) j[e.key] = json_of(e.value);
      return j;
    }
  }
  return Json();
}

void add_range(Json& j, const schema::Range& r) {
  if (std::isfinite(r.lo)) j[r.lo_open ? "exclusiveMinimum" : "minimum"] = number_value(r.lo);
  if (std::isfinite(r.hi)) j[r.hi_open ? "exclusiveMaximum" : "maximum"] = number_value(r.hi);
}

Json table_object(const EntryTable& table, const std::string& discriminator, bool nullable,
                  const std::string& where);

Json shape_json(const Shape& s, const std::string& key) {
  Json j = object();
  switch (s.kind) {
    case Shape::Kind::kNumber:
    case Shape::Kind::kInteger:
      j["type"] = string_value(s.kind == Shape::Kind::kNumber ? "number" : "integer");
      add_range(j, s.range);
      return j;
    case Shape::Kind::kBool:
      j["type"] = string_value("boolean");
      return j;
    case Shape::Kind::kString:  // the loader takes any scalar's text: `name: 2` is the name "2"
      j["type"] = array_of({"string", "number", "boolean"});
      return j;
    case Shape::Kind::kChoice:
      j["enum"] = array_of(s.choices);
      return j;
    case Shape::Kind::kTriple: {
      j["type"] = string_value("array");
      Json& item = j["items"];
      item["type"] = string_value("number");
      add_range(item, s.range);
      j["minItems"] = number_value(3);
      j["maxItems"] = number_value(3);
      return j;
    }
    case Shape::Kind::kList: {
      j["type"] = string_value("array");
      if (s.min_items > 0) j["minItems"] = number_value(static_cast<double>(s.min_items));
      const std::vector<EntryTable> tables = s.entries ? s.entries() : std::vector<EntryTable>{};
      if (tables.empty())
        throw std::logic_error("scenario JSON Schema: list '" + key +
                               "' has no entry table (Shape::entries)");
      if (tables.size() > 1 && s.discriminator.empty())
        throw std::logic_error("scenario JSON Schema: list '" + key +
                               "' has several entry tables but no Shape::discriminator");
      // if discriminator == table i's value then table i, ..., else the first table.
      Json chain = table_object(tables[0], s.discriminator, false, key);
      for (std::size_t i = tables.size() - 1; i >= 1; --i) {
        Json branch = object();
        Json& condition = branch["if"];
        condition["properties"][s.discriminator]["const"] = string_value(tables[i].when);
        condition["required"] = array_of({s.discriminator});
        branch["then"] = table_object(tables[i], s.discriminator, false, key);
        branch["else"] = std::move(chain);
        chain = std::move(branch);
      }
      j["items"] = std::move(chain);
      return j;
    }
    case Shape::Kind::kAnyOf: {
      Json& any = j["anyOf"];
      any.kind = Json::Kind::kArray;
      for (const Shape& alternative : s.alternatives)
        any.items.push_back(shape_json(alternative, key));
      if (any.items.empty())
        throw std::logic_error("scenario JSON Schema: key '" + key + "' has no alternatives");
      return j;
    }
    case Shape::Kind::kUnset:
      break;
  }
  throw std::logic_error("scenario JSON Schema: key '" + key +
                         "' has no value shape (a field made with make_field must set "
                         "Field::shape, io/scenario_fields.h)");
}

std::string description(const KeyShape& k) {
  std::string text = k.doc;
  if (k.unit != "-" && !k.unit.empty()) text += " [" + k.unit + "]";
  if (!k.doc_default.empty()) text += "; default: " + k.doc_default;
  return text;
}

void add_required(Json& object, const std::string& name) {
  Json& list = object["required"];
  list.kind = Json::Kind::kArray;
  for (const Json& item : list.items)
    if (item.text == name) return;
  list.items.push_back(string_value(name));
}

Json section_object(bool nullable) {
  Json j = object();
  j["type"] = nullable ? array_of({"object", "null"}) : string_value("object");
  j["properties"] = object();
  j["additionalProperties"] = bool_value(false);
  return j;
}

// The keys of one table as an object; dotted keys nest in sections, which may be left empty
// (`body:` with nothing below) unless a required key is inside.
Json table_object(const EntryTable& table, const std::string& discriminator, bool nullable,
                  const std::string& where) {
  Json root = section_object(nullable);
  for (const KeyShape& k : table.keys) {
    const std::string path = where.empty() ? k.key : where + "[]." + k.key;
    Json* parent = &root;
    std::string rest = k.key;
    for (std::size_t dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
      const std::string name = rest.substr(0, dot);
      Json& properties = (*parent)["properties"];
      if (!properties.has(name)) properties[name] = section_object(true);
      if (k.required) {
        add_required(*parent, name);
        properties[name]["type"] = string_value("object");
      }
      parent = &properties[name];
      rest = rest.substr(dot + 1);
    }
    Json leaf = object();
    leaf["description"] = string_value(description(k));
    const bool chooses = !discriminator.empty() && k.key == discriminator && !table.when.empty();
    if (chooses) {
      leaf["const"] = string_value(table.when);
    } else {
      Json value = shape_json(k.shape, path);
      for (auto& member : value.members) leaf[member.first] = std::move(member.second);
      if (k.default_value) leaf["default"] = json_of(*k.default_value);
    }
    if (k.required) add_required(*parent, rest);
    (*parent)["properties"][rest] = std::move(leaf);
  }
  if (!discriminator.empty() && !table.when.empty() && !root["properties"].has(discriminator))
    throw std::logic_error("scenario JSON Schema: an entry table of '" + where +
                           "' lacks its discriminator key '" + discriminator + "'");
  return root;
}

// Each preset's material values, for the description of material.preset.
std::string preset_values() {
  std::vector<std::string> presets;
  for (const std::string& name : material_preset_names()) {
    Scenario s;
    s.material = material_preset(name);
    std::vector<std::string> values;
    for (const schema::Field<Scenario>& f : schema::scenario_fields()) {
      if (f.key.rfind("material.", 0) != 0 || f.key == "material.preset") continue;
      if (const std::optional<TreeNode> node = f.write(s))
        values.push_back(f.key.substr(9) + " " + emit_flow(*node));
    }
    presets.push_back(name + ": " + schema::join(values, ", "));
  }
  return schema::join(presets, "; ");
}

}  // namespace

namespace schema {

std::string json_schema(const std::vector<KeyShape>& top_level, const std::string& title) {
  Json root = object();
  root["$schema"] = string_value("http://json-schema.org/draft-07/schema#");
  root["title"] = string_value(title);
  root["description"] = string_value(
      "Generated from the schema tables of io/scenario_schema*.cpp (docs/scenario.md); do not "
      "edit. Units are SI, temperatures in degC.");
  Json body = table_object(EntryTable{"", top_level}, "", true, "");
  root["type"] = body["type"];
  Json& properties = root["properties"];
  properties["base"]["description"] = string_value(
      "another scenario file this one starts from (path relative to this file): maps merge key by "
      "key and this file wins; lists and single values replace the base's");
  properties["base"]["type"] = string_value("string");
  for (auto& member : body["properties"].members) properties[member.first] = member.second;
  root["additionalProperties"] = bool_value(false);
  if (body.has("required")) root["required"] = body["required"];
  std::string out;
  write_json(root, 0, out);
  return out + "\n";
}

}  // namespace schema

std::string scenario_json_schema() {
  std::vector<KeyShape> keys = schema::shapes_of(schema::scenario_fields());
  for (KeyShape& k : keys)
    if (k.key == "material.preset") k.doc += "; presets: " + preset_values();
  return schema::json_schema(keys, "glasssim scenario");
}

}  // namespace gs
