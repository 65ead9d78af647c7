// The scenario as a YAML tree that remembers where every node came from (file:line:column or the
// --set override), so that base: merges and overrides keep the right location for each error.
// yaml-cpp nodes carry a line and column but not a file, hence this small tree of our own.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gs {

// Limits on YAML input (a scenario, a base, a --set value, a dump's stored scenario).
inline constexpr std::size_t kMaxTreeDepth = 64;  // nested lists and maps
// Nodes allowed beyond one per byte of text: only aliases can exceed it.
inline constexpr std::size_t kMaxTreeNodesBeyondText = 10000;

struct SourceLocation {
  std::string origin;  // a file path, or the override text "--set key=value"
  int line = 0;        // 1-based; 0 when the origin has no lines (an override)
  int column = 0;      // 1-based

  std::string str() const;  // "file:3:5" or "--set key=value"
};

struct TreeEntry;

struct TreeNode {
  enum class Kind { kNull, kScalar, kSequence, kMap };
  Kind kind = Kind::kNull;
  std::string scalar;              // text of a scalar
  bool quoted = false;             // a quoted scalar is a string, never a number or a bool
  std::vector<TreeNode> items;     // sequence
  std::vector<TreeEntry> entries;  // map, in document order
  SourceLocation where;

  const TreeNode* find(std::string_view key) const;
  TreeNode* find(std::string_view key);
  void erase(std::string_view key);
  // The node at a dotted path of map keys ("physics.heat.model"), or nullptr.
  const TreeNode* at_path(std::string_view path) const;
};

struct TreeEntry {
  std::string key;
  SourceLocation key_where;
  TreeNode value;
};

// Every problem found in a scenario; reported all at once, in file order.
class Problems {
 public:
  // Origins listed first sort first (the scenario file, then its bases, then overrides).
  void note_origin(const std::string& origin);
  void add(const SourceLocation& where, std::string message);
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }
  // One problem per line, "FILE:LINE:COLUMN: message", sorted by origin, line and column.
  std::string text() const;

 private:
  struct Problem {
    SourceLocation where;
    std::string message;
  };
  std::vector<std::string> origins_;
  std::vector<Problem> problems_;
};

// Parses YAML text; a syntax error, a self-referencing alias or a limit exceeded (nesting, alias
// expansion) becomes one problem at its location, and the tree is cut short there.
TreeNode parse_yaml(const std::string& text, const std::string& origin, Problems& problems);

// Maps merge key by key (the overlay wins); any other node of the overlay replaces the base's.
void merge_tree(TreeNode& base, const TreeNode& overlay);

// Applies "a.b.c=value" (value parsed as YAML; numeric segments index lists) to the tree.
// Returns the dotted path it set, or "" after reporting why it could not.
std::string apply_override(TreeNode& root, const std::string& override_text, Problems& problems);

// YAML text of a tree: block maps, flow lists of scalars, quoted strings kept quoted.
std::string emit_yaml(const TreeNode& root, const std::string& header_comment);
// One-line flow YAML of a node, for documentation tables.
std::string emit_flow(const TreeNode& node);

}  // namespace gs
