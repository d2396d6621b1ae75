#pragma once

// Entry point of accelnav-cli, separate from main() so tests can run commands in-process.

#include <iosfwd>
#include <string>
#include <vector>

namespace accelnav::cli {

/// Exit codes of docs/cli.md §8.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;

/// Parses the arguments (without the program name) and runs the command.
[[nodiscard]] int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
/// main(): wraps run() with the process's arguments and streams.
[[nodiscard]] int run(int argc, char** argv);

} // namespace accelnav::cli
