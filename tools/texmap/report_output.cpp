#include "report_output.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/file_access.h"

namespace texmap::report {

const std::vector<std::string> kColumns = {
    "point",           "points_total",  "shard",        "scene",      "knob",
    "truth",           "setting",       "group",        "x",          "width",
    "height",          "spp",           "overrides",    "defects",    "frames",
    "gpu_ms",          "gpu_ms_q1",     "gpu_ms_q3",    "gpu_ms_min", "gpu_ms_max",
    "wall_ms",         "build_ms",      "point_ms",     "rmse_255",   "p999_255",
    "max_255",         "nan_pixels",    "truth_k",      "truth_ms",   "truth_key",
    "truth_overrides", "conv_rmse_255", "conv_max_255", "pareto"};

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
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path(), ec);
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        if (!out) return makeError("cannot write " + temporary);
    }
    fs::rename(temporary, path, ec);
    if (ec) return makeError("cannot rename " + temporary + ": " + ec.message());
    return Ok{};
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

void markPareto(Table& table) {
    // The scene's main size: the largest drawn (anisotropy is drawn smaller).
    std::map<std::string, double> mainPixels;
    for (const Row& r : table.rows)
        mainPixels[field(r, "scene")] =
            std::max(mainPixels[field(r, "scene")], number(r, "width") * number(r, "height"));
    auto eligible = [&](const Row& r) {
        const std::string& truth = field(r, "truth");
        return (truth == "fixed" || truth == "finest") &&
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

std::string markdownReport(const Table& table) {
    std::ostringstream md;
    char line[512];
    md << "# texmap: error against run time\n\n"
          "Errors are in 1/255 of the sRGB-encoded value (one step of an 8-bit PNG), against each "
          "point's truth (README, \"Error against run time\"). GPU time: median of the warm "
          "frames' timestamps, [quartiles].\n";
    std::string scene;
    std::vector<const Row*> front;
    auto flushFront = [&] {
        if (scene.empty()) return;
        md << "\nPareto front (" << scene << "):";
        for (const Row* r : front)
            md << " " << field(*r, "knob") << " = " << field(*r, "setting") << " ("
               << field(*r, "gpu_ms") << " ms, RMSE " << field(*r, "rmse_255") << ");";
        md << "\n";
        front.clear();
    };
    for (const Row& r : table.rows) {
        if (field(r, "scene") != scene) {
            flushFront();
            scene = field(r, "scene");
            md << "\n## " << scene << "\n\n"
               << "| knob | setting | size | GPU ms | wall ms | RMSE | p99.9 | max | NaN | truth "
                  "| truth k4-k8 RMSE / max |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
        }
        if (field(r, "pareto") == "1") front.push_back(&r);
        std::snprintf(
            line, sizeof line,
            "| %s | %s%s | %sx%s | %s [%s-%s] | %s | %s | %s | %s | %s | %s k%s | %s / %s "
            "|\n",
            field(r, "knob").c_str(), field(r, "setting").c_str(),
            field(r, "pareto") == "1" ? " **(Pareto)**" : "", field(r, "width").c_str(),
            field(r, "height").c_str(), field(r, "gpu_ms").c_str(), field(r, "gpu_ms_q1").c_str(),
            field(r, "gpu_ms_q3").c_str(), field(r, "wall_ms").c_str(),
            field(r, "rmse_255").c_str(), field(r, "p999_255").c_str(), field(r, "max_255").c_str(),
            field(r, "nan_pixels").c_str(), field(r, "truth").c_str(), field(r, "truth_k").c_str(),
            field(r, "conv_rmse_255").empty() ? "-" : field(r, "conv_rmse_255").c_str(),
            field(r, "conv_max_255").empty() ? "-" : field(r, "conv_max_255").c_str());
        md << line;
    }
    flushFront();
    return md.str();
}

}  // namespace texmap::report
