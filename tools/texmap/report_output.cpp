#include "report_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "atomic_file.h"
#include "core/file_access.h"
#include "report_error.h"

namespace texmap::report {

const std::vector<std::string> kColumns = {
    "point",           "points_total",  "shard",        "scene",       "knob",
    "truth",           "setting",       "group",        "x",           "width",
    "height",          "spp",           "overrides",    "defects",     "frames",
    "gpu_ms",          "gpu_ms_q1",     "gpu_ms_q3",    "gpu_ms_min",  "gpu_ms_max",
    "wall_ms",         "build_ms",      "point_ms",     "rmse_255",    "p999_255",
    "max_255",         "nan_pixels",    "truth_k",      "truth_ms",    "truth_key",
    "truth_overrides", "conv_rmse_255", "conv_max_255", "truth_phase", "truth_rmse_255",
    "resolved",        "pareto"};

namespace {

std::string quoted(const std::string& field) {
    if (field.find_first_of(",\"\n") == std::string::npos) return field;
    std::string out = "\"";
    for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

// RFC 4180 fields of one record starting at `at` (which moves past it); false at the end.
bool parseRecord(const std::string& text, size_t& at, std::vector<std::string>& fields) {
    fields.clear();
    if (at >= text.size()) return false;
    std::string field;
    bool inQuotes = false;
    for (; at < text.size(); ++at) {
        const char c = text[at];
        if (inQuotes) {
            if (c == '"' && at + 1 < text.size() && text[at + 1] == '"') {
                field += '"';
                ++at;
            } else if (c == '"') {
                inQuotes = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            inQuotes = true;
        } else if (c == ',') {
            fields.push_back(field);
            field.clear();
        } else if (c == '\n') {
            ++at;
            break;
        } else if (c != '\r') {
            field += c;
        }
    }
    fields.push_back(field);
    return true;
}

double number(const Row& r, const char* column) {
    auto it = r.find(column);
    return it == r.end() || it->second.empty() ? 0.0 : std::strtod(it->second.c_str(), nullptr);
}

const std::string& field(const Row& r, const char* column) {
    static const std::string empty;
    auto it = r.find(column);
    return it == r.end() ? empty : it->second;
}

}  // namespace

Status writeText(const std::string& path, const std::string& text) {
    return writeFileAtomically(path, text);
}

Status writeCsv(const std::string& path, const Table& table) {
    std::ostringstream out;
    for (size_t i = 0; i < kColumns.size(); ++i) out << (i ? "," : "") << kColumns[i];
    out << "\n";
    for (const Row& row : table.rows) {
        for (size_t i = 0; i < kColumns.size(); ++i)
            out << (i ? "," : "") << quoted(field(row, kColumns[i].c_str()));
        out << "\n";
    }
    return writeText(path, out.str());
}

Result<Table> readCsv(const std::string& path) {
    if (auto why = unreadableFileReason(path)) return makeError(path + ": cannot open: " + *why);
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError(path + ": cannot open");
    std::stringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    size_t at = 0;
    std::vector<std::string> header, fields;
    if (!parseRecord(text, at, header) || header != kColumns)
        return makeError(path +
                         ": not a texmap report CSV (its header differs from this "
                         "texmap's columns)");
    Table table;
    for (int line = 2; parseRecord(text, at, fields); ++line) {
        if (fields.size() == 1 && fields[0].empty()) continue;
        if (fields.size() != kColumns.size())
            return makeError(path + ":" + std::to_string(line) + ": expected " +
                             std::to_string(kColumns.size()) + " fields, got " +
                             std::to_string(fields.size()));
        Row row;
        for (size_t i = 0; i < kColumns.size(); ++i) row[kColumns[i]] = fields[i];
        table.rows.push_back(std::move(row));
    }
    return table;
}

Result<Table> mergeTables(const std::vector<Table>& shards) {
    Table merged;
    std::set<long> seen;
    long total = -1;
    for (const Table& t : shards)
        for (const Row& r : t.rows) {
            const long point = std::strtol(field(r, "point").c_str(), nullptr, 10);
            const long rowTotal = std::strtol(field(r, "points_total").c_str(), nullptr, 10);
            if (total >= 0 && rowTotal != total)
                return makeError("the shards come from different sweeps (" + std::to_string(total) +
                                 " and " + std::to_string(rowTotal) + " points)");
            total = rowTotal;
            if (!seen.insert(point).second)
                return makeError("point " + std::to_string(point) + " appears twice");
            merged.rows.push_back(r);
        }
    std::string missing;
    int count = 0;
    for (long p = 0; p < total; ++p)
        if (!seen.count(p) && count++ < 10)
            missing += (missing.empty() ? "" : ", ") + std::to_string(p);
    if (count > 0)
        return makeError(std::to_string(count) + " of " + std::to_string(total) +
                         " points are missing (a shard did not finish?): " + missing +
                         (count > 10 ? ", ..." : ""));
    std::sort(merged.rows.begin(), merged.rows.end(),
              [](const Row& a, const Row& b) { return number(a, "point") < number(b, "point"); });
    return merged;
}

void markResolved(Table& table) {
    // The truth's own error of each scene at each size: its fixed truth's twin estimate.
    std::map<std::string, std::string> sceneTruthError;
    auto sceneSize = [](const Row& r) {
        return field(r, "scene") + " " + field(r, "width") + "x" + field(r, "height");
    };
    for (const Row& r : table.rows)
        if (field(r, "truth") == "fixed" && !field(r, "conv_rmse_255").empty())
            sceneTruthError.emplace(sceneSize(r), field(r, "conv_rmse_255"));
    for (Row& r : table.rows) {
        double truthError = std::nan("");
        if (field(r, "truth") == "same-samples") {
            truthError = sameSamplesTruthError();
        } else if (!field(r, "conv_rmse_255").empty()) {
            truthError = number(r, "conv_rmse_255");
        } else if (auto it = sceneTruthError.find(sceneSize(r)); it != sceneTruthError.end()) {
            // A finest-setting or own-setting truth: the same sample pattern on the same scene
            // at the same size as the fixed truth, whose estimate stands for it (their twins
            // would cost a quarter of the dearest truths again).
            truthError = std::strtod(it->second.c_str(), nullptr);
        }
        if (std::isnan(truthError)) {
            r["truth_rmse_255"] = "";
            r["resolved"] = "";  // not known: no estimate of the truth's own error
            continue;
        }
        char text[32];
        std::snprintf(text, sizeof text, "%.4g", truthError);
        r["truth_rmse_255"] = text;
        r["resolved"] = resolvedAgainst(number(r, "rmse_255"), truthError) ? "1" : "0";
    }
}

void markPareto(Table& table) {
    markResolved(table);
    // The scene's main size: the largest drawn (anisotropy is drawn smaller).
    std::map<std::string, double> mainPixels;
    for (const Row& r : table.rows)
        mainPixels[field(r, "scene")] =
            std::max(mainPixels[field(r, "scene")], number(r, "width") * number(r, "height"));
    auto eligible = [&](const Row& r) {
        const std::string& truth = field(r, "truth");
        return (truth == "fixed" || truth == "finest") && field(r, "resolved") == "1" &&
               number(r, "width") * number(r, "height") == mainPixels[field(r, "scene")];
    };
    for (Row& r : table.rows) {
        if (!eligible(r)) {
            r["pareto"] = "0";
            continue;
        }
        bool beaten = false;
        for (const Row& o : table.rows) {
            if (&o == &r || !eligible(o) || field(o, "scene") != field(r, "scene")) continue;
            const double t = number(o, "gpu_ms"), e = number(o, "rmse_255");
            const double rt = number(r, "gpu_ms"), re = number(r, "rmse_255");
            if (t <= rt && e <= re && (t < rt || e < re)) beaten = true;
        }
        r["pareto"] = beaten ? "0" : "1";
    }
}

namespace {

// The scene's truth and its own error, per size of its fixed truth (anisotropy is drawn
// smaller).
std::string truthLine(const std::vector<const Row*>& rows) {
    std::ostringstream out;
    std::set<std::string> sizes;
    for (const Row* r : rows) {
        if (field(*r, "truth") != "fixed" || field(*r, "conv_rmse_255").empty()) continue;
        const std::string size = field(*r, "width") + "x" + field(*r, "height");
        if (!sizes.insert(size).second) continue;
        const int k = std::atoi(field(*r, "truth_k").c_str());
        out << (sizes.size() == 1 ? "Truth: " : "; ") << k << " x " << k
            << " samples per pixel (phase " << field(*r, "truth_phase") << ") at " << size
            << ", its own error (" << k / 2 << " x " << k / 2
            << " of its samples against all) RMSE " << field(*r, "conv_rmse_255") << " / max "
            << field(*r, "conv_max_255") << ": resolved from RMSE "
            << std::strtod(field(*r, "conv_rmse_255").c_str(), nullptr) * kResolvedFactor;
    }
    if (sizes.empty()) return "Truth: no estimate of its own error in this run (no fixed knob).\n";
    out << ".\n";
    return out.str();
}

const char* resolvedCell(const Row& r) {
    const std::string& v = field(r, "resolved");
    return v == "1" ? "yes" : v == "0" ? "**no**" : "?";
}

void sceneSection(std::ostringstream& md, const std::string& scene,
                  const std::vector<const Row*>& rows) {
    char line[640];
    md << "\n## " << scene << "\n\n"
       << truthLine(rows) << "\n"
       << "| knob | setting | size | GPU ms | wall ms | RMSE | p99.9 | max | NaN | truth | truth's "
          "own RMSE / max | resolved |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<const Row*> front, unresolved;
    for (const Row* row : rows) {
        const Row& r = *row;
        if (field(r, "pareto") == "1") front.push_back(&r);
        if (field(r, "resolved") != "1") unresolved.push_back(&r);
        std::snprintf(
            line, sizeof line,
            "| %s | %s%s | %sx%s | %s [%s-%s] | %s | %s | %s | %s | %s | %s k%s | %s / %s | %s "
            "|\n",
            field(r, "knob").c_str(), field(r, "setting").c_str(),
            field(r, "pareto") == "1" ? " **(Pareto)**" : "", field(r, "width").c_str(),
            field(r, "height").c_str(), field(r, "gpu_ms").c_str(), field(r, "gpu_ms_q1").c_str(),
            field(r, "gpu_ms_q3").c_str(), field(r, "wall_ms").c_str(),
            field(r, "rmse_255").c_str(), field(r, "p999_255").c_str(), field(r, "max_255").c_str(),
            field(r, "nan_pixels").c_str(), field(r, "truth").c_str(), field(r, "truth_k").c_str(),
            field(r, "truth_rmse_255").empty() ? "-" : field(r, "truth_rmse_255").c_str(),
            field(r, "conv_max_255").empty() ? "-" : field(r, "conv_max_255").c_str(),
            resolvedCell(r));
        md << line;
    }
    md << "\nPareto front (" << scene << ", resolved points only):";
    for (const Row* r : front)
        md << " " << field(*r, "knob") << " = " << field(*r, "setting") << " ("
           << field(*r, "gpu_ms") << " ms, RMSE " << field(*r, "rmse_255") << ");";
    md << "\n";
    if (unresolved.empty()) return;
    md << "\nUnresolved (" << scene << ": RMSE under " << kResolvedFactor
       << "x the truth's own error, on no front):";
    for (const Row* r : unresolved)
        md << " " << field(*r, "knob") << " = " << field(*r, "setting") << " (RMSE "
           << field(*r, "rmse_255") << " against the truth's own "
           << (field(*r, "truth_rmse_255").empty() ? "?" : field(*r, "truth_rmse_255")) << ");";
    md << "\n";
}

}  // namespace

std::string markdownReport(const Table& table) {
    std::ostringstream md;
    md << "# texmap: error against run time\n\n"
          "Errors are in 1/255 of the sRGB-encoded value (one step of an 8-bit PNG), against each "
          "point's truth (README, \"Error against run time\"). GPU time: median of the warm "
          "frames' timestamps, [quartiles]. A point is resolved when its RMSE is at least "
       << kResolvedFactor
       << "x the truth's own error (docs/report/reading-the-plots.md): the Pareto fronts hold "
          "resolved points only.\n";
    std::string scene;
    std::vector<const Row*> rows;
    for (const Row& r : table.rows) {
        if (field(r, "scene") != scene && !rows.empty()) {
            sceneSection(md, scene, rows);
            rows.clear();
        }
        scene = field(r, "scene");
        rows.push_back(&r);
    }
    if (!rows.empty()) sceneSection(md, scene, rows);
    return md.str();
}

}  // namespace texmap::report
