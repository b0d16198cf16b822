#pragma once
// The subcommands of `cfddem-bench`, one per *_bench.cpp file; main() adds them in the order
// --help lists them.
namespace CLI {
class App;
}

namespace cfddem::bench {

void add_dem_bench(CLI::App& app);           // dem_bench.cpp
void add_voidfraction_bench(CLI::App& app);  // voidfraction_bench.cpp
void add_gas_bench(CLI::App& app);           // gas_bench.cpp
void add_coupled_bench(CLI::App& app);       // coupled_bench.cpp

}  // namespace cfddem::bench
