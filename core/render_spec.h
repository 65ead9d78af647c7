// What a frame is drawn with: the camera path, the light and the renderer's settings, in SI units.
// They live in core/ (as sim_spec.h does for the simulation) so that io/ parses them and render/
// reads them without render/ depending on io/.
#pragma once

#include <array>
#include <vector>

#include "core/vec3.h"

namespace gs {

struct CameraKeyframe {
  double time = 0;                      // [s]
  Vec3d position = {0.0, -0.08, 0.03};  // [m]
  Vec3d target = {0.0, 0.0, 0.02};      // [m]
};

struct CameraSpec {
  std::vector<CameraKeyframe> keyframes = {CameraKeyframe{}};
  Vec3d up = {0, 0, 1};
  double fov_deg = 35.0;  // [deg] vertical field of view
};

struct LightKeyframe {
  double time = 0;                       // [s]
  Vec3d position = {0.05, -0.05, 0.08};  // [m]
};

struct LightSpec {
  std::vector<LightKeyframe> keyframes = {LightKeyframe{}};
  std::array<double, 3> color = {1, 1, 1};  // [-] linear RGB
  double ambient = 0.08;                    // [-]
};

enum class GlowMode { kThesis, kCie, kOff };
enum class GlChoice { kAuto, kEgl, kOsmesa };

struct RenderSpec {
  bool enabled = true;
  int width = 256, height = 256;  // [px]
  int volume_resolution = 128;    // [voxels] along the longest side
  double iso = 0.5;               // [-] iso threshold on the normalised density
  double step = 1.0;              // [voxels] ray-march step
  GlowMode glow = GlowMode::kCie;
  double exposure = 1.0;                                       // [-] cie mode
  double thesis_q = 0.0005;                                    // [-] thesis mode
  std::array<double, 3> wavelengths_nm = {700, 546.1, 435.8};  // thesis mode R, G, B
  std::array<double, 3> background = {0, 0, 0};                // [-] sRGB
  // [-] surface shading added over glow and background
  std::array<double, 3> glass_color = {0.2, 0.21, 0.23};
  double specular = 0.8, shininess = 60.0;
  GlChoice gl = GlChoice::kAuto;
};

}  // namespace gs
