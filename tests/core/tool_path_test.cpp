// fastest_tweezers_motion (core/tool_path.h): the speed the sound limit must hold at is the fastest
// straight segment of any tweezers' path; burners drag no glass.
#include <gtest/gtest.h>

#include "core/tool_path.h"

namespace gs {
namespace {

ToolTrack track(ToolKind kind, const char* name, std::vector<ToolKeyframe> keys) {
  ToolTrack t;
  t.kind = kind;
  t.name = name;
  t.keyframes = std::move(keys);
  return t;
}

TEST(ToolPath, FastestTweezersSegmentIsFoundAndBurnersAreIgnored) {
  const std::vector<ToolTrack> tracks = {
      track(ToolKind::kTweezers, "left",
            {{0, {0, 0, 0}, true}, {1, {0, 0, 0.01}, true}, {1.5, {0.03, 0.04, 0.01}, true}}),
      track(ToolKind::kTweezers, "right", {{0, {0, 0, 0}, true}, {0.1, {0, 0.009, 0}, true}}),
      track(ToolKind::kBurner, "flame", {{0, {0, 0, 0}, true}, {0.001, {1, 0, 0}, true}}),
  };
  const ToolMotion m = fastest_tweezers_motion(tracks);
  EXPECT_DOUBLE_EQ(m.speed, 0.1);  // 5 cm in 0.5 s
  EXPECT_EQ(m.name, "left");
  EXPECT_EQ(m.from, 1.0);
  EXPECT_EQ(m.to, 1.5);
}

TEST(ToolPath, StillOrSingleKeyframeTweezersHaveNoSpeed) {
  const ToolMotion m =
      fastest_tweezers_motion({track(ToolKind::kTweezers, "still", {{0, {0, 0, 0.01}, true}})});
  EXPECT_EQ(m.speed, 0.0);
  EXPECT_EQ(m.name, "");
}

}  // namespace
}  // namespace gs
