// The building blocks of the scenario schema: one Field per YAML key, carrying its type, unit,
// allowed values and doc line together with how to read it into, and write it from, a struct.
// The tables in io/scenario_schema.cpp are made of these; the loader, the resolved YAML and
// docs/scenario.md all come from those tables.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/vec3.h"
#include "io/scenario_tree.h"

namespace gs::schema {

// An interval of allowed numbers; each end open or closed, infinite when unbounded.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  bool contains(double v) const;
  std::string text() const;  // "2..256", "> 0", "0 < x < 180", "any"
};

Range any();
Range between(double lo, double hi);   // lo <= x <= hi
Range above(double lo);                // x > lo
Range at_least(double lo);             // x >= lo
Range above_to(double lo, double hi);  // lo < x <= hi
Range inside(double lo, double hi);    // lo < x < hi

// What a key takes, as data rather than text, for the JSON Schema (io/scenario_json_schema.cpp).
// The builders below fill it in; a field made by hand with make_field sets it itself (the JSON
// Schema generator refuses a field whose shape is kUnset, naming the key).
struct KeyShape;
struct EntryTable;

struct Shape {
  enum class Kind { kUnset, kNumber, kInteger, kBool, kString, kChoice, kTriple, kList, kAnyOf };
  Kind kind = Kind::kUnset;
  Range range;                       // kNumber, kInteger; kTriple: each component
  std::vector<std::string> choices;  // kChoice
  std::size_t min_items = 0;         // kList
  // kList: the entries' tables; several when the entries' `discriminator` key picks the table
  // (each table's own value of it in EntryTable::when), the first applying where it is absent.
  std::string discriminator;
  std::function<std::vector<EntryTable>()> entries;
  std::vector<Shape> alternatives;  // kAnyOf: the value is one of these
};

// One key of a table as the JSON Schema needs it, free of the struct the table reads into.
struct KeyShape {
  std::string key, unit, doc, doc_default;
  bool required = false;
  std::optional<TreeNode> default_value;  // as the resolved YAML writes it; none when doc_default
  Shape shape;
};

struct EntryTable {
  std::string when;  // the discriminator's value that selects this table; "" for the only one
  std::vector<KeyShape> keys;
};

// Shortest text that reads back to the same double, in a form YAML 1.1 readers take for a float.
std::string format_number(double v);
std::string format_short(double v);  // 6 significant digits, for computed values in messages
std::string join(const std::vector<std::string>& words, const std::string& separator);
// The closest of `choices` within a small edit distance (case-insensitive), else "".
std::string closest_word(std::string_view word, const std::vector<std::string>& choices);
// " (did you mean 'x'?)" for closest_word, else "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& choices);
std::string describe(const TreeNode& node);  // what was found: "'abc'", "a list of 2", ...

// Each reader reports what is wrong at the node's location and returns false, or stores the value.
bool read_number(const TreeNode& node, const std::string& path, const Range& range, double& out,
                 Problems& problems);
bool read_integer(const TreeNode& node, const std::string& path, const Range& range, long long& out,
                  Problems& problems);
bool read_bool(const TreeNode& node, const std::string& path, bool& out, Problems& problems);
bool read_string(const TreeNode& node, const std::string& path, std::string& out,
                 Problems& problems);
bool read_triple(const TreeNode& node, const std::string& path, const Range& range,
                 std::array<double, 3>& out, Problems& problems);
// Index of the node's text in `names`, reporting the allowed names when it is none of them.
bool read_choice(const TreeNode& node, const std::string& path,
                 const std::vector<std::string>& names, std::size_t& out, Problems& problems);

TreeNode scalar_node(std::string text, bool quoted = false);
TreeNode triple_node(const std::array<double, 3>& v);
TreeNode map_node();
// Puts `value` at a dotted path below `root`, creating the maps on the way.
void insert_at_path(TreeNode& root, std::string_view path, TreeNode value);

// Reports unknown keys (with the allowed ones) anywhere in `map` against the dotted `keys`.
// Returns false when `map` is not a map at all.
bool check_keys(const std::vector<std::string>& keys, const TreeNode& map,
                const std::string& prefix, Problems& problems);

template <typename T>
struct Field {
  std::string key;      // dotted path inside its table: "body.holder.kind"
  std::string type;     // "number", "integer", "bool", "string", "choice", "[x, y, z]", "list"
  std::string unit;     // SI unit, temperatures in degC; "-" for none
  std::string allowed;  // range or choices, as error messages and the docs show them
  std::string doc;
  std::string doc_default;  // shown in the docs instead of the written default, when set
  bool required = false;
  // A --resume must keep it (io/resume_check.h); false for what only names, lengthens, places,
  // shows or writes a run. A field decides until it is marked otherwise (may_change_on_resume).
  bool decides_trajectory = true;
  Shape shape;
  std::function<void(T&, const TreeNode&, const std::string& path, Problems&)> read;
  std::function<std::optional<TreeNode>(T&)> write;  // nullopt: not part of the resolved YAML
};

template <typename T>
Field<T> make_field(std::string key, std::string type, std::string unit, std::string allowed,
                    std::string doc) {
  Field<T> f;
  f.key = std::move(key);
  f.type = std::move(type);
  f.unit = std::move(unit);
  f.allowed = std::move(allowed);
  f.doc = std::move(doc);
  return f;
}

// A numeric field: double, int, long long, Vec3d or std::array<double, 3>, checked against range
// (component by component for vectors). `ref` maps the struct to a pointer at its member.
template <typename T, typename Ref>
Field<T> number(std::string key, std::string unit, Range range, std::string doc, Ref ref) {
  using V = std::remove_pointer_t<std::invoke_result_t<Ref, T&>>;
  Field<T> f =
      make_field<T>(std::move(key), "number", std::move(unit), range.text(), std::move(doc));
  f.shape.kind = Shape::Kind::kNumber;
  f.shape.range = range;
  if constexpr (std::is_same_v<V, double>) {
    f.read = [range, ref](T& t, const TreeNode& n, const std::string& path, Problems& p) {
      double v = 0;
      if (read_number(n, path, range, v, p)) *ref(t) = v;
    };
    f.write = [ref](T& t) { return scalar_node(format_number(*ref(t))); };
  } else if constexpr (std::is_same_v<V, int> || std::is_same_v<V, long long>) {
    f.type = "integer";
    f.shape.kind = Shape::Kind::kInteger;
    f.read = [range, ref](T& t, const TreeNode& n, const std::string& path, Problems& p) {
      long long v = 0;
      if (read_integer(n, path, range, v, p)) *ref(t) = static_cast<V>(v);
    };
    f.write = [ref](T& t) { return scalar_node(std::to_string(*ref(t))); };
  } else if constexpr (std::is_same_v<V, Vec3d>) {
    f.type = "[x, y, z]";
    f.shape.kind = Shape::Kind::kTriple;
    if (f.allowed != "any") f.allowed = "each " + f.allowed;
    f.read = [range, ref](T& t, const TreeNode& n, const std::string& path, Problems& p) {
      std::array<double, 3> v{};
      if (read_triple(n, path, range, v, p)) *ref(t) = Vec3d{v[0], v[1], v[2]};
    };
    f.write = [ref](T& t) {
      const Vec3d v = *ref(t);
      return triple_node({v.x, v.y, v.z});
    };
  } else {
    static_assert(std::is_same_v<V, std::array<double, 3>>, "unsupported numeric field type");
    f.type = "[a, b, c]";
    f.shape.kind = Shape::Kind::kTriple;
    if (f.allowed != "any") f.allowed = "each " + f.allowed;
    f.read = [range, ref](T& t, const TreeNode& n, const std::string& path, Problems& p) {
      std::array<double, 3> v{};
      if (read_triple(n, path, range, v, p)) *ref(t) = v;
    };
    f.write = [ref](T& t) { return triple_node(*ref(t)); };
  }
  return f;
}

template <typename T, typename Ref>
Field<T> flag(std::string key, std::string doc, Ref ref) {
  Field<T> f = make_field<T>(std::move(key), "bool", "-", "true, false", std::move(doc));
  f.shape.kind = Shape::Kind::kBool;
  f.read = [ref](T& t, const TreeNode& n, const std::string& path, Problems& p) {
    bool v = false;
    if (read_bool(n, path, v, p)) *ref(t) = v;
  };
  f.write = [ref](T& t) { return scalar_node(*ref(t) ? "true" : "false"); };
  return f;
}

template <typename T, typename Ref>
Field<T> text(std::string key, std::string doc, Ref ref) {
  Field<T> f = make_field<T>(std::move(key), "string", "-", "any text", std::move(doc));
  f.shape.kind = Shape::Kind::kString;
  f.read = [ref](T& t, const TreeNode& n, const std::string& path, Problems& p) {
    std::string v;
    if (read_string(n, path, v, p)) *ref(t) = std::move(v);
  };
  f.write = [ref](T& t) { return scalar_node(*ref(t), true); };
  return f;
}

// A field chosen by name from a fixed list; the YAML names map one to one onto enum values.
template <typename T, typename E, typename Ref>
Field<T> choice(std::string key, std::string doc, std::vector<std::pair<std::string, E>> choices,
                Ref ref) {
  std::vector<std::string> names;
  for (const auto& [name, value] : choices) names.push_back(name);
  Field<T> f = make_field<T>(std::move(key), "choice", "-", join(names, ", "), std::move(doc));
  f.shape.kind = Shape::Kind::kChoice;
  f.shape.choices = names;
  f.read = [names, choices, ref](T& t, const TreeNode& n, const std::string& path, Problems& p) {
    std::size_t index = 0;
    if (read_choice(n, path, names, index, p)) *ref(t) = choices[index].second;
  };
  f.write = [choices, ref](T& t) -> std::optional<TreeNode> {
    for (const auto& [name, value] : choices)
      if (value == *ref(t)) return scalar_node(name);
    return std::nullopt;
  };
  return f;
}

// The same field, which must be given (there is no sensible default).
template <typename T>
Field<T> required(Field<T> f) {
  f.required = true;
  return f;
}

// The same field, which does not decide the trajectory: a resumed run may change it.
template <typename T>
Field<T> may_change_on_resume(Field<T> f) {
  f.decides_trajectory = false;
  return f;
}

template <typename T>
void read_table(const std::vector<Field<T>>& table, const TreeNode& map, const std::string& prefix,
                T& out, Problems& problems) {
  std::vector<std::string> keys;
  for (const Field<T>& f : table) keys.push_back(f.key);
  if (!check_keys(keys, map, prefix, problems)) return;
  for (const Field<T>& f : table) {
    if (const TreeNode* node = map.at_path(f.key)) {
      f.read(out, *node, prefix + f.key, problems);
    } else if (f.required) {
      problems.add(map.where, prefix + f.key + ": missing (required: " + f.doc + ")");
    }
  }
}

// The table's keys as the JSON Schema sees them; defaults are those of a default-constructed T.
template <typename T>
std::vector<KeyShape> shapes_of(const std::vector<Field<T>>& table) {
  std::vector<KeyShape> keys;
  for (const Field<T>& f : table) {
    KeyShape k{f.key, f.unit, f.doc, f.doc_default, f.required, std::nullopt, f.shape};
    T sample = T();
    if (f.doc_default.empty() && !f.required && f.write) k.default_value = f.write(sample);
    keys.push_back(std::move(k));
  }
  return keys;
}

template <typename T>
TreeNode write_table(const std::vector<Field<T>>& table, T& value) {
  TreeNode root = map_node();
  for (const Field<T>& f : table)
    if (std::optional<TreeNode> node = f.write(value)) insert_at_path(root, f.key, *node);
  return root;
}

// A list of maps, each read with the element table `table()` (a function, so that tables can
// refer to tables defined later).
template <typename T, typename E, typename Ref>
Field<T> list(std::string key, std::string doc, const std::vector<Field<E>>& (*table)(),
              std::size_t min_items, Ref ref) {
  const std::string at_least =
      "at least " + std::to_string(min_items) + (min_items == 1 ? " entry" : " entries");
  Field<T> f = make_field<T>(std::move(key), "list", "-", min_items > 0 ? at_least : "any length",
                             std::move(doc));
  f.shape.kind = Shape::Kind::kList;
  f.shape.min_items = min_items;
  f.shape.entries = [table] { return std::vector<EntryTable>{{"", shapes_of(table())}}; };
  f.read = [table, min_items, at_least, ref](T& t, const TreeNode& n, const std::string& path,
                                             Problems& p) {
    if (n.kind != TreeNode::Kind::kSequence) {
      p.add(n.where, path + ": expected a list, got " + describe(n) + " (allowed: a list of maps)");
      return;
    }
    if (n.items.size() < min_items) {
      p.add(n.where, path + ": got " + std::to_string(n.items.size()) +
                         " entries (allowed: " + at_least + ")");
      return;
    }
    std::vector<E> items;
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      E item{};
      read_table(table(), n.items[i], path + "." + std::to_string(i) + ".", item, p);
      items.push_back(std::move(item));
    }
    *ref(t) = std::move(items);
  };
  f.write = [table, ref](T& t) {
    TreeNode seq;
    seq.kind = TreeNode::Kind::kSequence;
    for (E& item : *ref(t)) seq.items.push_back(write_table(table(), item));
    return std::optional<TreeNode>(std::move(seq));
  };
  return f;
}

}  // namespace gs::schema
