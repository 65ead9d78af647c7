// The tables of list entries: tools (one table per kind, so a key of the other kind is an
// unknown key), their keyframes, heat passes, camera and light keyframes.
#include "io/scenario_schema.h"

namespace gs::schema {
namespace {

const std::vector<std::pair<std::string, ToolKind>> kToolKinds = {{"tweezers", ToolKind::kTweezers},
                                                                  {"burner", ToolKind::kBurner}};
const std::vector<std::string> kToolKindNames = {"tweezers", "burner"};

std::vector<Field<ToolTrack>> common_tool_fields(std::string radius_doc) {
  using T = ToolTrack;
  std::vector<Field<T>> t;
  t.push_back(choice<T, ToolKind>("kind", "which tool; decides the keys below", kToolKinds,
                                  [](T& x) { return &x.kind; }));
  t.push_back(text<T>("name", "unique among the tools", [](T& x) { return &x.name; }));
  t.back().doc_default = "kind and index, e.g. burner1";
  t.push_back(number<T>("radius", "m", above_to(0, 0.1), std::move(radius_doc),
                        [](T& x) { return &x.radius; }));
  return t;
}

Field<ToolKeyframe> time_field() {
  return number<ToolKeyframe>("t", "s", at_least(0), "time; strictly increasing along the list",
                              [](ToolKeyframe& k) { return &k.time; });
}

Field<ToolKeyframe> position_field() {
  return required(number<ToolKeyframe>("position", "m", any(), "tool position",
                                       [](ToolKeyframe& k) { return &k.position; }));
}

}  // namespace

Field<Scenario> tools_field() {
  Field<Scenario> f = make_field<Scenario>(
      "tools", "list", "-", "any length", "scripted tweezers and burners (entries below, by kind)");
  f.shape.kind = Shape::Kind::kList;
  f.shape.discriminator = "kind";
  f.shape.entries = [] {
    return std::vector<EntryTable>{{kToolKindNames[0], shapes_of(tweezers_fields())},
                                   {kToolKindNames[1], shapes_of(burner_fields())}};
  };
  f.read = [](Scenario& s, const TreeNode& n, const std::string& path, Problems& p) {
    if (n.kind != TreeNode::Kind::kSequence) {
      p.add(n.where, path + ": expected a list, got " + describe(n) + " (allowed: a list of maps)");
      return;
    }
    std::vector<ToolTrack> tracks;
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      const TreeNode& item = n.items[i];
      const std::string prefix = path + "." + std::to_string(i) + ".";
      std::size_t kind = 0;
      const TreeNode* kind_node = item.find("kind");
      if (kind_node != nullptr &&
          !read_choice(*kind_node, prefix + "kind", kToolKindNames, kind, p))
        continue;
      ToolTrack track;
      track.kind = kToolKinds[kind].second;
      track.name = kToolKinds[kind].first + std::to_string(i);
      read_table(track.kind == ToolKind::kTweezers ? tweezers_fields() : burner_fields(), item,
                 prefix, track, p);
      tracks.push_back(std::move(track));
    }
    s.tools = std::move(tracks);
  };
  f.write = [](Scenario& s) {
    TreeNode seq;
    seq.kind = TreeNode::Kind::kSequence;
    for (ToolTrack& track : s.tools)
      seq.items.push_back(write_table(
          track.kind == ToolKind::kTweezers ? tweezers_fields() : burner_fields(), track));
    return std::optional<TreeNode>(std::move(seq));
  };
  return f;
}

const std::vector<Field<ToolTrack>>& tweezers_fields() {
  static const std::vector<Field<ToolTrack>> table = [] {
    std::vector<Field<ToolTrack>> t = common_tool_fields("grip radius M_r");
    t.push_back(required(list<ToolTrack, ToolKeyframe>("keyframes", "path and grip (entries below)",
                                                       &tweezers_keyframe_fields, 1,
                                                       [](ToolTrack& x) { return &x.keyframes; })));
    return t;
  }();
  return table;
}

const std::vector<Field<ToolTrack>>& burner_fields() {
  static const std::vector<Field<ToolTrack>> table = [] {
    std::vector<Field<ToolTrack>> t = common_tool_fields("heating radius r_e");
    t.front() = required(t.front());  // without `kind`, an entry is a tweezers
    t.push_back(number<ToolTrack>("temperature", "degC", between(-273.15, 3000),
                                  "flame temperature T_b",
                                  [](ToolTrack& x) { return &x.temperature; }));
    t.push_back(required(list<ToolTrack, ToolKeyframe>(
        "keyframes", "path and flame (entries below)", &burner_keyframe_fields, 1,
        [](ToolTrack& x) { return &x.keyframes; })));
    return t;
  }();
  return table;
}

const std::vector<Field<ToolKeyframe>>& tweezers_keyframe_fields() {
  static const std::vector<Field<ToolKeyframe>> table = {
      time_field(), position_field(),
      flag<ToolKeyframe>("grip", "closed from this keyframe on",
                         [](ToolKeyframe& k) { return &k.active; })};
  return table;
}

const std::vector<Field<ToolKeyframe>>& burner_keyframe_fields() {
  static const std::vector<Field<ToolKeyframe>> table = {
      time_field(), position_field(),
      flag<ToolKeyframe>("heat", "flame on from this keyframe on",
                         [](ToolKeyframe& k) { return &k.active; })};
  return table;
}

const std::vector<Field<HeatPass>>& heat_pass_fields() {
  using H = HeatPass;
  static const std::vector<Field<H>> table = {
      required(
          number<H>("from", "m", any(), "flame position at start", [](H& h) { return &h.from; })),
      required(number<H>("to", "m", any(), "flame position at start + duration",
                         [](H& h) { return &h.to; })),
      number<H>("start", "s", at_least(0), "when the pass begins", [](H& h) { return &h.start; }),
      number<H>("duration", "s", above(0), "how long it lasts", [](H& h) { return &h.duration; }),
      number<H>("radius", "m", above_to(0, 0.1), "heating radius r_e",
                [](H& h) { return &h.radius; }),
      number<H>("temperature", "degC", between(-273.15, 3000), "flame temperature T_b",
                [](H& h) { return &h.temperature; })};
  return table;
}

const std::vector<Field<CameraKeyframe>>& camera_keyframe_fields() {
  using C = CameraKeyframe;
  static const std::vector<Field<C>> table = {
      number<C>("t", "s", at_least(0), "time; strictly increasing along the list",
                [](C& c) { return &c.time; }),
      number<C>("position", "m", any(), "eye position", [](C& c) { return &c.position; }),
      number<C>("target", "m", any(), "point looked at; not the eye position",
                [](C& c) { return &c.target; })};
  return table;
}

const std::vector<Field<LightKeyframe>>& light_keyframe_fields() {
  using L = LightKeyframe;
  static const std::vector<Field<L>> table = {
      number<L>("t", "s", at_least(0), "time; strictly increasing along the list",
                [](L& l) { return &l.time; }),
      number<L>("position", "m", any(), "point light position", [](L& l) { return &l.position; })};
  return table;
}

}  // namespace gs::schema
