// libFuzzer target: any bytes as a literature CSV (cfddem-advise literature --data). Bad input
// must end in core::InputError; what loads must print as JSON (the --json report).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "literature/table4_loader.hpp"
#include "solver/core/input_error.hpp"
#include "studies/advise/literature_report.hpp"
#include "studies/refmap/literature_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto table = cfddem::literature::load_table4(text, "fuzz.csv");
    const auto& thresholds = cfddem::refmap::kSeedThresholds;
    const auto check = cfddem::refmap::check_literature(table.cases, thresholds);
    (void)cfddem::advise::literature_json(table, check, thresholds, "seed").dump();
  } catch (const cfddem::core::InputError&) {
  }
  return 0;
}
