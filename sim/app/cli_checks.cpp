#include "cli_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "commands.hpp"

namespace soarsim::app {
namespace fs = std::filesystem;

namespace {

bool parse_seed(const std::string& text, std::uint64_t& out) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  if (first == last || *first < '0' || *first > '9') return false;  // from_chars would take no '-'
  const auto [ptr, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && ptr == last;
}

/// The folder a file path is in ("." for a bare name).
fs::path folder_of(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

/// An existing folder to write in, or the error.
std::optional<std::string> folder_problem(const fs::path& folder) {
  std::error_code ec;
  const fs::file_status s = fs::status(folder, ec);
  if (!fs::exists(s)) return "folder " + folder.string() + " does not exist";
  if (!fs::is_directory(s)) return folder.string() + " is not a folder";
  return std::nullopt;
}

}  // namespace

const CLI::Validator& finite_number() {
  static const CLI::Validator check(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "expected a number, got " + text;
        if (!std::isfinite(v)) return "expected a finite number, got " + text;
        return {};
      },
      "FINITE");
  return check;
}

CLI::Option* add_seed_option(CLI::App& cmd, std::optional<std::uint64_t>& seed, const std::string& help) {
  return cmd.add_option_function<std::string>(
                "--seed",
                [&seed](const std::string& text) {
                  std::uint64_t v = 0;
                  if (!parse_seed(text, v)) {
                    throw CLI::ValidationError("--seed", "expected a decimal integer from 0 to 2^64 - 1, got " + text);
                  }
                  seed = v;
                },
                help)
      ->type_name("UINT");
}

CLI::Option* add_seed_option(CLI::App& cmd, std::uint64_t& seed, const std::string& help) {
  return cmd.add_option_function<std::string>(
                "--seed",
                [&seed](const std::string& text) {
                  if (!parse_seed(text, seed)) {
                    throw CLI::ValidationError("--seed", "expected a decimal integer from 0 to 2^64 - 1, got " + text);
                  }
                },
                help)
      ->type_name("UINT");
}

bool output_file_usable(const std::string& path, const std::string& option, bool allow_empty) {
  if (path.empty()) {
    if (!allow_empty) print_error(option + ": an empty path");
    return allow_empty;
  }
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  std::optional<std::string> problem;
  if (fs::is_directory(s)) {
    problem = path + " is a folder, not a file";
  } else if (fs::exists(s) && !fs::is_regular_file(s)) {
    problem = path + " exists and is not a regular file (soarsim replaces only regular files)";
  } else {
    problem = folder_problem(folder_of(path));
  }
  if (problem) print_error(option + ": " + *problem);
  return !problem;
}

bool output_folder_usable(const std::string& path) {
  std::optional<std::string> problem;
  if (path.empty()) {
    problem = "an empty path";
  } else {
    // It is made with its missing parents; the nearest that exists must be a folder.
    std::error_code ec;
    fs::path p = fs::absolute(path, ec);
    while (!fs::exists(fs::status(p, ec)) && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
    if (!fs::is_directory(fs::status(p, ec))) {
      problem = p.string() == fs::absolute(path, ec).string() ? path + " exists and is not a folder"
                                                               : p.string() + " is not a folder";
    }
  }
  if (problem) print_error("--out: " + *problem);
  return !problem;
}

}  // namespace soarsim::app
