// The results of `texmap bench report` as CSV (one row per point; what tools/plot_report.py
// reads), read back and merged across shards (`texmap bench merge`), with the Pareto front per
// scene, and as a Markdown table.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/result.h"

namespace texmap::report {

// One CSV row: column name -> text. The columns, in order, are kColumns.
using Row = std::map<std::string, std::string>;
extern const std::vector<std::string> kColumns;

struct Table {
    std::vector<Row> rows;  // in point order
};

Status writeCsv(const std::string& path, const Table& table);
Result<Table> readCsv(const std::string& path);

// Joins shards: the same columns, each point once, all of 0 .. points_total - 1 present (else an
// Error naming the missing ones), sorted by point.
Result<Table> mergeTables(const std::vector<Table>& shards);

// Marks whether each point's RMSE is resolved by its truth (report_error.h, resolvedAgainst):
// column "truth_rmse_255" gets the truth's own error (the row's own twin estimate, else that of
// the scene's fixed truth at the same size, the same sample pattern; for a same-samples truth
// sameSamplesTruthError()), and "resolved" 1 or 0 (empty where no estimate is known).
void markResolved(Table& table);

// Marks the resolution (markResolved), then the Pareto front of each scene (column "pareto" = 1,
// else 0): among the resolved points drawn at the scene's main size whose truth is "fixed" or
// "finest" (the error against the scene's ideal picture), those that no other such point beats
// in both median GPU time and RMSE. An unresolved point is on no front: its error is not known
// to better than the truth's own.
void markPareto(Table& table);

// A Markdown document: per scene the truth's convergence, a table of every point, and the Pareto
// front.
std::string markdownReport(const Table& table);

// Writes `path` whole or not at all (atomic_file.h: a temporary name of its own, then a rename).
Status writeText(const std::string& path, const std::string& text);

}  // namespace texmap::report
