#pragma once
// The soarsim subcommands. Each registers its options on the CLI11 app and
// returns the function that runs it; that function returns the exit status:
// 0 success, 2 usage or bad input, 1 runtime failure.

#include <CLI/CLI.hpp>

#include <functional>

namespace soarsim::app {

using Command = std::function<int()>;

Command add_run_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_field_command(CLI::App& app);
Command add_bench_detect_command(CLI::App& app);
Command add_resolve_command(CLI::App& app);
Command add_bench_rrt_command(CLI::App& app);
Command add_make_rrt_cases_command(CLI::App& app);
Command add_digest_command(CLI::App& app);
Command add_schema_command(CLI::App& app);
Command add_igc_command(CLI::App& app);
Command add_real_flights_command(CLI::App& app);
Command add_table_command(CLI::App& app);
Command add_stress_command(CLI::App& app);
Command add_view_command(CLI::App& app);

/// Exit statuses.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeFailure = 1;
inline constexpr int kExitBadInput = 2;

/// Prints "soarsim: error: <message>" on stderr.
void print_error(const std::string& message);

}  // namespace soarsim::app
