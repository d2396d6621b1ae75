#pragma once

// Runs the experiment: every session through every configuration on a pool of threads,
// one session per task, each read once and fed to all configurations' pipelines. The
// results are put together in the order the sessions were given, so any number of
// threads gives the same report as one.

#include "report/experiment_report.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace accelnav::report {

struct ExperimentSettings {
    std::vector<std::string> sessions;        ///< files and folders, as given
    std::string calibrationPath;              ///< shown in the report; empty: none
    dsp::Calibration calibration;             ///< applied to every session
    TruthSettings truth;
    std::vector<Configuration> configurations;
    int jobs = 0;                             ///< threads; 0: one per core
    bool withThesisAppendix = true;           ///< add the seed's Appendix A as a configuration
};

/// Called from the worker threads, one at a time, after each session: sessions finished
/// and in all.
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

/// The report; with cancel set part-way the sessions not yet finished are left out and
/// ExperimentReport::cancelled is true.
[[nodiscard]] ExperimentReport runExperiment(const ExperimentSettings& settings, const ProgressCallback& progress = {},
                                             const std::atomic<bool>* cancel = nullptr);

/// The number of threads --jobs N means: N, or one per core for 0.
[[nodiscard]] int effectiveJobs(int jobs);

} // namespace accelnav::report
