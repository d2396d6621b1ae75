#pragma once

// Preset imu (docs/pipeline.md §14): the whole 6-axis pipeline, raw samples in, strokes of the
// TIP out, each with its place in one navigation frame fixed at the reference.
//
//   calibrate → rest/motion labels: a pointer's from its button, widened where the tip test
//   (tip_stillness_detector.h) has the tip moving, or from the tip test alone without a button;
//   a foot's from SHOE (zero_velocity_detector.h)
//   → error-state filter (strapdown; zero tip velocity and zero rate at rests)
//   → per stroke: RTS smoothing of the path, the tip's displacement and its covariance.

#include "dsp/calibration.h"
#include "dsp/inertial/error_state_filter.h"
#include "dsp/inertial/sample_clock.h"
#include "dsp/inertial/tip_stillness_detector.h"
#include "dsp/inertial/zero_velocity_detector.h"
#include "dsp/position_tracker.h"
#include "dsp/stroke_estimator.h"

#include <deque>
#include <optional>
#include <vector>

namespace accelnav::dsp::inertial {

/// One stroke of the tip and where it left the tip.
struct ImuStroke {
    StrokeResult stroke;
    ChainedStroke chained;
};

class ImuPipeline final {
public:
    /// Defaults and their sources in docs/pipeline.md §14.
    struct Settings {
        SampleClock::Settings clock;       ///< the steps integrated over are the sensor's clock's
        ErrorStateFilter::Settings filter;
        /// Where a session says more than the filter's defaults (docs/pipeline.md §14.3): an
        /// accelerometer without a calibration also carries its bias, scale and cross-axis
        /// errors, which the velocity random walk has to cover …
        double uncalibratedAccelNoiseMs2PerRtHz = 0.015;
        /// … and a rest the button marks, or the tip test finds, is the tip held on a surface,
        /// stiller than a rest SHOE finds (a foot rolls through its stance).
        double tipRestVelocitySigmaMps = 0.001;
        /// A foot (no button, no tip offset: SHOE's rests) rolls through its stance and sways
        /// as it stands, so its rests do not measure the sensors' biases (docs/pipeline.md
        /// §14.3): the filter takes the calibration's (none: the sensor's own) and holds them,
        /// with no zero-rate updates; and a foot's impacts ask for more velocity noise.
        double footAccelNoiseMs2PerRtHz = 0.035;
        /// A walking foot is still coming down when SHOE first calls it still (docs/pipeline.md
        /// §14.4): for footLandingS, and at most footLandingShare of the stance, its rests do not
        /// say that the vertical velocity is zero; the first says it is the one that brings the
        /// foot to rest by then. 0: every rest reading is still.
        double footLandingS = 0.1;
        double footLandingShare = 0.5;
        /// A walking foot comes back down on the floor it left (docs/pipeline.md §14.4): a stride
        /// of footFloorMinStrideM or more horizontally whose landing is off the floor's height by
        /// no more than footFloorSlope of the stride lands on it, within footFloorSigmaM; one
        /// further off has found another floor (a stair, a ramp), which the next strides keep.
        /// footFloorSlope 0: no floor.
        double footFloorSlope = 0.08;
        double footFloorSigmaM = 0.005;
        double footFloorMinStrideM = 0.25;
        ZeroVelocityDetector::Settings detector;
        /// A pointer's motion is its tip's: next to a press, and without a button (a pen, with a
        /// tip offset) its rests are where the tip is still …
        TipStillnessDetector::Settings tipStillness;
        double coastSpeedMps = 0.02;       ///< … unless the filter has the tip gliding faster than this …
        double maxCoastS = 0.7;            ///< … for at most this long (a hand's stroke does not glide longer)
        double minStillS = 0.05;           ///< no button: still runs shorter than this are motion
        double pressLeadS = 0.4;           ///< button: the tip may start this long before the press (seed §5.5)
        double releaseLagS = 0.2;          ///< button: … and stop this long after the release
        double minStrokeS = 0.1;           ///< no button: shorter motions are integrated but not reported
        double zeroRateMaxDps = 0.5;       ///< zero-rate update at rests turning slower than this
        /// A rest that has lasted fullRateRestS is updated every settledRestUpdateS, each update
        /// standing for the readings since the last (docs/pipeline.md §14.3); the covariance still
        /// steps at every reading. settledRestUpdateS = 0 updates at every reading.
        double fullRateRestS = 0.25;
        double settledRestUpdateS = 0.04;
        double alignmentS = 0.5;           ///< rest levelled on before the first stroke
        double minAlignmentS = 0.1;        ///< least rest to level on when motion comes early
        double gyroRangeDps = 0.0;         ///< full scale, for gyro-saturated (0 = unknown: not checked)
        double accelRangeG = 0.0;          ///< the accelerometer's, for saturation (0 = unknown: not checked)
        int stuckGyroSamples = 20;         ///< identical gyro readings in motion that mean gyro-stuck
        /// A gyro that clips below the range it states, or states none, holds its last reading on
        /// the clipped axis: this many identical readings of one axis beyond clippedFloorDps.
        int clippedRunSamples = 5;
        double clippedFloorDps = 100.0;
        double gapFactor = 3.0;            ///< a step over this many periods of the clock is a gap
        double maxSmoothedS = 30.0;        ///< longer motions keep the forward path (memory bound)
        bool smooth = true;                ///< Rauch–Tung–Striebel over each stroke (offline)
        bool keepTrajectory = false;       ///< keep the per-sample tip path of each stroke
        double gravityMs2 = kStandardGravityMs2;
    };

    struct Diagnostics {
        std::size_t samples = 0;
        std::size_t repeatedTimeStamps = 0;   ///< rows that repeat the one before, stamp and readings: not integrated
        std::size_t samplesBeforeAlignment = 0;
        std::size_t strokes = 0;
        std::size_t unreportedMotions = 0;    ///< motions shorter than minStrokeS
        std::size_t timeGaps = 0;
        bool aligned = false;
        Vec3 gyroBiasDps = Vec3::Zero();      ///< the filter's current estimate (after calibration)
    };

    ImuPipeline(const Settings& settings, const Calibration& calibration, bool hasButton);

    /// Feeds one raw sample; returns the strokes it completed (usually none).
    [[nodiscard]] std::vector<ImuStroke> push(const Sample& raw);
    /// End of data: the stroke still open, if any.
    [[nodiscard]] std::vector<ImuStroke> finish();
    /// The tip, at rest at stream time tS, becomes the origin of a new frame (docs/pipeline.md §14.1).
    void setReference(double tS);

    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }
    [[nodiscard]] const Settings& settings() const { return m_settings; }
    [[nodiscard]] const ErrorStateFilter& filter() const { return m_filter; }
    [[nodiscard]] Vec3 tipOffsetBodyM() const { return m_tipOffsetM; }
    /// The filter is inside a stroke's motion (it lags the input by the labelling look-ahead).
    [[nodiscard]] bool inStroke() const { return m_inMotion; }

private:
    struct Labelled {
        ImuReading reading;
        Vec3 rawGyroDps = Vec3::Zero();
        Vec3 rawAccelG = Vec3::Zero();
        bool button = false;
        bool detectorStill = false;
        double restSigmaScale = 1.0;   ///< SHOE's rests above its fixed γ are trusted less (§14.4)
        bool stillOnlyForGait = false; ///< still by the gait's γ, not by the fixed one (a runner's stance)
        bool edgeMoving = false;   ///< the tip moves (TipStillnessDetector): a pen's motion, motion next to a press
        bool motion = false;
    };
    /// What the smoother needs of one step inside a stroke.
    /// A motion sample's filter state for the smoother; nothing is measured in motion, so its
    /// covariance is both the filtered and the predicted one.
    struct StepRecord {
        NavigationState state;
        ErrorCovariance covariance;
        Transition transition;
    };
    struct OpenStroke {
        double startS = 0.0;
        double buttonStartS = -1.0;
        double buttonEndS = -1.0;
        Vec3 tipStartM = Vec3::Zero();
        Quat qStart = Quat::Identity();
        double peakAccelMs2 = 0.0;
        std::vector<StepRecord> steps;
        std::vector<double> stepTimesS;
        bool smoothable = true;
        std::vector<Finding> warnings;
        Vec3 lastRawGyroDps = Vec3::Constant(std::nan(""));
        int sameGyroRun = 0;
        Vec3 lastAxisRateDps = Vec3::Constant(std::nan(""));   ///< for the clipped-axis runs
        Eigen::Array3i sameAxisRun = Eigen::Array3i::Zero();
    };

    [[nodiscard]] ImuReading toReading(const Sample& raw) const;
    [[nodiscard]] ImuReading withTipTestBias(ImuReading reading) const;
    /// What a raw sample carries beside its reading, kept until the detector judges the reading.
    struct RawExtras {
        bool button = false;
        Vec3 gyroDps = Vec3::Zero();
        Vec3 accelG = Vec3::Zero();
    };
    void labelNextVerdict(const ZeroVelocityDetector::Verdict& verdict);
    void label(const ZeroVelocityDetector::Verdict& verdict, const RawExtras& raw);
    void widenPressBackwards(double pressS);
    void widenReleaseForwards();
    void widenTipMotionBackwards(double movingS);
    void relabelWithTipTest();
    void markTipMotionBefore(std::deque<Labelled>::reverse_iterator from, double movingS);
    void dropShortStillRun();
    void releaseSettled(std::vector<ImuStroke>& out, bool all);
    void process(const Labelled& sample, std::vector<ImuStroke>& out);
    void align(const Labelled& sample);
    void applyReferences(double tS);
    void restStep(const Labelled& sample, std::vector<ImuStroke>& out);
    /// What this rest reading says of the vertical velocity: a foot's landing (§14.4) starts at
    /// the first reading of a walking stance and lasts to m_landedS.
    [[nodiscard]] RestVertical restVertical(const Labelled& sample);
    /// A foot's stride that lands back on the floor it left says so (§14.4); the correction applied.
    [[nodiscard]] ErrorVector floorUpdate(const Labelled& sample);
    /// How long the still run goes on after `sample`, as far as the labelled readings show.
    [[nodiscard]] double stillAheadS(const Labelled& sample) const;
    /// The vertical velocity at `sample` that the strapdown over the readings up to restS brings to zero.
    [[nodiscard]] double velocityToRestMps(const Labelled& sample, double restS) const;
    [[nodiscard]] bool settledRest(const Labelled& sample) const;
    [[nodiscard]] bool coasting(const Labelled& sample);
    void motionStep(const Labelled& sample, const ErrorStateFilter::Step& step);
    void checkMotionSample(const Labelled& sample, double dtS);
    void checkClippedAxes(const Vec3& rateDps);
    [[nodiscard]] double minReportedStrokeS() const;
    void startStroke(const Labelled& sample);
    [[nodiscard]] ImuStroke finishStroke(const ErrorVector& endCorrection, bool truncated);
    void smoothPath(const ErrorVector& endCorrection, StrokeResult& r) const;
    void forwardPath(StrokeResult& r) const;
    [[nodiscard]] ChainedStroke chainedHere(const StrokeResult& r) const;

    Settings m_settings;
    Calibration m_calibration;
    bool m_hasButton = false;
    bool m_foot = false;   ///< no button, no tip offset: SHOE's rests, biases held (Settings)
    Vec3 m_tipOffsetM = Vec3::Zero();
    Vec3 m_gyroScale = Vec3::Ones();          ///< 1 + the calibration's gyro scale error
    Mat3 m_accelToGyro = Mat3::Identity();    ///< Exp(δq)ᵀ: the accelerometer's axes onto the gyro's
    ZeroVelocityDetector m_detector;
    std::optional<TipStillnessDetector> m_tipStillness;   ///< a pointer's (button, or a known tip): its tip's motion
    Vec3 m_tipTestGyroBiasRadps = Vec3::Zero();   ///< the levelled rest's gyro bias, for the tip test
    ErrorStateFilter m_filter;
    Diagnostics m_diagnostics;

    SampleClock m_clock;
    std::deque<RawExtras> m_awaitingVerdict;   ///< in step with the detector's window
    std::deque<Labelled> m_pending;       ///< labelled, waiting for the labels around them
    double m_lastInputS = 0.0;
    bool m_haveInput = false;
    double m_lastButtonS = -1.0e300;
    double m_lastLabelledS = -1.0e300;
    bool m_releasePending = false;   ///< the samples after a release still await widenReleaseForwards

    std::vector<Labelled> m_alignmentRest;
    bool m_inMotion = false;
    bool m_stillInStroke = false;         ///< the tip reads still inside a stroke (coasting) …
    double m_stillInStrokeSinceS = 0.0;   ///< … since then
    double m_restStartS = 0.0;            ///< when the current rest began
    double m_landedS = -1.0e300;          ///< a landing foot's rest says nothing of its vertical velocity before this
    double m_floorHeightM = 0.0;          ///< the floor a foot stands on, navigation z of the tip
    bool m_onNewFloor = false;            ///< the last stride landed off the floor: its stance is the next floor
    double m_lastRestUpdateS = 0.0;
    int m_readingsSinceRestUpdate = 0;    ///< rest readings the next rest update stands for
    ErrorCovariance m_closingRestPredicted = ErrorCovariance::Zero();   ///< P before the closing rest's updates
    OpenStroke m_stroke;
    int m_strokeIndex = 0;
    int m_strokesSinceReference = 0;
    std::deque<double> m_references;
};

} // namespace accelnav::dsp::inertial
