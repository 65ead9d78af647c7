#include "sweep/sweep_run.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "sweep/case_folder.h"
#include "sweep/sweep_table.h"

namespace gs::sweep {

int run_sweep(const SweepPlan& plan, const CaseRunner& run_case, const SweepOptions& options) {
  std::vector<std::size_t> todo;
  std::vector<CaseRun> runs(plan.cases.size());
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    runs[i].resumed = case_finished(plan, plan.cases[i]);
    if (!runs[i].resumed) todo.push_back(i);
  }
  std::atomic<int> interrupted_code{0};
  auto run = [&](std::size_t k) {
    const SweepCase& c = plan.cases[todo[k]];
    const auto start = std::chrono::steady_clock::now();
    int code = 1;
    try {
      prepare_case(plan, c);
      code = run_case(c, case_dir(plan, c));
    } catch (const std::exception& e) {
      try {
        record_failure(plan, c, std::string("failed: ") + e.what());
      } catch (const std::exception&) {
      }
    }
    if (code >= 128) interrupted_code = code;
    if (!options.quiet)
      std::fprintf(stderr, "glasssim sweep: case %zu of %zu (%s): exit %d after %.1f s\n",
                   todo[k] + 1, plan.cases.size(), c.id.c_str(), code,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return code;
  };
  if (!options.quiet && todo.size() < plan.cases.size())
    std::fprintf(stderr, "glasssim sweep: %zu of %zu cases finished earlier, not run again\n",
                 plan.cases.size() - todo.size(), plan.cases.size());
  const Dispatched d = dispatch_cases(todo.size(), options.jobs, run, options.start_worker);
  if (!d.root) return 0;
  for (std::size_t k = 0; k < todo.size(); ++k) runs[todo[k]].rank = d.ran_by[k];
  const SweepTables tables = gather_tables(plan, runs);
  write_tables(plan, tables);
  const std::filesystem::path out(plan.spec.out);
  if (!options.quiet)
    std::fprintf(stderr, "glasssim sweep: %d of %zu cases completed; %s, %s\n", tables.completed,
                 plan.cases.size(), (out / "sweep.csv").string().c_str(),
                 (out / "sweep.md").string().c_str());
  options.after_tables(tables);
  if (d.interrupted) return interrupted_code > 0 ? interrupted_code.load() : 130;
  return tables.completed == static_cast<int>(plan.cases.size()) ? 0 : 1;
}

}  // namespace gs::sweep
