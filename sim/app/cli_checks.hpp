#pragma once
// Checks on command-line values that CLI11 alone lets through: its number parser
// takes "nan" and "inf" (and a range check cannot refuse NaN); its unsigned
// parser wraps "-1" and takes "0x10"; and an --out path may name what soarsim
// must not replace. A refused value is exit 2 before any work.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace soarsim::app {

/// A finite number: "nan", "inf" and "1e999" are refused.
const CLI::Validator& finite_number();

/// --seed as the scenario files take a seed: decimal digits (an optional '+'),
/// below 2^64; no sign, no hexadecimal, no wrapping.
CLI::Option* add_seed_option(CLI::App& cmd, std::optional<std::uint64_t>& seed, const std::string& help);
CLI::Option* add_seed_option(CLI::App& cmd, std::uint64_t& seed, const std::string& help);

/// An --out file: not empty, not a folder, not anything but a regular file if it
/// exists (a device node, a FIFO or a socket is never replaced), and in a folder
/// that exists. Prints the error and returns false (the command then exits 2).
/// An empty path is allowed where the command has a default (allow_empty).
bool output_file_usable(const std::string& path, const std::string& option = "--out", bool allow_empty = true);

/// An --out folder: not empty, and a folder if it exists; made with its missing
/// parents otherwise, so the nearest existing one must be a folder.
bool output_folder_usable(const std::string& path);

}  // namespace soarsim::app
