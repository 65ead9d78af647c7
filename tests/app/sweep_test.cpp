// `glasssim sweep`: four cases of tiny.yaml (a grid of two temperatures times two zipped time
// steps), the values of their CSV rows against what the cases must give, a resumed sweep that runs
// only the unfinished case, a sweep killed (SIGKILL) between cases whose finished cases are not run
// again, file:line:col errors, and (with MPI built) two ranks sharing the cases as a work queue.
// With --jobs 2 (cases in child processes, two at a time): the same rows as one job, a slow case
// that holds up no other, a killed sweep that resumes, and two MPI ranks of two jobs each.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "tests/app/csv_rows.h"
#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace fs = std::filesystem;

std::string sweep_file(const fs::path& dir) {
  return write_file(dir / "tiny-sweep.yaml",
                    "base: " + std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml\n" +
                        "out: " + (dir / "out").string() + "\n" +
                        "set: {solver.steps: 20, outputs.frame_every: 0, solver.backend: cpu}\n"
                        "grid:\n"
                        "  body.temperature: [1300, 1310]\n"
                        "zip:\n"
                        "  solver.dt: [2.0e-5, 1.0e-5]\n"
                        "reference: {body.temperature: 1300, solver.dt: 1.0e-5}\n"
                        "compare: {frame: 0}\n");
}

void expect_four_cases(const std::vector<Row>& rows) {
  ASSERT_EQ(rows.size(), 4u);
  const char* ids[] = {
      "body.temperature=1300,solver.dt=2.0e-5", "body.temperature=1300,solver.dt=1.0e-5",
      "body.temperature=1310,solver.dt=2.0e-5", "body.temperature=1310,solver.dt=1.0e-5"};
  for (int i = 0; i < 4; ++i) {
    const Row& r = rows[i];
    EXPECT_EQ(r.at("case"), ids[i]);
    EXPECT_EQ(r.at("status"), "completed");
    EXPECT_EQ(r.at("steps"), "20");
    EXPECT_EQ(r.at("particles"), "216");
    const double dt = i % 2 == 0 ? 2e-5 : 1e-5;
    EXPECT_NEAR(std::stod(r.at("simulated_time_s")), 20 * dt, 1e-12);
    // Frame 0 is the initial state: same places, and 10 degC warmer in the 1310 cases.
    EXPECT_EQ(std::stod(r.at("hausdorff_m")), 0.0);
    EXPECT_NEAR(std::stod(r.at("temperature_l2_degC")), i < 2 ? 0.0 : 10.0, 1e-3);
    EXPECT_EQ(r.at("pieces"), "1");
  }
}

TEST(Sweep, FourCasesGiveTheirRowsAndAResumeRunsOnlyTheUnfinished) {
  const fs::path dir = scratch_dir("sweep");
  const std::string file = sweep_file(dir);
  const Result r = run_glasssim("sweep " + file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<Row> rows = read_csv(dir / "out" / "sweep.csv");
  expect_four_cases(rows);
  for (const Row& row : rows) EXPECT_EQ(row.at("rank"), "0");
  EXPECT_TRUE(fs::exists(dir / "out" / "sweep.md"));
  EXPECT_TRUE(fs::exists(dir / "out" / "body.temperature=1310_solver.dt=1.0e-5" / "tiny.h5"));

  // The third case never finished (killed before its report): only it runs again.
  fs::remove(dir / "out" / "body.temperature=1310_solver.dt=2.0e-5" / "report.json");
  const Result again = run_glasssim("sweep " + file);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("3 of 4 cases finished earlier"), std::string::npos) << again.output;
  rows = read_csv(dir / "out" / "sweep.csv");
  expect_four_cases(rows);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(rows[i].at("rank"), i == 2 ? "0" : "earlier");
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool completed_report(const fs::path& path) {
  return bytes_of(path).find("\"status\": \"completed\"") != std::string::npos;
}

// A sweep of tiny.yaml over `cases` body temperatures 1300, 1301, ... degC (case folders
// body.temperature=1300, ...), each `steps` steps long.
std::string kill_sweep_file(const fs::path& dir, int cases, int steps, const std::string& set) {
  std::string temperatures;
  for (int i = 0; i < cases; ++i) temperatures += (i ? ", " : "") + std::to_string(1300 + i);
  return write_file(dir / "kill-sweep.yaml",
                    "base: " + std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml\n" +
                        "out: " + (dir / "out").string() + "\n" + "set: {solver.steps: " +
                        std::to_string(steps) + ", outputs.frame_every: 0, solver.backend: cpu" +
                        set + "}\ngrid:\n  body.temperature: [" + temperatures + "]\n");
}

fs::path case_report(const fs::path& dir, int i) {
  return dir / "out" / ("body.temperature=" + std::to_string(1300 + i)) / "report.json";
}

// Runs `glasssim sweep ARGS` and SIGKILLs it as soon as the first case has its report: the sweep
// is then inside a later case.
void kill_sweep_after_its_first_case(const fs::path& dir, const std::string& args) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string command = "exec " + std::string(GS_GLASSSIM_EXE) + " sweep " + args + " > " +
                                (dir / "killed.log").string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!completed_report(case_report(dir, 0)) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status))
      << "the sweep ended before the kill: " << bytes_of(dir / "killed.log");
}

// After the kill: some but not all of the `cases` had finished; `glasssim sweep ARGS` again runs
// only the others, and every row says completed after `steps` steps, the finished ones "earlier"
// with the report (its wall time included) the killed sweep wrote.
void expect_the_resume_runs_only_the_unfinished(const fs::path& dir, const std::string& args,
                                                int cases, int steps) {
  std::map<int, std::string> finished;  // case index -> its report's bytes
  for (int i = 0; i < cases; ++i)
    if (completed_report(case_report(dir, i))) finished[i] = bytes_of(case_report(dir, i));
  ASSERT_GE(finished.size(), 1u);
  ASSERT_LT(finished.size(), std::size_t(cases)) << "every case had finished before the kill";

  const Result again = run_glasssim("sweep " + args);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find(std::to_string(finished.size()) + " of " + std::to_string(cases) +
                              " cases finished earlier"),
            std::string::npos)
      << again.output;
  const std::vector<Row> rows = read_csv(dir / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), std::size_t(cases));
  for (int i = 0; i < cases; ++i) {
    EXPECT_EQ(rows[i].at("status"), "completed");
    EXPECT_EQ(rows[i].at("steps"), std::to_string(steps));
    EXPECT_EQ(rows[i].at("rank"), finished.count(i) ? "earlier" : "0") << "case " << i;
    if (finished.count(i)) {
      EXPECT_EQ(bytes_of(case_report(dir, i)), finished[i]) << "case " << i;
    }
  }
}

TEST(Sweep, AKilledSweepResumesWithoutRerunningItsFinishedCases) {
  const fs::path dir = scratch_dir("sweep-kill");
  const std::string file = kill_sweep_file(dir, 4, 200, "");
  ASSERT_NO_FATAL_FAILURE(kill_sweep_after_its_first_case(dir, file));
  expect_the_resume_runs_only_the_unfinished(dir, file, 4, 200);
}

TEST(Sweep, ABadValueIsReportedWhereTheSweepFileGaveIt) {
  const fs::path dir = scratch_dir("sweep-bad");
  const std::string file =
      write_file(dir / "bad.yaml", "base: " + std::string(GS_SOURCE_DIR) +
                                       "/tests/app/tiny.yaml\ngrid:\n  solver.dt: [1.0e-5, -1]\n"
                                       "zipp: {}\n");
  const Result r = run_glasssim("sweep " + file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(file + ":4:1: unknown key 'zipp' (did you mean 'zip'?)"),
            std::string::npos)
      << r.output;
  const Result v =
      run_glasssim("sweep " + write_file(dir / "bad2.yaml", "base: " + std::string(GS_SOURCE_DIR) +
                                                                "/tests/app/tiny.yaml\ngrid:\n"
                                                                "  solver.dt: [1.0e-5, -1]\n"));
  EXPECT_EQ(v.exit_code, 2) << v.output;
  EXPECT_NE(v.output.find("bad2.yaml:3:23: solver.dt=-1: "), std::string::npos) << v.output;
  const Result j =
      run_glasssim("sweep " + write_file(dir / "jobs.yaml", "base: " + std::string(GS_SOURCE_DIR) +
                                                                "/tests/app/tiny.yaml\njobs: 0\n"));
  EXPECT_EQ(j.exit_code, 2) << j.output;
  EXPECT_NE(j.output.find("jobs.yaml:2:7: jobs: 0 is out of range (allowed: 1..256)"),
            std::string::npos)
      << j.output;
  // A step that only the finer case's spacing makes unstable stops the sweep before any case runs.
  const fs::path out = dir / "unstable-out";
  const Result u =
      run_glasssim("sweep " + write_file(dir / "unstable.yaml",
                                         "base: " + std::string(GS_SOURCE_DIR) +
                                             "/tests/app/tiny.yaml\nout: " + out.string() +
                                             "\ngrid:\n  body.spacing: [1.0e-3, "
                                             "5.0e-4]\n"));
  EXPECT_EQ(u.exit_code, 2) << u.output;
  EXPECT_NE(u.output.find("exceeds the viscous limit"), std::string::npos) << u.output;
  EXPECT_NE(u.output.find("(case body.spacing=5.0e-4)"), std::string::npos) << u.output;
  EXPECT_EQ(u.output.find("(case body.spacing=1.0e-3)"), std::string::npos) << u.output;
  EXPECT_FALSE(fs::exists(out)) << u.output;
}

// Every column but the wall time and the rates taken from it.
void expect_same_rows_but_wall_times(const std::vector<Row>& a, const std::vector<Row>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size());
    for (const auto& [column, value] : a[i]) {
      if (column == "wall_time_s" || column == "steps_per_s" || column == "particle_steps_per_s")
        continue;
      EXPECT_EQ(b[i].at(column), value) << "case " << i << ", " << column;
    }
  }
}

TEST(Sweep, TwoJobsGiveTheRowsOfOne) {
  const fs::path one = scratch_dir("sweep-jobs-1"), two = scratch_dir("sweep-jobs-2");
  const Result r1 = run_glasssim("sweep " + sweep_file(one));
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  const Result r2 = run_glasssim("sweep --jobs 2 " + sweep_file(two));
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  const std::vector<Row> rows = read_csv(two / "out" / "sweep.csv");
  expect_four_cases(rows);
  expect_same_rows_but_wall_times(read_csv(one / "out" / "sweep.csv"), rows);
}

// The slow first case (250 times the steps of each other) takes one slot; the other slot runs the
// three short cases meanwhile, so the slow case's line comes last.
TEST(Sweep, TwoJobsRunTheShortCasesWhileASlowOneRuns) {
  const fs::path dir = scratch_dir("sweep-jobs-queue");
  const std::string file = write_file(
      dir / "queue.yaml", "base: " + std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml\n" +
                              "out: " + (dir / "out").string() + "\n" +
                              "jobs: 2\n"
                              "set: {outputs.frame_every: 0, outputs.dump_every: 0, "
                              "solver.backend: cpu, solver.threads: 1}\n"
                              "zip:\n"
                              "  solver.steps: [5000, 20, 20, 20]\n"
                              "  body.temperature: [1300, 1301, 1302, 1303]\n");
  const Result r = run_glasssim("sweep " + file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::size_t slow = r.output.find("case 1 of 4"), last = r.output.find("case 4 of 4");
  ASSERT_NE(slow, std::string::npos) << r.output;
  ASSERT_NE(last, std::string::npos) << r.output;
  EXPECT_GT(slow, last) << r.output;
  for (const Row& row : read_csv(dir / "out" / "sweep.csv"))
    EXPECT_EQ(row.at("status"), "completed");
}

// Whether a process (a case's child) still names `text` on its command line.
bool process_mentions(const std::string& text) {
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = bytes_of(e.path() / "cmdline");
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    if (cmdline.find(text) != std::string::npos && cmdline.find("--run-case") != std::string::npos)
      return true;
  }
  return false;
}

// SIGKILL of a sweep of two jobs: its running children get SIGTERM (they end after their step in
// progress), the resumed sweep runs only the cases not finished.
TEST(Sweep, AKilledSweepOfTwoJobsResumes) {
  const fs::path dir = scratch_dir("sweep-jobs-kill");
  const std::string file = kill_sweep_file(dir, 6, 400, ", solver.threads: 1");
  ASSERT_NO_FATAL_FAILURE(kill_sweep_after_its_first_case(dir, "--jobs 2 " + file));
  const auto orphans_end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (process_mentions(file) && std::chrono::steady_clock::now() < orphans_end)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_FALSE(process_mentions(file)) << "a case's process outlived its killed sweep";
  expect_the_resume_runs_only_the_unfinished(dir, "--jobs 2 " + file, 6, 400);
}

#ifdef GS_MPIRUN
TEST(Sweep, TwoMpiRanksOfTwoJobsEachShareTheCases) {
  const fs::path one = scratch_dir("sweep-mpi-jobs-1"), dir = scratch_dir("sweep-mpi-jobs");
  const Result r1 = run_glasssim("sweep " + sweep_file(one));
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  const Result r = run_glasssim_with(std::string(GS_MPIRUN) + " -n 2 --oversubscribe ",
                                     "sweep --jobs 2 " + sweep_file(dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<Row> rows = read_csv(dir / "out" / "sweep.csv");
  expect_four_cases(rows);
  for (Row& row : rows) {
    EXPECT_TRUE(row.at("rank") == "0" || row.at("rank") == "1") << row.at("rank");
    row["rank"] = "0";  // the rows of one job say rank 0 throughout
  }
  expect_same_rows_but_wall_times(read_csv(one / "out" / "sweep.csv"), rows);
}

TEST(Sweep, TwoMpiRanksShareTheCases) {
  const fs::path dir = scratch_dir("sweep-mpi");
  const std::string file = sweep_file(dir);
  const Result r =
      run_glasssim_with(std::string(GS_MPIRUN) + " -n 2 --oversubscribe ", "sweep " + file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<Row> rows = read_csv(dir / "out" / "sweep.csv");
  expect_four_cases(rows);
  int by_rank[2] = {0, 0};
  for (const Row& row : rows) ++by_rank[std::stoi(row.at("rank"))];
  EXPECT_GT(by_rank[0], 0) << r.output;
  EXPECT_GT(by_rank[1], 0) << r.output;
}

// A work queue, not a fixed split: while one rank runs the slow first case (100 times the steps
// of each other), the other rank takes every other case.
TEST(Sweep, ASlowCaseHoldsUpNoOtherCaseUnderMpi) {
  const fs::path dir = scratch_dir("sweep-mpi-queue");
  const std::string file = write_file(
      dir / "queue.yaml", "base: " + std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml\n" +
                              "out: " + (dir / "out").string() + "\n" +
                              "set: {outputs.frame_every: 0, outputs.dump_every: 0, "
                              "solver.backend: cpu}\n"
                              "zip:\n"
                              "  solver.steps: [2000, 20, 20, 20]\n"
                              "  body.temperature: [1300, 1301, 1302, 1303]\n");
  const Result r =
      run_glasssim_with(std::string(GS_MPIRUN) + " -n 2 --oversubscribe ", "sweep " + file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<Row> rows = read_csv(dir / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::string slow_rank = rows[0].at("rank");
  for (int i = 1; i < 4; ++i) EXPECT_NE(rows[i].at("rank"), slow_rank) << r.output;
}
#endif

}  // namespace gs::test
