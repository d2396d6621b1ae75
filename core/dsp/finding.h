#pragma once

// What a dsp stage has to say beside its result, in one shape everywhere: a stable code
// that files, scripts and the console match on, a sentence for people, and what it
// concerns. Whether a finding refuses or only warns is said by the list that holds it
// (CalibrationVerdict::reasons or ::warnings; a stroke's findings are all warnings).
//
// The text of a code (toString) is a file format: result JSON and CSV `warnings`, the
// CLI's text output, the experiment report, the OpenIGTLink StrokeResult and the
// calibrate --json verdict carry it. Never change one; add a new code instead.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace accelnav::dsp {

/// Every finding a dsp stage can report.
enum class FindingCode {
    // A stroke (StrokeResult::warnings; docs/pipeline.md §9, docs/pipeline.md)
    MovedDuringRest,    ///< the pointer moved in the rest before or after the stroke
    Saturated,          ///< the acceleration reached the end of the range during the motion
    ShortRest,          ///< a rest too short to measure the tilt well
    DroppedSamples,     ///< samples were lost inside the stroke's window
    BelowResolution,    ///< part of the motion may be below what the sensor resolves
    NotRefined,         ///< the motion's start and end were not found: the button times were used
    LargeTiltChange,    ///< the tilt changed by more than 5° during the stroke
    Truncated,          ///< the data ended before the rest after the stroke was complete
    ButtonWindow,       ///< refinement doubtful: measured over the widened button window
    LowPassSkipped,     ///< the low-pass could not be designed for the window's rate: unfiltered
    PressTooShort,      ///< the button was held too briefly to measure a stroke: no stroke, counted
    GyroSaturated,      ///< the angular rate reached the end of the gyro's range during the stroke
    GyroStuck,          ///< the gyro repeated the same reading while the pointer moved
    TimeGap,            ///< the time stamps jump inside the stroke: samples are missing
    // A calibration (CalibrationVerdict)
    NoPoses,            ///< no still pose at all
    UnsupportedModel,   ///< the identity model was asked for: nothing to fit
    InvalidPose,        ///< a pose's mean or spread is not a finite number
    MissingPose,        ///< six-position: an axis direction has no pose
    TooFewPoses,        ///< full: fewer poses than the 9 parameters
    PoorlyConditioned,  ///< full: the poses' orientations cannot separate the parameters
    DidNotConverge,     ///< full: the least-squares iteration did not settle
    PoseNotStill,       ///< a pose's standard deviation exceeds the limit
    AxisInverted,       ///< a scale is negative: the axis reads −g where +g was expected
    ImplausibleScale,   ///< a scale outside the plausible band
    ResidualTooLarge,   ///< |corrected| differs from gravity by more than the limit
    PoseFarFromAxis,    ///< warning: an axis pose is far from its ideal orientation
    LowRedundancy,      ///< warning: barely more poses than parameters, the residual says little
    DuplicatePose,      ///< warning: several poses carry the same label, the one closest to its axis was used
    DetectionWarning,   ///< warning passed on from the still-pose detector (its message)
    // The still-pose detector (StillPoseDetector::Diagnostics::warnings)
    TooFewSamples,      ///< fewer than 3 samples
    NonFiniteSample,    ///< a reading or time stamp is not a finite number
    UnknownSampleRate,  ///< the time stamps never increase
    NoisyRest,          ///< the rest noise is a large part of gravity
    // A pivot calibration (PivotVerdict)
    PivotTooFewSamples, ///< too few still-tip samples to fit a tip offset
    PivotSingleAxis,    ///< the pointer turned about fewer than two independent axes
    PivotSweepTooSmall, ///< the pointer turned by less than the minimum angle
    PivotNoGyro,        ///< the recording has no gyroscope columns
    PivotPartialCalibration, ///< the accelerometer's calibration leaves its cross-axis coupling (six-position or none)
    // A filter design (FirFilter::check)
    FirDesignRefused,   ///< order or cut-off outside what the windowed-sinc design can build
    // A calibration again (CalibrationVerdict warnings)
    GyroAlignmentNotFitted, ///< a 6-axis recording's turns between poses gave no gyro scale and alignment (clipped, or disagreeing with gravity)
    // A closed-walk calibration of a foot's accelerometer rotation (ClosedWalkResult)
    ClosedWalkNotAFoot, ///< the recording has no gyroscope, or a button, or the calibration a tip offset
    ClosedWalkTooShort, ///< too few strides, or too short a walk, to measure the climb on
    ClosedWalkImplausible, ///< the rotation that would close the walk is too large for a sensor's misalignment, or does not close it
};

/// One warning or refusal of a stage.
struct Finding {
    FindingCode code = FindingCode::NoPoses;
    std::string message;   ///< a sentence for people, English, with the numbers behind it
    std::string subject;   ///< what it concerns (a pose label), empty for the whole result

    [[nodiscard]] bool operator==(const Finding&) const = default;
};

/// The stable text of a code ("moved-during-rest").
[[nodiscard]] const char* toString(FindingCode code);
/// The code of a stable text, nothing for a text no code has.
[[nodiscard]] std::optional<FindingCode> findingCodeFromString(std::string_view text);

/// True when one of the findings has this code.
[[nodiscard]] bool hasFinding(const std::vector<Finding>& findings, FindingCode code);
/// Appends a finding unless one with its code is there already (a stroke says each once).
void addFindingOnce(std::vector<Finding>& findings, FindingCode code, std::string message);
/// A number with a fixed count of decimals, for messages ("2.50").
[[nodiscard]] std::string fixedText(double value, int decimals);
/// The stable texts of the findings joined by `separator` ("saturation,short-rest-window").
[[nodiscard]] std::string joinedCodes(const std::vector<Finding>& findings, std::string_view separator);

} // namespace accelnav::dsp
