#pragma once

// The subcommands of accelnav-cli, one function each (one file each).

#include "cli/options.h"

#include <iosfwd>

namespace accelnav::cli {

[[nodiscard]] int runProcess(const Options& options, std::ostream& out, std::ostream& err);
[[nodiscard]] int runSimulate(const Options& options, std::ostream& out, std::ostream& err);
[[nodiscard]] int runCalibrate(const Options& options, std::ostream& out, std::ostream& err);
[[nodiscard]] int runRecord(const Options& options, std::ostream& out, std::ostream& err);
[[nodiscard]] int runLive(const Options& options, std::ostream& out, std::ostream& err);
[[nodiscard]] int runReport(const Options& options, std::ostream& out, std::ostream& err);
[[nodiscard]] int runPivot(const Options& options, std::ostream& out, std::ostream& err);
[[nodiscard]] int runClosedWalk(const Options& options, std::ostream& out, std::ostream& err);

} // namespace accelnav::cli
