#include "dsp/finding.h"

#include <algorithm>
#include <array>
#include <iomanip>
#include <sstream>
#include <utility>

namespace accelnav::dsp {

namespace {

struct CodeName {
    FindingCode code;
    const char* text;
};

// The one table of the stable texts; the stroke codes predate FindingCode, the calibration
// codes are those of the calibrate --json verdict.
constexpr std::array kCodeNames{
    CodeName{FindingCode::MovedDuringRest, "moved-during-rest"},
    CodeName{FindingCode::Saturated, "saturation"},
    CodeName{FindingCode::ShortRest, "short-rest-window"},
    CodeName{FindingCode::DroppedSamples, "dropped-samples"},
    CodeName{FindingCode::BelowResolution, "below-resolution"},
    CodeName{FindingCode::NotRefined, "refinement-failed"},
    CodeName{FindingCode::LargeTiltChange, "large-tilt-change"},
    CodeName{FindingCode::Truncated, "truncated-by-end-of-data"},
    CodeName{FindingCode::ButtonWindow, "button-window"},
    CodeName{FindingCode::LowPassSkipped, "low-pass-skipped"},
    CodeName{FindingCode::PressTooShort, "press-too-short"},
    CodeName{FindingCode::GyroSaturated, "gyro-saturated"},
    CodeName{FindingCode::GyroStuck, "gyro-stuck"},
    CodeName{FindingCode::TimeGap, "time-gap"},
    CodeName{FindingCode::NoPoses, "no-poses"},
    CodeName{FindingCode::UnsupportedModel, "unsupported-model"},
    CodeName{FindingCode::InvalidPose, "invalid-pose"},
    CodeName{FindingCode::MissingPose, "missing-pose"},
    CodeName{FindingCode::TooFewPoses, "too-few-poses"},
    CodeName{FindingCode::PoorlyConditioned, "poorly-conditioned"},
    CodeName{FindingCode::DidNotConverge, "did-not-converge"},
    CodeName{FindingCode::PoseNotStill, "pose-not-still"},
    CodeName{FindingCode::AxisInverted, "axis-inverted"},
    CodeName{FindingCode::ImplausibleScale, "implausible-scale"},
    CodeName{FindingCode::ResidualTooLarge, "residual-too-large"},
    CodeName{FindingCode::PoseFarFromAxis, "pose-far-from-axis"},
    CodeName{FindingCode::LowRedundancy, "low-redundancy"},
    CodeName{FindingCode::DuplicatePose, "duplicate-pose"},
    CodeName{FindingCode::DetectionWarning, "detection-warning"},
    CodeName{FindingCode::TooFewSamples, "too-few-samples"},
    CodeName{FindingCode::NonFiniteSample, "non-finite-sample"},
    CodeName{FindingCode::UnknownSampleRate, "unknown-sample-rate"},
    CodeName{FindingCode::NoisyRest, "noisy-rest"},
    CodeName{FindingCode::PivotTooFewSamples, "pivot-too-few-samples"},
    CodeName{FindingCode::PivotSingleAxis, "pivot-single-axis"},
    CodeName{FindingCode::PivotSweepTooSmall, "pivot-sweep-too-small"},
    CodeName{FindingCode::PivotNoGyro, "pivot-no-gyro"},
    CodeName{FindingCode::PivotPartialCalibration, "pivot-partial-calibration"},
    CodeName{FindingCode::FirDesignRefused, "fir-design-refused"},
    CodeName{FindingCode::GyroAlignmentNotFitted, "gyro-alignment-not-fitted"},
    CodeName{FindingCode::ClosedWalkNotAFoot, "closed-walk-not-a-foot"},
    CodeName{FindingCode::ClosedWalkTooShort, "closed-walk-too-short"},
    CodeName{FindingCode::ClosedWalkImplausible, "closed-walk-implausible"},
};

} // namespace

const char* toString(FindingCode code)
{
    const auto* it = std::find_if(kCodeNames.begin(), kCodeNames.end(), [code](const CodeName& n) { return n.code == code; });
    return it == kCodeNames.end() ? "unknown" : it->text;
}

std::optional<FindingCode> findingCodeFromString(std::string_view text)
{
    const auto* it = std::find_if(kCodeNames.begin(), kCodeNames.end(), [text](const CodeName& n) { return text == n.text; });
    if (it == kCodeNames.end())
        return std::nullopt;
    return it->code;
}

bool hasFinding(const std::vector<Finding>& findings, FindingCode code)
{
    return std::any_of(findings.begin(), findings.end(), [code](const Finding& f) { return f.code == code; });
}

void addFindingOnce(std::vector<Finding>& findings, FindingCode code, std::string message)
{
    if (!hasFinding(findings, code))
        findings.push_back({code, std::move(message), {}});
}

std::string fixedText(double value, int decimals)
{
    std::ostringstream out;
    out << std::fixed << std::setprecision(decimals) << value;
    return out.str();
}

std::string joinedCodes(const std::vector<Finding>& findings, std::string_view separator)
{
    std::string text;
    for (const Finding& f : findings) {
        if (!text.empty())
            text += separator;
        text += toString(f.code);
    }
    return text;
}

} // namespace accelnav::dsp
