// The registry of fuzz targets: one name per outside input, shared by the libFuzzer
// executables (fuzz_<name>), the corpus and regression directories and tst_fuzz_regressions.

#include "fuzz_checks.h"

#include <array>

namespace accelnav::fuzz {

namespace {

constexpr std::array<FuzzTarget, 6> kTargets = {{
    {"zstar3_decoder", &checkZstar3Decoder},
    {"line_decoder", &checkLineDecoder},
    {"session_reader", &checkSessionReader},
    {"calibration_file", &checkCalibrationFile},
    {"ground_truth_file", &checkGroundTruthFile},
    {"cli_options", &checkCliOptions},
}};

} // namespace

std::span<const FuzzTarget> fuzzTargets()
{
    return kTargets;
}

const FuzzTarget* findFuzzTarget(std::string_view name)
{
    for (const FuzzTarget& target : kTargets) {
        if (name == target.name)
            return &target;
    }
    return nullptr;
}

} // namespace accelnav::fuzz
