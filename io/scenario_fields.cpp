#include "io/scenario_fields.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "io/input_file.h"

namespace gs::schema {
namespace {

// Full-match number parse; a leading '+' is allowed, inf and nan are not.
bool parse_double(std::string_view text, double& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty() && std::isfinite(out);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

bool is_plain_scalar(const TreeNode& node) {
  return node.kind == TreeNode::Kind::kScalar && !node.quoted;
}

}  // namespace

bool Range::contains(double v) const {
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return "any";
  if (!has_hi) return (lo_open ? "> " : ">= ") + format_short(lo);
  if (!has_lo) return (hi_open ? "< " : "<= ") + format_short(hi);
  if (!lo_open && !hi_open) return format_short(lo) + ".." + format_short(hi);
  return format_short(lo) + (lo_open ? " < x " : " <= x ") + (hi_open ? "< " : "<= ") +
         format_short(hi);
}

Range any() {
  return {};
}
Range between(double lo, double hi) {
  return {lo, hi, false, false};
}
Range above(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), true, false};
}
Range at_least(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, false};
}
Range above_to(double lo, double hi) {
  return {lo, hi, true, false};
}
Range inside(double lo, double hi) {
  return {lo, hi, true, true};
}

std::string format_number(double v) {
  char buffer[64];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  std::string text(buffer, ptr);
  // YAML 1.1 (PyYAML) reads an exponent as a float only after a '.': "2.0e-05", not "2e-05".
  const std::size_t e = text.find('e');
  if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
  return text;
}

std::string format_short(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
}

std::string closest_word(std::string_view word, const std::vector<std::string>& choices) {
  if (word.size() > 64) return "";  // no key is that long; spare the edit distance
  std::size_t best = std::string::npos;
  const std::string* best_word = nullptr;
  for (const std::string& c : choices) {
    const std::size_t d = edit_distance(word, c);
    if (d < best) {
      best = d;
      best_word = &c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(1, std::min(word.size(), std::size_t{9}) / 3);
  if (best_word == nullptr || best > limit) return "";
  return *best_word;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& choices) {
  const std::string nearest = closest_word(word, choices);
  return nearest.empty() ? "" : " (did you mean '" + nearest + "'?)";
}

std::string describe(const TreeNode& node) {
  switch (node.kind) {
    case TreeNode::Kind::kNull:
      return "no value";
    case TreeNode::Kind::kScalar:
      return node.quoted ? std::string("the string \"") + excerpt(node.scalar) + "\""
                         : std::string("'") + excerpt(node.scalar) + "'";
    case TreeNode::Kind::kSequence:
      return "a list of " + std::to_string(node.items.size());
    case TreeNode::Kind::kMap:
      return "a map";
  }
  return "";
}

bool read_number(const TreeNode& node, const std::string& path, const Range& range, double& out,
                 Problems& problems) {
  double v = 0;
  if (!is_plain_scalar(node) || !parse_double(node.scalar, v)) {
    problems.add(node.where, path + ": expected a number, got " + describe(node) +
                                 " (allowed: " + range.text() + ")");
    return false;
  }
  if (!range.contains(v)) {
    problems.add(node.where, path + ": " + excerpt(node.scalar) +
                                 " is out of range (allowed: " + range.text() + ")");
    return false;
  }
  out = v;
  return true;
}

bool read_integer(const TreeNode& node, const std::string& path, const Range& range, long long& out,
                  Problems& problems) {
  double v = 0;
  // 1e6 is a fine way to write a step count; 2.5 is not an integer.
  const bool integral = is_plain_scalar(node) && parse_double(node.scalar, v) &&
                        std::trunc(v) == v && std::abs(v) < 9.0e15;
  if (!integral) {
    problems.add(node.where, path + ": expected an integer, got " + describe(node) +
                                 " (allowed: " + range.text() + ")");
    return false;
  }
  if (!range.contains(v)) {
    problems.add(node.where, path + ": " + excerpt(node.scalar) +
                                 " is out of range (allowed: " + range.text() + ")");
    return false;
  }
  out = static_cast<long long>(v);
  return true;
}

bool read_bool(const TreeNode& node, const std::string& path, bool& out, Problems& problems) {
  const std::string& s = node.scalar;
  if (is_plain_scalar(node) && (s == "true" || s == "True" || s == "TRUE")) {
    out = true;
    return true;
  }
  if (is_plain_scalar(node) && (s == "false" || s == "False" || s == "FALSE")) {
    out = false;
    return true;
  }
  problems.add(node.where, path + ": expected true or false, got " + describe(node) +
                               " (allowed: true, false)");
  return false;
}

bool read_string(const TreeNode& node, const std::string& path, std::string& out,
                 Problems& problems) {
  if (node.kind != TreeNode::Kind::kScalar) {
    problems.add(node.where, path + ": expected a string, got " + describe(node));
    return false;
  }
  out = node.scalar;
  return true;
}

bool read_triple(const TreeNode& node, const std::string& path, const Range& range,
                 std::array<double, 3>& out, Problems& problems) {
  if (node.kind != TreeNode::Kind::kSequence || node.items.size() != 3) {
    problems.add(node.where, path + ": expected a list of 3 numbers, got " + describe(node) +
                                 " (allowed: [a, b, c], each " + range.text() + ")");
    return false;
  }
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i)
    ok = read_number(node.items[i], path + "." + std::to_string(i), range, out[i], problems) && ok;
  return ok;
}

bool read_choice(const TreeNode& node, const std::string& path,
                 const std::vector<std::string>& names, std::size_t& out, Problems& problems) {
  const auto it = std::find(names.begin(), names.end(), node.scalar);
  if (node.kind != TreeNode::Kind::kScalar || it == names.end()) {
    const std::string hint =
        node.kind == TreeNode::Kind::kScalar ? did_you_mean(node.scalar, names) : "";
    problems.add(node.where, path + ": unknown choice " + describe(node) + hint +
                                 " (allowed: " + join(names, ", ") + ")");
    return false;
  }
  out = static_cast<std::size_t>(it - names.begin());
  return true;
}

TreeNode scalar_node(std::string text, bool quoted) {
  TreeNode n;
  n.kind = TreeNode::Kind::kScalar;
  n.scalar = std::move(text);
  n.quoted = quoted;
  return n;
}

TreeNode triple_node(const std::array<double, 3>& v) {
  TreeNode n;
  n.kind = TreeNode::Kind::kSequence;
  for (double x : v) n.items.push_back(scalar_node(format_number(x)));
  return n;
}

TreeNode map_node() {
  TreeNode n;
  n.kind = TreeNode::Kind::kMap;
  return n;
}

void insert_at_path(TreeNode& root, std::string_view path, TreeNode value) {
  TreeNode* node = &root;
  std::size_t dot = path.find('.');
  while (dot != std::string_view::npos) {
    const std::string key(path.substr(0, dot));
    TreeNode* child = node->find(key);
    if (child == nullptr) {
      node->entries.push_back({key, {}, map_node()});
      child = &node->entries.back().value;
    }
    node = child;
    path.remove_prefix(dot + 1);
    dot = path.find('.');
  }
  node->entries.push_back({std::string(path), {}, std::move(value)});
}

namespace {

// Keys directly below `sub` ("" = top) among the dotted keys, in table order.
std::vector<std::string> children(const std::vector<std::string>& keys, const std::string& sub) {
  std::vector<std::string> out;
  for (const std::string& key : keys) {
    if (!sub.empty() && key.rfind(sub + ".", 0) != 0) continue;
    const std::string rest = sub.empty() ? key : key.substr(sub.size() + 1);
    const std::string first = rest.substr(0, rest.find('.'));
    if (std::find(out.begin(), out.end(), first) == out.end()) out.push_back(first);
  }
  return out;
}

bool is_section(const std::vector<std::string>& keys, const std::string& path) {
  return std::any_of(keys.begin(), keys.end(),
                     [&](const std::string& k) { return k.rfind(path + ".", 0) == 0; });
}

void check_section(const std::vector<std::string>& keys, const TreeNode& map,
                   const std::string& prefix, const std::string& sub, Problems& problems) {
  for (const TreeEntry& entry : map.entries) {
    const std::string path = sub.empty() ? entry.key : sub + "." + entry.key;
    if (std::find(keys.begin(), keys.end(), path) != keys.end()) continue;
    if (!is_section(keys, path)) {
      const std::vector<std::string> allowed = children(keys, sub);
      problems.add(entry.key_where, std::string("unknown key '") + excerpt(prefix + path) + "'" +
                                        did_you_mean(entry.key, allowed) +
                                        " (allowed: " + join(allowed, ", ") + ")");
    } else if (entry.value.kind == TreeNode::Kind::kMap) {
      check_section(keys, entry.value, prefix, path, problems);
    } else if (entry.value.kind != TreeNode::Kind::kNull) {
      problems.add(entry.value.where,
                   prefix + path + ": expected a map, got " + describe(entry.value) +
                       " (allowed keys: " + join(children(keys, path), ", ") + ")");
    }
  }
}

}  // namespace

bool check_keys(const std::vector<std::string>& keys, const TreeNode& map,
                const std::string& prefix, Problems& problems) {
  if (map.kind == TreeNode::Kind::kNull && prefix.empty()) return true;
  if (map.kind != TreeNode::Kind::kMap) {
    const std::string name = prefix.empty() ? "scenario" : prefix.substr(0, prefix.size() - 1);
    problems.add(map.where, name + ": expected a map, got " + describe(map) +
                                " (allowed keys: " + join(children(keys, ""), ", ") + ")");
    return false;
  }
  check_section(keys, map, prefix, "", problems);
  return true;
}

}  // namespace gs::schema
