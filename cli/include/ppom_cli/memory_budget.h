// memory_budget.h - the --memory-budget option, the same on every program that reads a file
// (ppom-cook, ppom-render, ppom-reference, ppom-bake, ppom-validate, ppom-viewer): MiB of decoded
// data a file may declare; larger files are refused before anything is allocated.
#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace ppom::cli {

// Adds --memory-budget to `app`; `bytes` holds the default and receives the value.
inline CLI::Option* addMemoryBudgetOption(CLI::App& app, uint64_t& bytes)
{
    return app
        .add_option_function<double>(
            "--memory-budget", [&bytes](double mib) { bytes = uint64_t(mib * 1048576.0); },
            "MiB; files that declare more decoded data are refused before allocating (default " +
                std::to_string(bytes >> 20) + ")")
        ->check(CLI::PositiveNumber);
}

}  // namespace ppom::cli
