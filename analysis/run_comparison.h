// `glasssim compare`: the error metrics between two runs, read from their dumps (and the PNG
// frames beside them), at a chosen frame of each; formulas in docs/accuracy.md.
#pragma once

#include <string>

#include "analysis/image_error.h"
#include "analysis/shape_error.h"
#include "analysis/temperature_error.h"

namespace gs::analysis {

// Which frame of each dump is compared: the last, the one nearest a simulated time (each dump's
// own, so runs with different steps compare at one time), or one index in both.
struct FrameChoice {
  enum class Kind { kLast, kTime, kIndex };
  Kind kind = Kind::kLast;
  double time = 0;  // [s] for kTime
  int index = 0;    // [-] for kIndex
};

// What one run shows alone.
struct RunFigures {
  std::string dump;
  int frame = 0;                // [-] compared frame's index
  long long step = 0;           // [-]
  double time = 0;              // [s]
  int particles = 0;            // [-]
  int pieces = 0;               // [-] connected pieces (linked at h) at the frame
  int first_split_frame = -1;   // [-] first frame with more pieces than frame 0; -1: never
  double first_split_time = 0;  // [s] its time; NaN when never
  double spike = 0;             // [m] measure_split's spike at the frame (NaN: no such point)
  std::string png;              // the frame's PNG beside the dump, "" when there is none
};

struct Comparison {
  RunFigures a, b;
  ShapeError shape;
  TemperatureError temperature;
  double split_time_difference = 0;  // [s] b - a; NaN when either never splits
  double spike_difference = 0;       // [m] b - a
  bool image_compared = false;
  std::string image_note;  // why the frames were not compared
  ImageDiff image;
};

// Everything about one run that needs no other run: its frame, pieces, first split and spike.
// Throws InputError naming the dump (missing, damaged, no such frame).
RunFigures run_figures(const std::string& dump, const FrameChoice& choice);

// Throws InputError as run_figures does.
Comparison compare_runs(const std::string& dump_a, const std::string& dump_b,
                        const FrameChoice& choice);

std::string comparison_text(const Comparison& c);
std::string comparison_json(const Comparison& c);

}  // namespace gs::analysis
