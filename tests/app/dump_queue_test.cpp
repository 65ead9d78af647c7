// The dump's writer thread (app/dump_queue.h): frames reach the file in order and bit for bit, a
// failed frame is reported at the next write or finish with the frames before it kept, and the
// hook that runs before each frame (the run loop's wait for earlier PNGs) can fail it.
#include "app/dump_queue.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "backends/backends.h"
#include "core/error.h"
#include "io/scenario_yaml.h"
#include "tests/app/run_glasssim.h"

namespace gs::app {
namespace {

// Snapshots of tests/app/tiny.yaml (216 particles) every 5 steps on the CPU.
std::vector<Snapshot> tiny_snapshots(int count) {
  Scenario scenario = load_scenario(std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml");
  scenario.solver.backend = BackendKind::kCpu;
  std::unique_ptr<Simulation> sim = make_simulation(scenario);
  std::vector<Snapshot> snapshots;
  for (int k = 0; k < count; ++k) {
    snapshots.push_back(sim->snapshot());
    for (int s = 0; s < 5; ++s)
      sim->step(evaluate_tool_paths(scenario.tools, scenario.heat_passes,
                                    sim->time() + scenario.solver.dt));
  }
  return snapshots;
}

void expect_frame_is(const std::string& dump, int frame, const Snapshot& written) {
  const Snapshot read = read_dump_frame(dump, frame);
  EXPECT_EQ(read.step, written.step) << "frame " << frame;
  ASSERT_EQ(read.fields.size(), written.fields.size()) << "frame " << frame;
  for (const SnapshotField& field : written.fields) {
    const SnapshotField* back = read.find(field.name);
    ASSERT_NE(back, nullptr) << field.name;
    EXPECT_EQ(back->f32, field.f32) << "frame " << frame << ": " << field.name;
    EXPECT_EQ(back->f64, field.f64) << "frame " << frame << ": " << field.name;
    EXPECT_EQ(back->u32, field.u32) << "frame " << frame << ": " << field.name;
  }
}

TEST(DumpQueue, FramesReachTheFileInOrderBitForBit) {
  const std::string dump = (test::scratch_dir("dump-queue-order") / "tiny.h5").string();
  const std::vector<Snapshot> snapshots = tiny_snapshots(6);
  std::vector<int> hooks;  // the frame count each hook saw: it runs before its own frame
  DumpQueue queue(DumpWriter(dump, "name: tiny\n", "test"));
  EXPECT_EQ(queue.path(), dump);
  for (const Snapshot& s : snapshots) queue.write(s, [&] { hooks.push_back(queue.frames()); });
  queue.finish();
  EXPECT_EQ(queue.frames(), 6);
  EXPECT_EQ(hooks, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  queue.close();
  ASSERT_EQ(read_dump_info(dump).frames, 6);
  for (int f = 0; f < 6; ++f) expect_frame_is(dump, f, snapshots[f]);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const RunError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DumpQueue, AFailedFrameIsReportedAtTheNextWriteAndTheFramesBeforeItStay) {
  const std::string dump = (test::scratch_dir("dump-queue-failure") / "tiny.h5").string();
  const std::vector<Snapshot> snapshots = tiny_snapshots(3);
  Snapshot broken = snapshots[1];
  broken.count += 1;  // its fields no longer hold `count` particles
  {
    DumpQueue queue(DumpWriter(dump, "name: tiny\n", "test"));
    queue.write(snapshots[0], {});
    queue.write(broken, {});
    // The frame fails on the writer's thread: finish() says so, as does every later write.
    const std::string error = error_of([&] { queue.finish(); });
    EXPECT_NE(error.find("cannot write dump '" + dump + "' frame 1"), std::string::npos) << error;
    EXPECT_EQ(error_of([&] { queue.write(snapshots[2], {}); }), error);
    EXPECT_EQ(queue.frames(), 1);
    queue.close();
  }
  ASSERT_EQ(read_dump_info(dump).frames, 1);
  expect_frame_is(dump, 0, snapshots[0]);
}

TEST(DumpQueue, WhatTheHookThrowsFailsItsFrame) {
  const std::string dump = (test::scratch_dir("dump-queue-hook") / "tiny.h5").string();
  const std::vector<Snapshot> snapshots = tiny_snapshots(2);
  DumpQueue queue(DumpWriter(dump, "name: tiny\n", "test"));
  queue.write(snapshots[0], {});
  queue.write(snapshots[1], [] { throw RunError("cannot write 'frames/frame_000005.png'"); });
  EXPECT_EQ(error_of([&] { queue.finish(); }), "cannot write 'frames/frame_000005.png'");
  queue.close();
  EXPECT_EQ(read_dump_info(dump).frames, 1);
}

TEST(DumpQueue, ClosingWritesWhatIsQueued) {
  const std::string dump = (test::scratch_dir("dump-queue-close") / "tiny.h5").string();
  const std::vector<Snapshot> snapshots = tiny_snapshots(3);
  {
    DumpQueue queue(DumpWriter(dump, "name: tiny\n", "test"));
    for (const Snapshot& s : snapshots) queue.write(s, {});
    queue.close();
    EXPECT_EQ(queue.frames(), 3);
  }
  {
    // The destructor of an unclosed queue (a run unwinding) writes its frames too.
    DumpQueue queue(DumpWriter::append(dump));
    queue.write(snapshots[0], {});
  }
  ASSERT_EQ(read_dump_info(dump).frames, 4);
  for (int f = 0; f < 3; ++f) expect_frame_is(dump, f, snapshots[f]);
  expect_frame_is(dump, 3, snapshots[0]);
}

}  // namespace
}  // namespace gs::app
