#pragma once
// The bench report's CSV as the tests read it, written from the format (RFC 4180's subset the
// report writes: a quoted field may hold commas and doubled quotes, never a newline), not with the
// tool's own reader.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace texmap::test {

using CsvRows = std::vector<std::map<std::string, std::string>>;

// The rows as column name -> field; a row whose field count differs from the header's fails the
// test and is left out.
inline CsvRows readReportCsv(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    CsvRows rows;
    auto split = [](const std::string& l) {
        std::vector<std::string> fields(1);
        bool quoted = false;
        for (size_t i = 0; i < l.size(); ++i) {
            if (quoted && l[i] == '"' && i + 1 < l.size() && l[i + 1] == '"') {
                fields.back() += '"';
                ++i;
            } else if (l[i] == '"') {
                quoted = !quoted;
            } else if (l[i] == ',' && !quoted) {
                fields.emplace_back();
            } else {
                fields.back() += l[i];
            }
        }
        return fields;
    };
    if (!std::getline(in, line)) return rows;
    const std::vector<std::string> header = split(line);
    while (std::getline(in, line)) {
        const auto fields = split(line);
        if (fields.size() != header.size()) {
            ADD_FAILURE() << path << ": a row has " << fields.size() << " fields, the header "
                          << header.size();
            continue;
        }
        std::map<std::string, std::string> row;
        for (size_t i = 0; i < header.size(); ++i) row[header[i]] = fields[i];
        rows.push_back(row);
    }
    return rows;
}

}  // namespace texmap::test
