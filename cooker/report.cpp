// report.cpp - statistics lines, the JSON report and the depfile.
#include "report.h"

#include <ppom/format.h>

#include "write.h"

namespace ppom::cook {

void printStatistics(std::FILE* out, const Settings& settings, const CookResult& result)
{
    const CookStats& s = result.stats;
    std::fprintf(out, "input: %s\n", settings.input.c_str());
    std::fprintf(out, "input: %llu triangles in %llu primitives with height maps (%llu passed through)\n",
                 (unsigned long long)s.triangles, (unsigned long long)s.primitivesCooked,
                 (unsigned long long)s.primitivesPassedThrough);
    for (const auto& map : s.heightMaps) std::fprintf(out, "input: height map %s\n", map.c_str());
    std::fprintf(out, "output: %s\n", settings.output.c_str());
    std::fprintf(out, "output: %llu prisms, %llu flat triangles skipped, %llu degenerate skipped\n",
                 (unsigned long long)s.prisms, (unsigned long long)s.flatTriangles,
                 (unsigned long long)s.degenerateTriangles);
    std::fprintf(out, "output: %llu boundary edges, %llu non-manifold edges, %llu zero directions\n",
                 (unsigned long long)s.boundaryEdges, (unsigned long long)s.nonManifoldEdges,
                 (unsigned long long)s.zeroDirections);
    std::fprintf(out, "output: prism streams %llu bytes (%u bytes/prism), extrusion %llu bytes (%u bytes/vertex)\n",
                 (unsigned long long)s.bytesPrismStreams, format::kBytesPerPrism,
                 (unsigned long long)s.bytesExtrusion, format::kBytesPerVertex);
    std::fprintf(out, "output: height levels %llu bytes, file(s) %llu bytes\n", (unsigned long long)s.bytesHeightLevels,
                 (unsigned long long)s.bytesOutput);
    for (const MeshoptStream& m : s.meshopt)
        std::fprintf(out, "output: meshopt %-24s %10llu -> %10llu bytes (%llu views compressed)\n", m.name.c_str(),
                     (unsigned long long)m.bytesBefore, (unsigned long long)m.bytesAfter, (unsigned long long)m.viewsCompressed);
    for (const auto& [stage, seconds] : s.stageSeconds)
        std::fprintf(out, "time: %-14s %.3f s\n", stage.c_str(), seconds);
}

Json reportJson(const Settings& settings, const CookResult& result)
{
    const CookStats& s = result.stats;
    Json stages = Json::object();
    for (const auto& [stage, seconds] : s.stageSeconds) stages[stage] = seconds;
    Json report = {{"input", settings.input},
            {"output", settings.output},
            {"status", int(result.status)},
            {"weldTolerance", settings.weldTolerance},
            {"triangles", s.triangles},
            {"prisms", s.prisms},
            {"flatTriangles", s.flatTriangles},
            {"degenerateTriangles", s.degenerateTriangles},
            {"boundaryEdges", s.boundaryEdges},
            {"nonManifoldEdges", s.nonManifoldEdges},
            {"zeroDirections", s.zeroDirections},
            {"primitivesCooked", s.primitivesCooked},
            {"primitivesPassedThrough", s.primitivesPassedThrough},
            {"bytesPerPrism", format::kBytesPerPrism},
            {"bytesPerVertex", format::kBytesPerVertex},
            {"bytesPrismStreams", s.bytesPrismStreams},
            {"bytesExtrusion", s.bytesExtrusion},
            {"bytesHeightLevels", s.bytesHeightLevels},
            {"bytesOutput", s.bytesOutput},
            {"heightMaps", s.heightMaps},
            {"warnings", result.warnings},
            {"secondsPerStage", stages}};
    if (settings.meshoptOutput) {
        Json streams = Json::array();
        for (const MeshoptStream& m : s.meshopt)
            streams.push_back({{"stream", m.name}, {"bytesBefore", m.bytesBefore}, {"bytesAfter", m.bytesAfter},
                               {"viewsCompressed", m.viewsCompressed}});
        report["meshopt"] = streams;
    }
    // Only a failed cook has a message; a successful report stays as it always was.
    if (result.status != Status::Ok) report["message"] = result.message;
    return report;
}

void writeReport(const std::string& path, const Settings& settings, const CookResult& result)
{
    std::string text = reportJson(settings, result).dump(2) + "\n";
    writeOutputFiles({{path, std::vector<uint8_t>(text.begin(), text.end())}});
}

CookResult cookAndReport(const Settings& settings)
{
    CookResult result = cook(settings);
    if (result.status == Status::Ok || settings.reportPath.empty()) return result;
    try {
        writeReport(settings.reportPath, settings, result);
    } catch (const CookError& e) {
        // The cook's own failure stays the result (and the exit code); this one is only reported.
        result.warnings.push_back("report not written: " + e.message);
    }
    return result;
}

namespace {
std::string escapeMake(const std::string& path)
{
    std::string out;
    for (char c : path) {
        if (c == ' ' || c == '#') out += '\\';
        if (c == '$') out += '$';
        out += c;
    }
    return out;
}
}  // namespace

void writeDepfile(const std::string& path, const std::string& target, const std::vector<std::string>& dependencies)
{
    std::string text = escapeMake(target) + ":";
    for (const auto& d : dependencies) text += " \\\n  " + escapeMake(d);
    text += "\n";
    writeOutputFiles({{path, std::vector<uint8_t>(text.begin(), text.end())}});
}

}  // namespace ppom::cook
