#include "studies/study/analyze_command.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "studies/analysis/series_analysis.hpp"

namespace cfddem::study {

namespace {
struct AnalyzeArgs {
  std::string file, window = "auto";
  analysis::AnalyzeRequest request;
  bool json = false;
};

std::string interval(const signal::Estimate& e, double level) {
  return fmt::format("{:.6g} +- {:.2g}", e.value, e.half_width(level));
}

void print_table(const analysis::SeriesAnalysis& a) {
  std::cout << fmt::format("{}: window {:.6g}-{:.6g} s ({}), {} samples every {:.3g} s{}; {:.0f} % intervals\n",
                           a.file.string(), a.begin, a.end, a.window_found ? "start-up by MSER-5" : "given", a.samples,
                           a.sample_interval, a.resampled ? " (resampled)" : "", 100 * a.level);
  std::cout << fmt::format("{:<28} {:>22} {:>22} {:>20} {:>9} {:>30} {:>12}\n", "column", "mean", "SD", "frequency (Hz)",
                           "tau_int", "99.5 % quantile [95 % interval]", "max");
  for (const auto& c : a.columns) {
    const std::string f = c.frequency ? interval(c.frequency->frequency, a.level) : "-";
    const std::string q = c.high_quantile ? fmt::format("{:.4g} [{:.4g}, {:.4g}]", c.high_quantile->value,
                                                        c.high_quantile->lower, c.high_quantile->upper)
                                          : "-";
    std::cout << fmt::format("{:<28} {:>22} {:>22} {:>20} {:>9.3g} {:>30} {:>12.6g}{}\n", c.name, interval(c.mean, a.level),
                             interval(c.standard_deviation, a.level), f, c.correlation_time, q, c.maximum,
                             c.start_up.stationary ? "" : "  (no stationary part found)");
  }
}
}  // namespace

std::function<void()> add_analyze_command(CLI::App& app) {
  auto args = std::make_shared<AnalyzeArgs>();
  auto* cmd = app.add_subcommand("analyze", "statistics with 95 % intervals of the columns of any time-series CSV");
  cmd->add_option("SERIES", args->file, "CSV with a header line and a time column (series.csv or another solver's probes)")
      ->required();
  cmd->add_option("--time-column", args->request.time_column, "name of the time column (default: time)");
  cmd->add_option("--column", args->request.columns, "a column to analyse (repeatable; default: all)");
  cmd->add_option("--window", args->window, "A:B in seconds, or auto: from the end of the start-up (MSER-5)");
  cmd->add_option("--segments", args->request.frequency_segments, "segments for the frequency's interval (default 0: as many as hold four dominant periods each, at least 4)");
  cmd->add_flag("--json", args->json, "print JSON");
  return [cmd, args] {
    if (!*cmd) return;
    args->request.window = analysis::parse_window(args->window);
    const analysis::SeriesAnalysis a = analysis::analyze_series(args->file, args->request);
    if (args->json)
      std::cout << analysis::to_json(a).dump(2) << "\n";
    else
      print_table(a);
  };
}

}  // namespace cfddem::study
