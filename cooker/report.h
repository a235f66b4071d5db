// report.h - what the cooker tells its user: -v statistics, the JSON report, the depfile.
#pragma once

#include <cstdio>

#include "cook.h"

namespace ppom::cook {

// gltfpack-style `input:` / `output:` lines.
void printStatistics(std::FILE* out, const Settings& settings, const CookResult& result);
Json reportJson(const Settings& settings, const CookResult& result);
void writeReport(const std::string& path, const Settings& settings, const CookResult& result);
// Make/Ninja depfile: `output: input dependencies...`, spaces escaped.
void writeDepfile(const std::string& path, const std::string& target, const std::vector<std::string>& dependencies);

}  // namespace ppom::cook
