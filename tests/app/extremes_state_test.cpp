// Stability at the extremes (issue 13, item 4) for states a scenario file cannot describe but a
// user can feed in: a dump whose positions were edited (as with h5py) and resumed with
// `run --resume`. Coincident particles and the whole body at one point run bounded (the pair terms
// vanish at r = 0 and grow finitely as the particles part); an adaptive run whose limits then need
// less than dt_min stops with exit 1 naming the step, the particle, the field, the limit and the
// remedy, every frame dumped before it readable; particles outside the box are refused with exit 2
// and the bound that works. The table is in docs/physics.md ("Stability at the extremes").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "io/dump_hdf5.h"
#include "tests/app/extremes_case.h"

namespace gs::test {
namespace {
namespace fs = std::filesystem;

const std::string kCommon =
    " --quiet --backend cpu --set outputs.frame_every=0 --set physics.viscosity.solver=implicit ";

// Positions (x, y, z interleaved, in id order) of a float run of the 6^3 tiny scene.
using Edit = std::function<void(std::vector<float>& position)>;

struct StateCase {
  const char* name;
  const char* sets;  // --set overrides of both runs
  Edit edit;
  int exit_code;        // 0: runs bounded; 1: stops; 2: the resume is refused
  const char* message;  // exit 1 and 2: parts of the message, separated by '|'
};

void PrintTo(const StateCase& c, std::ostream* os) {
  *os << c.name;
}

// Runs the tiny scene one step, applies `edit` to the positions of its last frame and writes that
// frame as a new dump (what editing the dataset with h5py gives); returns its path.
std::string edited_dump(const fs::path& dir, const StateCase& c) {
  const Result first =
      run_glasssim("run " + kTiny + kCommon + c.sets +
                   " --set outputs.dump_every=0 --steps 1 --out " + (dir / "first").string());
  EXPECT_EQ(first.exit_code, 0) << first.output;
  const std::string source = (dir / "first" / "tiny.h5").string();
  const DumpContents info = read_dump_info(source);
  Snapshot s = read_dump_frame(source, -1);
  for (SnapshotField& f : s.fields)
    if (f.name == "position") c.edit(f.f32);
  const std::string path = (dir / "edited.h5").string();
  DumpWriter writer(path, info.scenario_yaml, info.version);
  writer.write_frame(s);
  writer.close();
  return path;
}

// Every frame of the dump reads back with finite positions and velocities; returns the last
// frame's step.
long long expect_frames_readable(const std::string& dump) {
  const DumpContents info = read_dump_info(dump);
  EXPECT_GE(info.frames, 1);
  long long last = -1;
  for (int k = 0; k < info.frames; ++k) {
    const Snapshot s = read_dump_frame(dump, k);
    for (const char* name : {"position", "velocity"})
      for (float v : s.find(name)->f32) EXPECT_TRUE(std::isfinite(v)) << name << " frame " << k;
    last = s.step;
  }
  return last;
}

class ExtremeStates : public testing::TestWithParam<StateCase> {};

TEST_P(ExtremeStates, RunBoundedStopNamingTheParticleOrAreRefused) {
  const StateCase& c = GetParam();
  const fs::path dir = scratch_dir(std::string("extremes-state-") + c.name);
  const std::string dump = edited_dump(dir, c);
  const Result r =
      run_glasssim("run " + kTiny + kCommon + c.sets + " --set outputs.dump_every=1 --resume " +
                   dump + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, c.exit_code) << r.output;
  const std::string parts = c.message;
  for (std::size_t at = 0; at < parts.size();) {
    const std::size_t end = std::min(parts.find('|', at), parts.size());
    EXPECT_NE(r.output.find(parts.substr(at, end - at)), std::string::npos)
        << parts.substr(at, end - at) << "\n"
        << r.output;
    at = end + 1;
  }
  const long long last = expect_frames_readable(dump);
  if (c.exit_code == 0) {
    EXPECT_EQ(last, 40);
    const double energy = report_number(dir / "report.json", "kinetic_energy_J");
    EXPECT_TRUE(std::isfinite(energy)) << r.output;
    EXPECT_LT(energy, kinetic_energy_bound(216, 0.1)) << r.output;
  } else if (c.exit_code == 1) {
    // "glasssim: error: step N: ...": every step before N was dumped and reads back.
    const std::size_t at = r.output.find("error: step ");
    ASSERT_NE(at, std::string::npos) << r.output;
    EXPECT_EQ(last, std::stoll(r.output.substr(at + 12)) - 1) << r.output;
  }
}

void move_onto(std::vector<float>& x, int from, int onto) {
  for (int c = 0; c < 3; ++c) x[3 * from + c] = x[3 * onto + c];
}

// The top layer (ids 180..215) onto the layer below it.
void top_layer_onto_next(std::vector<float>& x) {
  for (int i = 180; i < 216; ++i) move_onto(x, i, i - 36);
}

// Every particle at the body's centre.
void all_at_one_point(std::vector<float>& x) {
  for (std::size_t i = 0; i < x.size(); i += 3) {
    x[i] = 0;
    x[i + 1] = 0;
    x[i + 2] = 0.01f;
  }
}

const StateCase kStates[] = {
    {"coincident_pair", "--set solver.dt=auto", [](auto& x) { move_onto(x, 215, 214); }, 0, ""},
    {"coincident_layer", "", top_layer_onto_next, 0, ""},
    {"coincident_layer_dt_auto", "--set solver.dt=auto", top_layer_onto_next, 0, ""},
    {"body_at_one_point", "", all_at_one_point, 0, ""},
    {"body_at_one_point_dt_auto", "--set solver.dt=auto", all_at_one_point, 0, ""},
    {"body_at_one_point_dt_min_5e-5", "--set solver.dt=auto --set solver.dt_min=5e-5",
     all_at_one_point, 1,
     "the body force limit needs dt = |below solver.dt_min = 5e-05 s|, first bad particle |, "
     "field acceleration; remedy: "},
    {"outside_the_box", "", [](auto& x) { x[3 * 215 + 2] = 0.2f; }, 2,
     "its last frame (step 1): particle 215: position z = 0.200000003 m is outside "
     "physics.domain (z = 0..0.1 m; the largest z that works is 0.1 m); 1 particle(s) outside"},
    {"far_outside_the_box", "--set solver.dt=auto",
     [](auto& x) {
       for (int i = 0; i < 216; ++i) x[3 * i] -= 50.f;
     },
     2,
     "particle 0: position x = -50.00|m is outside physics.domain (x = -0.05..0.05 m; "
     "the smallest x that works is -0.05 m); 216 particle(s) outside"},
};

INSTANTIATE_TEST_SUITE_P(Cases, ExtremeStates, testing::ValuesIn(kStates),
                         [](const testing::TestParamInfo<StateCase>& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (ch == '-') ch = 'm';
                           return name;
                         });

}  // namespace
}  // namespace gs::test
