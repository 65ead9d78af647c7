#include "io/falcon/falcon_driver.h"

#include <algorithm>
#include <cmath>

namespace gs::falcon {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) m[i][j] += a[i][k] * b[k][j];
  return m;
}

Mat3 rotation_xyz(const std::array<double, 3>& degrees) {
  const double cx = std::cos(degrees[0] * kDegree), sx = std::sin(degrees[0] * kDegree);
  const double cy = std::cos(degrees[1] * kDegree), sy = std::sin(degrees[1] * kDegree);
  const double cz = std::cos(degrees[2] * kDegree), sz = std::sin(degrees[2] * kDegree);
  const Mat3 rx = {{{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}}};
  const Mat3 ry = {{{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}}};
  const Mat3 rz = {{{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}}};
  return multiply(rz, multiply(ry, rx));
}

}  // namespace

SceneMapping::SceneMapping(const FalconSpec& s) : rotation(rotation_xyz(s.rotation_deg)), spec(s) {}

Vec3d SceneMapping::to_scene(const Vec3d& d) const {
  const Mat3& r = rotation;
  const Vec3d p = d * spec.scale;
  return Vec3d{r[0][0] * p.x + r[0][1] * p.y + r[0][2] * p.z,
               r[1][0] * p.x + r[1][1] * p.y + r[1][2] * p.z,
               r[2][0] * p.x + r[2][1] * p.y + r[2][2] * p.z} +
         spec.offset;
}

Vec3d SceneMapping::vector_to_device(const Vec3d& v) const {
  const Mat3& r = rotation;
  return {r[0][0] * v.x + r[1][0] * v.y + r[2][0] * v.z,
          r[0][1] * v.x + r[1][1] * v.y + r[2][1] * v.z,
          r[0][2] * v.x + r[1][2] * v.y + r[2][2] * v.z};
}

ToolCommands commands_for(const SceneMapping& mapping, const Vec3d& device_position,
                          std::uint8_t buttons, FalconMode mode) {
  const FalconSpec& spec = mapping.spec;
  const Vec3d p = mapping.to_scene(device_position);
  const bool grip_held = (buttons >> spec.grip_button) & 1;
  ToolCommands out;
  out.tweezers.push_back({p, spec.tweezers_radius, mode == FalconMode::kPull && grip_held});
  out.burners.push_back(
      {p, spec.burner_radius, spec.burner_temperature, mode == FalconMode::kHeat});
  return out;
}

FalconMode ModeToggle::update(std::uint8_t buttons) {
  const bool down = (buttons >> bit_) & 1;
  if (down && !was_down_)
    mode_ = mode_ == FalconMode::kPull ? FalconMode::kHeat : FalconMode::kPull;
  was_down_ = down;
  return mode_;
}

FalconDriver::FalconDriver(FalconLog log, const FalconSpec& spec)
    : log_(std::move(log)), mapping_(spec) {}

ToolCommands with_bench_torches(ToolCommands commands, const std::vector<HeatPass>& heat_passes,
                                double t) {
  for (const BurnerCommand& burner : evaluate_tool_paths({}, heat_passes, t).burners)
    commands.burners.push_back(burner);
  return commands;
}

}  // namespace gs::falcon
