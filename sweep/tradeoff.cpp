#include "sweep/tradeoff.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"

namespace gs::sweep {
namespace {

namespace fs = std::filesystem;

bool finite(const TradeoffPoint& p) {
  return std::isfinite(p.cost) && std::isfinite(p.error);
}

// The CSV cell as a number; NaN when empty or not one.
double cell_number(const std::string& text) {
  if (text.empty()) return NAN;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end && *end == '\0' ? v : NAN;
}

std::size_t column(const SweepTables& t, const std::string& name) {
  const auto it = std::find(t.header.begin(), t.header.end(), name);
  if (it == t.header.end()) throw InputError("the sweep's table has no column '" + name + "'");
  return std::size_t(it - t.header.begin());
}

}  // namespace

std::vector<bool> pareto_front(const std::vector<TradeoffPoint>& points) {
  std::vector<bool> on(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!finite(points[i])) continue;
    on[i] = true;
    for (std::size_t j = 0; j < points.size() && on[i]; ++j) {
      const TradeoffPoint &a = points[i], &b = points[j];
      if (j == i || !finite(b)) continue;
      if (b.cost <= a.cost && b.error <= a.error && (b.cost < a.cost || b.error < a.error))
        on[i] = false;
    }
  }
  return on;
}

const std::vector<std::string>& tradeoff_error_columns() {
  static const std::vector<std::string> columns(std::begin(kReferenceColumns),
                                                std::end(kReferenceColumns));
  return columns;
}

void write_tradeoff(const SweepPlan& plan, const SweepTables& t, const std::string& error_column) {
  if (plan.reference < 0)
    throw InputError(plan.spec.path +
                     ": a trade-off needs a reference case (reference: {key: value, ...}, "
                     "docs/sweep.md)");
  const std::size_t wall = column(t, "wall_time_s"), err = column(t, error_column),
                    status = column(t, "status");
  std::vector<TradeoffPoint> points(plan.cases.size(), {NAN, NAN});
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    if (int(i) == plan.reference || t.csv[i][status] != "completed") continue;
    points[i] = {cell_number(t.csv[i][wall]), std::abs(cell_number(t.csv[i][err]))};
  }
  const std::vector<bool> front = pareto_front(points);

  std::vector<std::string> header{"case"};
  for (const std::string& k : plan.keys) header.push_back(k);
  header.insert(header.end(), {"status", "wall_time_s", error_column, "front"});
  std::string csv, md = "# Trade-off of " + plan.spec.path + ": " + error_column +
                        " against wall time\n\nReference case " + plan.cases[plan.reference].id +
                        ". Front: no other case is both as fast and as accurate (fastest first):";
  std::vector<std::size_t> by_cost;
  for (std::size_t i = 0; i < plan.cases.size(); ++i)
    if (front[i]) by_cost.push_back(i);
  std::sort(by_cost.begin(), by_cost.end(),
            [&](std::size_t a, std::size_t b) { return points[a].cost < points[b].cost; });
  for (std::size_t k = 0; k < by_cost.size(); ++k) {
    md += k > 0 ? ", " : " ";
    md += plan.cases[by_cost[k]].id;
  }
  md += ".\n\n";
  // CSV at full precision and Markdown at 4 digits, as sweep.csv and sweep.md.
  auto line = [&](const std::vector<std::string>& csv_cells,
                  const std::vector<std::string>& md_cells) {
    md += "|";
    for (std::size_t c = 0; c < csv_cells.size(); ++c) {
      if (c > 0) csv += ',';
      csv += csv_cell(csv_cells[c]);
      md += ' ';
      md += markdown_cell(md_cells[c]);
      md += " |";
    }
    csv += "\n";
    md += "\n";
  };
  line(header, header);
  md += "|";
  for (std::size_t c = 0; c < header.size(); ++c) md += " --- |";
  md += "\n";
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const char* mark = int(i) == plan.reference ? "reference" : front[i] ? "front" : "";
    auto cells = [&](const std::vector<std::string>& row) {
      std::vector<std::string> out{plan.cases[i].id};
      for (const auto& [key, value] : plan.cases[i].values) out.push_back(value);
      const std::string& e = row[err];
      out.insert(out.end(), {row[status], row[wall], e.starts_with('-') ? e.substr(1) : e, mark});
      return out;
    };
    line(cells(t.csv[i]), cells(t.markdown[i]));
  }
  ensure_output_directory(plan.spec.out);
  write_file_atomically((fs::path(plan.spec.out) / "tradeoff.csv").string(), csv);
  write_file_atomically((fs::path(plan.spec.out) / "tradeoff.md").string(), md);
}

}  // namespace gs::sweep
