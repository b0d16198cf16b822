#pragma once
// `cfddem-study analyze SERIES.csv`: the statistics of studies/analysis/series_analysis.hpp for any
// CSV with a time column, as a table or JSON.
#include <CLI/CLI.hpp>

#include <functional>

namespace cfddem::study {

// Adds the subcommand to `app`; the returned callback runs it once CLI11 has parsed.
std::function<void()> add_analyze_command(CLI::App& app);

}  // namespace cfddem::study
