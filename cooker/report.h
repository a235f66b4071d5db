// report.h - what the cooker tells its user: -v statistics, the JSON report, the depfile.
#pragma once

#include <cstdio>

#include "cook.h"

namespace ppom::cook {

// gltfpack-style `input:` / `output:` lines.
void printStatistics(std::FILE* out, const Settings& settings, const CookResult& result);
Json reportJson(const Settings& settings, const CookResult& result);
// Written atomically (temporary file, then rename). A failed cook's report adds "message".
void writeReport(const std::string& path, const Settings& settings, const CookResult& result);
// cook(), plus the -r report (settings.reportPath) of a failed cook, with its status and message:
// cook() writes the report of a successful cook itself. A report that cannot be written becomes a
// warning; the result keeps the cook's own status.
CookResult cookAndReport(const Settings& settings);
// Make/Ninja depfile: `output: input dependencies...`, spaces escaped.
void writeDepfile(const std::string& path, const std::string& target, const std::vector<std::string>& dependencies);

}  // namespace ppom::cook
