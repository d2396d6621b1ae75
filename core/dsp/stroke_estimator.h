#pragma once

// The stroke estimator: one StrokeWindow in, every output of docs/pipeline.md §9 out.

#include "dsp/finding.h"
#include "dsp/pipeline_settings.h"
#include "dsp/segmentation.h"
#include "dsp/tilt.h"
#include "dsp/types.h"

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace accelnav::dsp {

/// The terms of the uncertainty (seed ch. 5 error model), each a 1σ distance in cm.
struct UncertaintyBreakdown {
    double noiseCm = 0.0;          ///< white noise through the double integrator after ZVC
    double tiltCm = 0.0;           ///< gravity leaking through the interpolated tilt (eqs. 5.32–5.33)
    double biasCm = 0.0;           ///< residual bias / gravity magnitude (seed §5.3)
    double segmentationCm = 0.0;   ///< uncertainty of t1 and t2 (δt0, δte, seed §5.5)
    double resolutionCm = 0.0;     ///< motion the sensor's resolution may hide
    double quantisationCm = 0.0;   ///< rest levels read through a coarse quantiser with little noise to dither it
};

/// Per-sample traces of one stroke, for the review figures (seed figs. 4.1–4.9).
struct StrokeTraces {
    std::vector<double> tS;
    std::vector<Vec3> accelBodyG;       ///< calibrated
    std::vector<Vec3> accelFilteredG;   ///< after the low-pass
    std::vector<Tilt> tiltSample;       ///< per-sample roll/pitch from gravity
    std::vector<Tilt> tiltEstimate;     ///< the estimator's interpolated tilt
    std::vector<Vec3> accelNavMs2;      ///< transformed, gravity removed
    // Over the motion range only:
    std::vector<Vec3> velocityRawMps;     ///< before ZVC
    std::vector<Vec3> accelCompensatedMs2;
    std::vector<Vec3> velocityMps;        ///< after ZVC
};

/// Everything the pipeline says of one stroke.
struct StrokeResult {
    int index = 0;
    double startS = 0.0;         ///< t1
    double endS = 0.0;           ///< t2
    double buttonStartS = 0.0;
    double buttonEndS = 0.0;
    Vec3 displacementM = Vec3::Zero();   ///< P_n(t2), navigation frame
    double pathLengthM = 0.0;
    double uncertaintyCm = 0.0;
    UncertaintyBreakdown uncertainty;
    Tilt tiltStart;
    Tilt tiltEnd;
    double tiltChangeDeg = 0.0;
    double peakAccelMs2 = 0.0;           ///< largest |a_n| during the motion
    std::vector<Finding> warnings;       ///< each code at most once (FindingCode, "a stroke")
    std::vector<double> trajectoryTS;    ///< times of the positions below
    std::vector<Vec3> positionNavM;      ///< P_n(t) from t1 to t2
    StrokeTraces traces;                 ///< filled when PipelineSettings::keepTraces
    // A 6-axis pointer (preset imu, docs/pipeline.md §14):
    std::optional<double> headingDeg;            ///< rotation about the navigation z since the reference, at the end
    std::optional<Eigen::Quaterniond> orientationEnd;   ///< body to navigation at the end

    [[nodiscard]] double durationS() const { return endS - startS; }
    [[nodiscard]] double distanceCm() const { return displacementM.norm() * 100.0; }
    [[nodiscard]] double pathLengthCm() const { return pathLengthM * 100.0; }
};

/// Runs calibration-corrected windows through filter, tilt, rotation, gravity
/// removal, integration and ZVC. Reuses its buffers, so after the first strokes it
/// does not allocate.
class StrokeEstimator {
public:
    explicit StrokeEstimator(const PipelineSettings& settings = {});

    [[nodiscard]] StrokeResult estimate(const StrokeWindow& window, int index);

    [[nodiscard]] const PipelineSettings& settings() const { return m_settings; }

private:
    /// What the gravity stage found, for the description and the error model.
    struct GravityOutcome {
        Tilt before;
        Tilt after;
        double residualMg = 0.0;      ///< nominal removal: |observed| − 1 g
        double turnMs2 = 0.0;         ///< rest levels: horizontal change beyond the drift
        double driftMs2PerS = 0.0;    ///< rest levels: horizontal drift rate
        double levelChangeMs2 = 0.0;  ///< rest levels: horizontal change between the two levels, drift and turn
    };

    [[nodiscard]] StrokeWindow trimNeighbours(const StrokeWindow& window) const;
    void loadWindow(const StrokeWindow& window);
    void lowPass(double sampleRateHz, std::vector<Finding>& warnings);
    [[nodiscard]] MotionBounds findMotion(const StrokeWindow& window, double resolutionG,
                                          std::vector<Finding>& warnings) const;
    [[nodiscard]] GravityOutcome removeGravity(const MotionBounds& bounds, double sampleRateHz);
    [[nodiscard]] GravityOutcome removeRestLevelGravity(const MotionBounds& bounds, double sampleRateHz);
    void compensateAndIntegrate(const MotionBounds& bounds, double sampleRateHz);
    void describe(const StrokeWindow& window, const MotionBounds& bounds, const GravityOutcome& gravity,
                  StrokeResult& r) const;
    void addWarnings(const StrokeWindow& window, const MotionBounds& bounds, StrokeResult& r) const;
    void addUncertainty(const StrokeWindow& window, const MotionBounds& bounds, const GravityOutcome& gravity,
                        double resolutionG, StrokeResult& r) const;
    void keepTraces(StrokeResult& r) const;

    PipelineSettings m_settings;
    std::vector<double> m_tS;
    std::vector<Vec3> m_bodyG;
    std::vector<Vec3> m_filteredG;
    std::vector<Tilt> m_tilt;
    std::vector<Vec3> m_navMs2;
    std::vector<Vec3> m_velocityRawMps;
    std::vector<Vec3> m_compensatedMs2;
    std::vector<Vec3> m_velocityMps;
    std::vector<Vec3> m_positionM;
    std::vector<double> m_turnShare;
    std::vector<double> m_progress;
};

} // namespace accelnav::dsp
