#include "io/scenario_tree.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>

#include "io/input_file.h"

namespace gs {
namespace {

// yaml-cpp marks are 0-based; a node without a mark (-1) falls back to `fallback`.
SourceLocation location_of(const YAML::Mark& mark, const std::string& origin, bool has_lines,
                           const SourceLocation& fallback) {
  if (!has_lines) return {origin, 0, 0};
  if (mark.line < 0 || mark.column < 0) return fallback;
  return {origin, mark.line + 1, mark.column + 1};
}

std::string nesting_message() {
  return "lists and maps nest deeper than " + std::to_string(kMaxTreeDepth) +
         " levels (allowed: at most " + std::to_string(kMaxTreeDepth) + ")";
}

// YAML text to our tree, within limits: yaml-cpp keeps an alias as a second reference to its
// anchor's node, so "&a [*a]" is a cycle and nested aliases ("billion laughs") expand
// exponentially; both would otherwise overflow the stack or exhaust memory here.
class Converter {
 public:
  Converter(const std::string& origin, bool has_lines, std::size_t text_bytes, Problems& problems)
      : origin_(origin),
        has_lines_(has_lines),
        // Without aliases a tree has fewer nodes than its text has bytes.
        nodes_left_(kMaxTreeNodesBeyondText + text_bytes),
        node_limit_(nodes_left_),
        problems_(problems) {}

  TreeNode convert(const YAML::Node& node, const SourceLocation& fallback) {
    TreeNode out;
    out.where = location_of(node.Mark(), origin_, has_lines_, fallback);
    if (stopped_) return out;
    if (std::any_of(path_.begin(), path_.end(), [&](const YAML::Node& n) { return n.is(node); }))
      return stop(out.where,
                  "an alias refers to a node that contains it, so it never ends "
                  "(allowed: aliases to nodes outside their own anchor)");
    if (path_.size() >= kMaxTreeDepth) return stop(out.where, nesting_message());
    if (nodes_left_ == 0)
      return stop(out.where, "aliases expand this YAML to more than " +
                                 std::to_string(node_limit_) +
                                 " nodes (allowed: at most 10000 plus one per byte of text)");
    --nodes_left_;
    path_.push_back(node);
    fill(node, out);
    path_.pop_back();
    return out;
  }

 private:
  TreeNode& stop(const SourceLocation& where, const std::string& message) {
    problems_.add(where, message);
    stopped_ = true;
    stopped_node_.where = where;
    return stopped_node_;
  }

  void fill(const YAML::Node& node, TreeNode& out) {
    switch (node.Type()) {
      case YAML::NodeType::Scalar:
        out.kind = TreeNode::Kind::kScalar;
        out.scalar = node.Scalar();
        // Plain scalars carry the non-specific tag "?"; quoted ones "!", explicit tags their own.
        out.quoted = node.Tag() != "?";
        break;
      case YAML::NodeType::Sequence:
        out.kind = TreeNode::Kind::kSequence;
        for (const YAML::Node& item : node) out.items.push_back(convert(item, out.where));
        break;
      case YAML::NodeType::Map:
        out.kind = TreeNode::Kind::kMap;
        for (auto it = node.begin(); it != node.end() && !stopped_; ++it) add_entry(*it, out);
        break;
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        break;
    }
  }

  void add_entry(const std::pair<YAML::Node, YAML::Node>& entry, TreeNode& out) {
    const SourceLocation key_where =
        location_of(entry.first.Mark(), origin_, has_lines_, out.where);
    if (!entry.first.IsScalar()) {
      problems_.add(key_where, "a map key must be a name, not a list or a map");
      return;
    }
    const std::string key = entry.first.Scalar();
    const auto same = std::find_if(out.entries.begin(), out.entries.end(),
                                   [&](const TreeEntry& e) { return e.key == key; });
    if (same != out.entries.end()) {
      problems_.add(key_where, std::string("duplicate key '") + excerpt(key) +
                                   "' (first given at " + same->key_where.str() + ")");
      return;
    }
    TreeNode value = convert(entry.second, key_where);
    // A value left empty ("key:") has no mark of its own; point at its key.
    if (value.kind == TreeNode::Kind::kNull) value.where = key_where;
    out.entries.push_back({key, key_where, std::move(value)});
  }

  const std::string& origin_;
  bool has_lines_;
  std::size_t nodes_left_;
  std::size_t node_limit_;
  Problems& problems_;
  std::vector<YAML::Node> path_;  // the nodes from the root down to the one being converted
  bool stopped_ = false;          // a limit was hit: the tree is cut short, one problem reported
  TreeNode stopped_node_;
};

TreeNode parse(const std::string& text, const std::string& origin, bool has_lines,
               Problems& problems) {
  const SourceLocation start = has_lines ? SourceLocation{origin, 1, 1} : SourceLocation{origin};
  try {
    const YAML::Node root = YAML::Load(text);
    Converter converter(origin, has_lines, text.size(), problems);
    return converter.convert(root, start);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own guard (500 levels) says only "bad file".
    problems.add(location_of(e.mark, origin, has_lines, start), nesting_message());
  } catch (const YAML::Exception& e) {
    problems.add(location_of(e.mark, origin, has_lines, start), "YAML syntax error: " + e.msg);
  }
  TreeNode null_node;
  null_node.where = start;
  return null_node;
}

void set_origin(TreeNode& node, const SourceLocation& where) {
  node.where = where;
  for (TreeNode& item : node.items) set_origin(item, where);
  for (TreeEntry& entry : node.entries) {
    entry.key_where = where;
    set_origin(entry.value, where);
  }
}

bool parse_index(std::string_view text, std::size_t& index) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, index);
  return ec == std::errc() && ptr == end;
}

bool is_flat(const TreeNode& node) {
  if (node.kind == TreeNode::Kind::kSequence)
    return std::all_of(node.items.begin(), node.items.end(),
                       [](const TreeNode& n) { return n.kind == TreeNode::Kind::kScalar; });
  return node.kind != TreeNode::Kind::kMap;
}

// A list entry whose values are all flat reads best on one line: "- {t: 0, position: [...]}".
bool is_flat_map(const TreeNode& node) {
  return node.kind == TreeNode::Kind::kMap &&
         std::all_of(node.entries.begin(), node.entries.end(),
                     [](const TreeEntry& e) { return is_flat(e.value); });
}

void emit_node(YAML::Emitter& out, const TreeNode& node, bool flow) {
  switch (node.kind) {
    case TreeNode::Kind::kNull:
      out << YAML::Null;
      break;
    case TreeNode::Kind::kScalar:
      if (node.quoted) out << YAML::DoubleQuoted;
      out << node.scalar;
      break;
    case TreeNode::Kind::kSequence: {
      out << (flow || is_flat(node) ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
      for (const TreeNode& item : node.items) emit_node(out, item, flow || is_flat_map(item));
      out << YAML::EndSeq;
      break;
    }
    case TreeNode::Kind::kMap:
      out << (flow || node.entries.empty() ? YAML::Flow : YAML::Block) << YAML::BeginMap;
      for (const TreeEntry& entry : node.entries) {
        out << YAML::Key << entry.key << YAML::Value;
        emit_node(out, entry.value, flow);
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

std::string SourceLocation::str() const {
  if (line <= 0) return origin;
  return origin + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const TreeNode* TreeNode::find(std::string_view key) const {
  for (const TreeEntry& entry : entries)
    if (entry.key == key) return &entry.value;
  return nullptr;
}

TreeNode* TreeNode::find(std::string_view key) {
  for (TreeEntry& entry : entries)
    if (entry.key == key) return &entry.value;
  return nullptr;
}

void TreeNode::erase(std::string_view key) {
  std::erase_if(entries, [key](const TreeEntry& e) { return e.key == key; });
}

const TreeNode* TreeNode::at_path(std::string_view path) const {
  const TreeNode* node = this;
  while (node != nullptr) {
    const std::size_t dot = path.find('.');
    if (node->kind != Kind::kMap) return nullptr;
    node = node->find(path.substr(0, dot));
    if (dot == std::string_view::npos) return node;
    path.remove_prefix(dot + 1);
  }
  return nullptr;
}

void Problems::note_origin(const std::string& origin) {
  if (std::find(origins_.begin(), origins_.end(), origin) == origins_.end())
    origins_.push_back(origin);
}

void Problems::add(const SourceLocation& where, std::string message) {
  problems_.push_back({where, std::move(message)});
}

std::string Problems::text() const {
  auto rank = [this](const SourceLocation& w) {
    return std::find(origins_.begin(), origins_.end(), w.origin) - origins_.begin();
  };
  std::vector<Problem> sorted = problems_;
  std::stable_sort(sorted.begin(), sorted.end(), [&](const Problem& a, const Problem& b) {
    if (rank(a.where) != rank(b.where)) return rank(a.where) < rank(b.where);
    if (a.where.line != b.where.line) return a.where.line < b.where.line;
    return a.where.column < b.where.column;
  });
  std::string text;
  for (const Problem& p : sorted) {
    if (!text.empty()) text += '\n';
    text += p.where.str() + ": " + p.message;
  }
  return text;
}

TreeNode parse_yaml(const std::string& text, const std::string& origin, Problems& problems) {
  return parse(text, origin, true, problems);
}

void merge_tree(TreeNode& base, const TreeNode& overlay) {
  if (base.kind != TreeNode::Kind::kMap || overlay.kind != TreeNode::Kind::kMap) {
    base = overlay;
    return;
  }
  base.where = overlay.where;
  for (const TreeEntry& entry : overlay.entries) {
    if (TreeNode* mine = base.find(entry.key)) {
      merge_tree(*mine, entry.value);
      for (TreeEntry& e : base.entries)
        if (e.key == entry.key) e.key_where = entry.key_where;
    } else {
      base.entries.push_back(entry);
    }
  }
}

std::string apply_override(TreeNode& root, const std::string& override_text, Problems& problems) {
  const SourceLocation where{std::string("--set ") + excerpt(override_text, 100)};
  problems.note_origin(where.origin);
  const std::size_t eq = override_text.find('=');
  if (eq == std::string::npos || eq == 0) {
    problems.add(where,
                 "expected key.path=value (allowed: e.g. solver.dt=1e-5, body.center=[0,0,0.02])");
    return "";
  }
  const std::string path = override_text.substr(0, eq);
  if (static_cast<std::size_t>(std::count(path.begin(), path.end(), '.')) >= kMaxTreeDepth) {
    problems.add(where, "the key path has more than " + std::to_string(kMaxTreeDepth) +
                            " parts (allowed: at most " + std::to_string(kMaxTreeDepth) + ")");
    return "";
  }
  const std::size_t known = problems.size();
  TreeNode value = parse(override_text.substr(eq + 1), where.origin, false, problems);
  if (problems.size() != known) return "";
  set_origin(value, where);

  // Work on a copy so that an override that fails half-way leaves the tree as it was.
  TreeNode changed = root;
  TreeNode* node = &changed;
  std::string done;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string segment = path.substr(start, dot == std::string::npos ? dot : dot - start);
    const bool last = dot == std::string::npos;
    if (segment.empty()) {
      problems.add(
          where, std::string("empty key in '") + excerpt(path) + "' (allowed: keys joined by '.')");
      return "";
    }
    const std::string here = done.empty() ? segment : done + "." + segment;
    TreeNode* next = nullptr;
    if (node->kind == TreeNode::Kind::kNull) node->kind = TreeNode::Kind::kMap;  // "physics:"
    if (node->kind == TreeNode::Kind::kSequence) {
      std::size_t index = 0;
      if (!parse_index(segment, index) || index >= node->items.size()) {
        problems.add(where,
                     std::string("'") + excerpt(done) + "' has no entry " + excerpt(segment) +
                         " (allowed: " +
                         (node->items.empty() ? std::string("none, the list is empty")
                                              : "0.." + std::to_string(node->items.size() - 1)) +
                         ")");
        return "";
      }
      next = &node->items[index];
    } else if (node->kind == TreeNode::Kind::kMap) {
      next = node->find(segment);
      std::size_t index = 0;
      if (next == nullptr && parse_index(segment, index)) {
        problems.add(where, std::string("'") + excerpt(done) + "' has no entry " +
                                excerpt(segment) +
                                " (allowed: indices into a list the scenario gives)");
        return "";
      }
      if (next == nullptr) {
        TreeNode fresh;
        fresh.kind = last ? TreeNode::Kind::kNull : TreeNode::Kind::kMap;
        fresh.where = where;
        node->entries.push_back({segment, where, std::move(fresh)});
        next = &node->entries.back().value;
      }
    } else {
      problems.add(where, std::string("'") + excerpt(done) + "' is a single value, so '" +
                              excerpt(here) + "' does not exist");
      return "";
    }
    if (last) {
      *next = std::move(value);
      root = std::move(changed);
      return here;
    }
    node = next;
    done = here;
    start = dot + 1;
  }
}

std::string emit_yaml(const TreeNode& root, const std::string& header_comment) {
  YAML::Emitter out;
  emit_node(out, root, false);
  return "# " + header_comment + "\n" + out.c_str() + "\n";
}

std::string emit_flow(const TreeNode& node) {
  YAML::Emitter out;
  emit_node(out, node, true);
  return out.c_str();
}

}  // namespace gs
