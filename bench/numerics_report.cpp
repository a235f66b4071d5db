// numerics_report - the numerical hard cases of the shared core (tests/numerics/), measured in
// float with and without FMA contraction against the double reference, printed as markdown:
// per case the miss rate, false-hit rate and error distribution; for cooked shells the gaps and
// double hits; then a short reading generated from the figures.
//
//   numerics_report [--filter SUBSTRING] [--variant fma|nofma|both]
//
// scripts/numerics-report.sh runs it and writes docs/numerics.md.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "numerics.h"

using namespace ppom_numerics;

namespace {

std::string rate(uint64_t count, uint64_t of)
{
    if (of == 0) return "-";
    if (count == 0) return "0";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g %% (%llu)", 100.0 * double(count) / double(of), (unsigned long long)count);
    return buf;
}

std::string sci(double x, bool have = true)
{
    if (!have) return "-";
    if (x == 0.0) return "0";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1e", x);
    return buf;
}

struct Run {
    CoreApi api;
    std::vector<CaseResult> results;
    double seconds = 0.0;
};

const char* paramName(Kind k)
{
    switch (k) {
    case Kind::Triangle: return "b";
    case Kind::Patch: return "u,v";
    case Kind::Prism: return "b, w/h";
    case Kind::Gradients: return "rel.";
    case Kind::Twist: return "rel.";
    case Kind::Watertight: return "";
    }
    return "";
}

void printCaseTable(const Run& run)
{
    std::printf("### Core `%s` (%s)\n\n", run.api.name, run.api.flags);
    std::printf("| case | distribution | queries | judged | miss | false hit | wrong | non-finite | t err p99 | t err max | "
                "param | param err p99 | param err max | float floor |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|\n");
    const auto& cases = allCases();
    for (size_t i = 0; i < run.results.size(); ++i) {
        const CaseResult& r = run.results[i];
        if (r.kind == Kind::Watertight) continue;
        bool t = r.tErr.count() > 0, p = r.paramErr.count() > 0;
        std::printf("| %s | %s | %llu | %llu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", r.name.c_str(),
                    cases[i].what.c_str(), (unsigned long long)r.rays, (unsigned long long)r.judged,
                    rate(r.misses, r.judged).c_str(), rate(r.falseHits, r.judged).c_str(), rate(r.wrong, r.judged).c_str(),
                    rate(r.nonFinite, r.rays).c_str(), sci(r.tErr.p99(), t).c_str(), sci(r.tErr.max(), t).c_str(),
                    paramName(r.kind), sci(r.paramErr.p99(), p).c_str(), sci(r.paramErr.max(), p).c_str(),
                    sci(r.floor).c_str());
    }
    std::printf("\n");
}

void printWatertight(const std::vector<Run>& runs)
{
    std::printf("| case | shell | core | rays | gaps | double hits | deepest gap | furthest overlap | t err p99 | t err max |\n");
    std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
    const auto& cases = allCases();
    for (size_t i = 0; i < cases.size(); ++i) {
        if (cases[i].kind != Kind::Watertight) continue;
        for (const Run& run : runs) {
            if (i >= run.results.size()) continue;
            const CaseResult& r = run.results[i];
            if (r.name.empty()) continue;
            bool t = r.tErr.count() > 0;
            std::printf("| %s | %s | %s | %llu | %s | %s | %s | %s | %s | %s |\n", r.name.c_str(), cases[i].what.c_str(),
                        run.api.name, (unsigned long long)r.rays, rate(r.gaps, r.rays).c_str(),
                        rate(r.doubleHits, r.rays).c_str(), sci(r.worstGap).c_str(), sci(r.worstOverlap).c_str(),
                        sci(r.tErr.p99(), t).c_str(), sci(r.tErr.max(), t).c_str());
        }
    }
    std::printf("\n");
}

// Facts for the reading, computed so that they stay true when the report is regenerated.
void printReading(const std::vector<Run>& runs)
{
    std::printf("### Generated summary\n\n");
    for (const Run& run : runs) {
        std::vector<std::string> failing, nonFinite;
        const CaseResult* worstT = nullptr;
        const CaseResult* worstTNear = nullptr;
        for (const CaseResult& r : run.results) {
            if (r.name.empty()) continue;
            if (r.misses + r.falseHits + r.wrong + r.gaps + r.doubleHits > 0) {
                char buf[256];
                std::snprintf(buf, sizeof buf, "%s (miss %s, false %s, wrong %s%s%s)", r.name.c_str(),
                              rate(r.misses, r.judged).c_str(), rate(r.falseHits, r.judged).c_str(),
                              rate(r.wrong, r.judged).c_str(), r.kind == Kind::Watertight ? ", gaps " : "",
                              r.kind == Kind::Watertight ? (rate(r.gaps, r.rays) + ", double hits " + rate(r.doubleHits, r.rays)).c_str()
                                                         : "");
                failing.push_back(buf);
            }
            if (r.nonFinite > 0) nonFinite.push_back(r.name);
            if (r.tErr.count() > 0 && (!worstT || r.tErr.max() > worstT->tErr.max())) worstT = &r;
            if (r.tErr.count() > 0 && r.floor < 1e-5 && (!worstTNear || r.tErr.p99() > worstTNear->tErr.p99())) worstTNear = &r;
        }
        std::printf("- `%s` (%.1f s): ", run.api.name, run.seconds);
        if (failing.empty()) {
            std::printf("no judged query missed, hit falsely or was off by more than 1e-2 L, and no shell had a gap or a double hit.");
        } else {
            std::printf("%zu cases with judged failures: ", failing.size());
            for (size_t i = 0; i < failing.size(); ++i) std::printf("%s%s", i ? "; " : "", failing[i].c_str());
            std::printf(".");
        }
        if (!nonFinite.empty()) {
            std::printf(" Non-finite answers in:");
            for (const auto& n : nonFinite) std::printf(" %s", n.c_str());
            std::printf(".");
        } else {
            std::printf(" No NaN or infinity anywhere.");
        }
        if (worstTNear)
            std::printf(" Largest p99 t error where float has digits to spare (floor < 1e-5): %s, %.1e L.", worstTNear->name.c_str(),
                        worstTNear->tErr.p99());
        if (worstT) std::printf(" Largest t error overall: %s, %.1e L.", worstT->name.c_str(), worstT->tErr.max());
        std::printf("\n");
    }
    if (runs.size() == 2) {
        // Where FMA contraction changes the picture.
        std::vector<std::string> diffs;
        for (size_t i = 0; i < runs[0].results.size() && i < runs[1].results.size(); ++i) {
            const CaseResult &a = runs[0].results[i], &b = runs[1].results[i];
            if (a.name.empty() || b.name.empty()) continue;
            uint64_t fa = a.misses + a.falseHits + a.wrong + a.gaps + a.doubleHits;
            uint64_t fb = b.misses + b.falseHits + b.wrong + b.gaps + b.doubleHits;
            double ta = a.tErr.count() ? a.tErr.p99() : 0.0, tb = b.tErr.count() ? b.tErr.p99() : 0.0;
            bool ratio = ta > 0 && tb > 0 && (ta / tb > 4.0 || tb / ta > 4.0);
            if (fa != fb || ratio) {
                char buf[256];
                std::snprintf(buf, sizeof buf, "%s (failures %llu vs %llu, t err p99 %.1e vs %.1e)", a.name.c_str(),
                              (unsigned long long)fa, (unsigned long long)fb, ta, tb);
                diffs.push_back(buf);
            }
        }
        std::printf("- `%s` against `%s`: ", runs[0].api.name, runs[1].api.name);
        if (diffs.empty()) {
            std::printf("the same failure counts in every case and p99 t errors within a factor of 4.\n");
        } else {
            for (size_t i = 0; i < diffs.size(); ++i) std::printf("%s%s", i ? "; " : "", diffs[i].c_str());
            std::printf(".\n");
        }
    }
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv)
{
    std::string filter, variant = "both";
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--filter") && i + 1 < argc) {
            filter = argv[++i];
        } else if (!std::strcmp(argv[i], "--variant") && i + 1 < argc) {
            variant = argv[++i];
        } else {
            std::fprintf(stderr, "usage: numerics_report [--filter SUBSTRING] [--variant fma|nofma|both]\n");
            return 1;
        }
    }
    std::vector<Run> runs;
    if (variant == "both" || variant == "fma") runs.push_back({numericsCoreFma(), {}, 0.0});
    if (variant == "both" || variant == "nofma") runs.push_back({numericsCoreNoFma(), {}, 0.0});
    const auto& cases = allCases();
    for (Run& run : runs) {
        auto start = std::chrono::steady_clock::now();
        run.results.resize(cases.size());
        for (size_t i = 0; i < cases.size(); ++i) {
            if (!filter.empty() && cases[i].name.find(filter) == std::string::npos) continue;
            run.results[i] = cases[i].run(run.api);
            run.results[i].name = cases[i].name;
            run.results[i].kind = cases[i].kind;
            run.results[i].what = cases[i].what;
        }
        run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    std::printf("## Cases\n\n");
    std::printf("Errors are in units of the case's feature size L (edge length): `t err` is the distance along the unit ray "
                "between the core's answer and the reference's; `param` is the largest barycentric / patch-parameter error "
                "(prisms: barycentrics and w over the prism's height), or the relative error of the gradients / twist. "
                "`float floor` is one float rounding of the case's largest coordinate or camera distance, in units of L: "
                "no float code can do much better than a small multiple of it. Rates are of the judged queries (non-finite: of "
                "all); `-` means nothing to measure.\n\n");
    for (const Run& run : runs) {
        // Skip tables with nothing in them (a filter that left no non-shell case).
        bool any = false;
        for (const CaseResult& r : run.results) any |= !r.name.empty() && r.kind != Kind::Watertight;
        if (any) printCaseTable(run);
    }
    bool shells = false;
    for (const CaseResult& r : runs.empty() ? std::vector<CaseResult>{} : runs[0].results) shells |= !r.name.empty() && r.kind == Kind::Watertight;
    if (shells) {
        std::printf("## Watertightness of cooked shells\n\n");
        std::printf("Rays through every shared slab of a cooked shell (9 points along the edge, the end ones on the shared "
                    "vertices' rulings, at 6 heights including both prisms' bottoms and tops; 2 of 3 rays at 0.1 .. 1.5 rad "
                    "to the surface, 1 of 3 grazing), against every prism. A gap: a stretch of the reference's union of prism "
                    "segments that no core segment covers and that reaches deeper than 1e-4 L (far from the origin: 16 "
                    "roundings) into its prism; a double hit: a stretch two core segments share beyond what their reference "
                    "segments share, lying that far outside one of the two prisms. `deepest gap` and `furthest overlap` are "
                    "the worst of these depths, in units of L.\n\n");
        printWatertight(runs);
    }
    printReading(runs);
    return 0;
}
