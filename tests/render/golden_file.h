// What a golden test does with a frame it drew: with GLASSSIM_UPDATE_GOLDENS=1
// (tools/update-goldens) it rewrites tests/golden/<name>.png and RENDERER.txt; otherwise it
// compares the frame with the golden by the metric of frame_compare.h and, on a mismatch, writes
// the frame and an amplified difference to golden-out/ in the working directory and fails naming
// both and the renderers.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "render/renderer.h"

namespace gs::render::testing {

std::filesystem::path golden_dir();  // tests/golden/ of the source tree
bool updating_goldens();             // GLASSSIM_UPDATE_GOLDENS=1

// Updates or checks golden `name` with `image` drawn by `renderer`; `out_name` names the files in
// golden-out/ (different renderers checked against one golden must not overwrite each other's).
void check_golden(const std::string& name, const std::string& out_name, const Image& image,
                  const FrameRenderer& renderer);

// Writes golden-out/<out_name>.png and .diff.png and fails the test naming both.
void write_failure(const std::string& out_name, const Image& image,
                   const std::vector<std::uint8_t>& ref);

}  // namespace gs::render::testing
