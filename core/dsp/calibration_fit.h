#pragma once

// Fitting a calibration from still poses (seed §2.2.3, §3.3.1, eqs. 2.5–2.8; docs/pipeline.md §3)
// and judging whether it can be trusted. A pure function from poses to a model: the
// input is raw (uncalibrated) readings in any unit; an active calibration is never
// applied to calibration input.
//
// Units. `CalibrationPose::meanRawG`, `Calibration::biasG` and `Calibration::scale` are
// in the recording's raw units (g for accelnav sessions, counts for a foreign IMU);
// `scale` is raw units per g and `matrix` g per raw unit, so `Calibration::apply` always
// returns g. `rawPerG` (1 for sessions in g) only serves the plausibility check.
//
// Six-position model (seed eqs. 2.5–2.6), from the poses labelled x+ … z- ("x+" = x axis
// up, reading +g): bias_i = (g+_i + g−_i)/2, scale_i = (g+_i − g−_i)/(2·gravityG), where
// g±_i is the i component of the mean of the i± pose. Misalignment (eqs. 2.7–2.8,
// θ = asin(f/g)), reported only: θx = asin((x(z+) − x(z−)) / (2·scale_x·gravityG)), the
// x axis's bias-free response to gravity along z, in g; θy likewise of y with z along
// gravity; θz of z with x along gravity. (imucal's R_a(0,2), R_a(1,2), R_a(2,0).)
//
// Full model: corrected = M·(raw − b), M upper triangular with a positive diagonal (a
// correction is only defined up to a rotation, so 3 + 6 parameters), fitted by
// Levenberg–Marquardt on |M(raw − b)| − gravityG over all poses, started from the
// six-position solution (or an algebraic ellipsoid fit when there is none). `scale` is
// then the row norms of M⁻¹ and the misalignment is read from M⁻¹ the same way (θz = 0:
// the fitted frame's z is the sensor's z).
//
// Residual of a pose: 1000 · (|corrected| − gravityG) / gravityG, mg.
//
// A 6-axis recording also gives the gyro bias: the mean gyro reading over the still
// poses' windows (the pointer does not turn there; the Earth's rate, 0.004 deg/s, is
// left in), which the accelerometer models ignore; and, from the turns between the poses,
// the gyro's scale errors and the accelerometer's rotation from the gyro
// (dsp/inertial/gyro_alignment.h), with the bias's 1σ of the full model beside them.

#include "dsp/calibration.h"
#include "dsp/finding.h"
#include "dsp/still_pose_detector.h"
#include "dsp/types.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace accelnav::dsp {

/// Whether a fitted calibration may be used, and why not.
struct CalibrationVerdict {
    bool accepted = false;
    std::vector<Finding> reasons;    ///< why it was refused (empty when accepted); subject: the pose
    std::vector<Finding> warnings;   ///< accepted or not, things worth knowing

    /// True when one of the refusal reasons has this code.
    [[nodiscard]] bool refusedFor(FindingCode code) const { return hasFinding(reasons, code); }
    /// True when one of the warnings has this code.
    [[nodiscard]] bool warned(FindingCode code) const { return hasFinding(warnings, code); }
};

/// Settings of the fit and of its verdict.
struct CalibrationFitSettings {
    CalibrationModel model = CalibrationModel::SixPosition;
    double gravityG = 1.0;             ///< local gravity magnitude the fit aims at, g
    double rawPerG = 1.0;              ///< nominal raw units per g (1 for sessions in g, e.g. 2048 counts/g)
    double maxPoseStdMg = 25.0;        ///< a pose noisier than this was not still, mg
    double maxResidualRmsMg = 10.0;    ///< refuse above this RMS of the per-pose residuals, mg
    double maxPoseResidualMg = 20.0;   ///< refuse when a single pose's |residual| exceeds this, mg
    double minScale = 0.7;             ///< plausible sensitivity band, g per g (scale / rawPerG)
    double maxScale = 1.3;
    double poseAxisWarnDeg = 10.0;     ///< an axis pose farther than this from its axis is warned about, deg
    int minFullPoses = 9;              ///< full model: 9 parameters, one constraint per pose
    int redundantPosesWanted = 3;      ///< full model: warn with fewer poses than parameters + this
    double minReciprocalCondition = 1e-3; ///< full model: σmin/σmax of the column-scaled Jacobian
    double maxPredictedErrorMg = 5.0;  ///< full model: refuse when |corrected| is this uncertain (1σ) in some direction, mg
    double poseMeanAccuracyMg = 0.5;   ///< full model: the least error assumed of a pose mean (1σ), mg
    int maxIterations = 200;           ///< full model: Levenberg–Marquardt iterations
    /// Recordings only: the full model takes the pose means freed of the quantiser's bias
    /// (StillPose::meanRawUnquantised); the six-position model always takes the plain
    /// means, as the seed does (§3.3.1: "el promedio de las mediciones").
    bool unquantisedMeansForFull = true;
    StillPoseDetector::Settings detector;  ///< used by fitCalibrationFromRecording only
    double gyroRangeDps = 0.0;         ///< a 6-axis recording's gyro full scale: a turn between poses that reaches it is left out (0: unknown)
};

/// Numbers of the fit itself, for the user who wants to know how it went.
struct CalibrationFitDiagnostics {
    int iterations = 0;
    bool converged = false;
    double reciprocalCondition = 0.0;  ///< full model, see CalibrationFitSettings
    double predictedMagnitudeErrorMg = 0.0;  ///< full model: worst 1σ error of |corrected| over all directions
    Vec3 predictedBiasErrorMg = Vec3::Zero();  ///< full model: 1σ of the bias
    std::size_t posesUsed = 0;
    double maxAbsResidualMg = 0.0;
    Vec3 gyroBiasStandardErrorDps = Vec3::Zero();  ///< 6-axis recordings: σ/√n of the gyro bias per axis
    std::size_t gyroSamples = 0;                   ///< samples the gyro bias is the mean of
    std::size_t gyroAlignmentTurns = 0;            ///< 6-axis recordings: turns between poses the gyro's alignment was fitted to
    std::size_t gyroAlignmentTurnsLeftOut = 0;     ///< and those left out: the gyro clipped, or a mismatch out of proportion
    double gyroAlignmentResidualDeg = 0.0;         ///< RMS gravity mismatch of those turns after the fit, deg
    double gyroAlignmentResidualBeforeDeg = 0.0;   ///< and before it
};

/// Everything a caller (CLI, wizard) shows: the model, the verdict and how it was found.
struct CalibrationFitResult {
    Calibration calibration;                     ///< filled as far as the fit got, even when refused
    CalibrationVerdict verdict;
    CalibrationFitDiagnostics fit;
    std::vector<StillPose> detectedPoses;        ///< fitCalibrationFromRecording only
    StillPoseDetector::Diagnostics detection;    ///< fitCalibrationFromRecording only
};

/// Summarises a still stretch as a calibration pose (the plain or the unquantised mean);
/// stdMg is taken relative to the stretch's own magnitude, which is 1 g (gravityG)
/// whatever the raw unit.
[[nodiscard]] CalibrationPose calibrationPoseFrom(const StillPose& pose, double gravityG = 1.0,
                                                  bool unquantisedMean = false);

/// Raw samples captured live (e.g. by the wizard) as a pose; `quantisationStep` (raw
/// units, 0 = none) selects the unquantised mean.
[[nodiscard]] CalibrationPose summarisePose(std::span<const Sample> samples, const std::string& label,
                                            double gravityG = 1.0, double quantisationStep = 0.0);

/// How well quantised pose means can be known (1σ along each pose's reading, RMS over the
/// poses, mg): step/√12 for a reading that never leaves its level, less as noise dithers
/// the quantiser. fitCalibrationFromRecording raises poseMeanAccuracyMg to it.
[[nodiscard]] double quantisationAccuracyMg(const std::vector<StillPose>& poses, double step, double gravityG = 1.0);

/// Fits the chosen model to poses captured elsewhere and judges it.
[[nodiscard]] CalibrationFitResult fitCalibration(const std::vector<CalibrationPose>& poses,
                                                  const CalibrationFitSettings& settings = {});

/// Detects the still poses of a raw recording, fits the chosen model, judges it.
[[nodiscard]] CalibrationFitResult fitCalibrationFromRecording(std::span<const Sample> samples,
                                                               const CalibrationFitSettings& settings = {});

/// The gyro bias of a 6-axis recording: the mean gyro reading over the still poses'
/// windows, with its standard error per axis (σ/√n). Nothing when a sample has no gyro.
struct GyroBiasEstimate {
    Vec3 biasDps = Vec3::Zero();
    Vec3 standardErrorDps = Vec3::Zero();
    std::size_t samples = 0;
};
[[nodiscard]] std::optional<GyroBiasEstimate> gyroBiasFromStillPoses(std::span<const Sample> samples,
                                                                      const std::vector<StillPose>& poses);

/// What the turns between a 6-axis recording's still poses give (docs/pipeline.md §3.1): the
/// gyro's scale errors and the accelerometer's rotation from the gyro, each with its 1σ, and
/// the full model's bias 1σ in calibrated mg, written into result.calibration (the pivot fit's
/// priors, §15.2) with the turns' figures into result.fit. result.calibration is the model
/// fitted to those poses. Nothing is added without a gyro or with too few turns.
/// fitCalibrationFromRecording calls it; the wizard calls it on the stream behind its poses.
void addGyroAlignment(std::span<const Sample> samples, const std::vector<StillPose>& poses,
                      CalibrationFitResult& result, double gyroRangeDps = 0.0);

/// Per-pose residual, mg of gravity: 1000 · (|corrected| − g) / g.
[[nodiscard]] double poseResidualMg(const Calibration& calibration, const Vec3& rawReading, double gravityG);

} // namespace accelnav::dsp
