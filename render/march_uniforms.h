// The ray-march shader's uniforms (render/shaders/raymarch.glsl) for one frame: the volume's box,
// the march box, the camera, the light, the surface and glow settings.
#pragma once

#include <glad/gl.h>

#include "core/render_spec.h"
#include "render/volume_builder.h"

namespace gs::render {

constexpr int kGlowTableEntries = 512;  // [-] texels of the cie glow table

struct MarchFrame {
  const RenderSpec& spec;
  const VolumeGrid& grid;
  const VoxelBox& active;  // [voxels] where the density reaches iso/2: nothing outside shows
  const int* dims;  // [texels] (3) of the sampled texture, which a GPU volume fills from its corner
  const CameraKeyframe& camera;  // interpolated to the frame's time
  const CameraSpec& lens;
  const LightKeyframe& light;  // interpolated to the frame's time
  const LightSpec& light_spec;
  bool glow;  // false: the particles carry no temperature
};

// Uses `program` and sets its uniforms; throws InputError for a degenerate camera.
void set_march_uniforms(const GladGLContext& gl, GLuint program, const MarchFrame& frame);

}  // namespace gs::render
