#include "dsp/inertial/imu_pipeline.h"

#include "dsp/tilt.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace accelnav::dsp::inertial {

namespace {

constexpr double kRadPerDeg = M_PI / 180.0;
constexpr double kDegPerRad = 180.0 / M_PI;

[[nodiscard]] Tilt tiltOf(const Quat& qBodyToNav)
{
    return tiltFromGravity(qBodyToNav.conjugate() * Vec3::UnitZ());
}

[[nodiscard]] double sigmaAlong(const Mat3& covariance, const Vec3& direction)
{
    if (direction.norm() < 1e-9)
        return std::sqrt(std::max(0.0, covariance.diagonal().maxCoeff()));
    const Vec3 u = direction.normalized();
    return std::sqrt(std::max(0.0, u.dot(covariance * u)));
}

/// A pointer's motion is its tip's (a button's edges, or a pen's rests); a foot-mounted IMU,
/// a session without a button or a tip offset, finds its rests by SHOE. With a button and no
/// tip offset the sensor is the tip.
[[nodiscard]] std::optional<TipStillnessDetector> tipStillnessFor(const ImuPipeline::Settings& settings,
                                                                  const Calibration& calibration, bool hasButton)
{
    if (!hasButton && !calibration.tipOffsetCm)
        return std::nullopt;
    return TipStillnessDetector(calibration.tipOffsetCm.value_or(Vec3::Zero()) / 100.0, settings.tipStillness);
}

/// SHOE follows a runner's gait only on a foot: a pointer's SHOE finds only its first rest,
/// which a gait's looser γ must not find in a hand's motion.
ZeroVelocityDetector::Settings detectorSettingsFor(const ImuPipeline::Settings& settings, bool foot)
{
    ZeroVelocityDetector::Settings detector = settings.detector;
    if (!foot)
        detector.adaptiveFactor = 0.0;
    return detector;
}

/// The filter's noise for this session: its defaults are those of a calibrated accelerometer
/// and of rests SHOE finds.
ErrorStateFilter::Settings filterSettingsFor(const ImuPipeline::Settings& settings, const Calibration& calibration,
                                             bool foot)
{
    ErrorStateFilter::Settings filter = settings.filter;
    if (calibration.model == CalibrationModel::Identity)
        filter.accelNoiseMs2PerRtHz = std::max(filter.accelNoiseMs2PerRtHz, settings.uncalibratedAccelNoiseMs2PerRtHz);
    if (!foot) {
        filter.zeroVelocitySigmaMps = settings.tipRestVelocitySigmaMps;
        return filter;
    }
    filter.accelNoiseMs2PerRtHz = std::max(filter.accelNoiseMs2PerRtHz, settings.footAccelNoiseMs2PerRtHz);
    filter.initialAccelBiasSigmaMs2 = 0.0;
    filter.accelBiasWalkMs2PerRtS = 0.0;
    filter.initialGyroBiasSigmaDps = 0.0;
    filter.gyroBiasWalkDpsPerRtS = 0.0;
    return filter;
}

} // namespace

ImuPipeline::ImuPipeline(const Settings& settings, const Calibration& calibration, bool hasButton)
    : m_settings(settings)
    , m_calibration(calibration)
    , m_hasButton(hasButton)
    , m_foot(!hasButton && !calibration.tipOffsetCm)
    , m_tipOffsetM(calibration.tipOffsetCm.value_or(Vec3::Zero()) / 100.0)
    , m_gyroScale(Vec3::Ones() + calibration.gyroScaleError.value_or(Vec3::Zero()))
    , m_accelToGyro(quaternionFromRotationVector(calibration.accelRotationDeg.value_or(Vec3::Zero()) * kRadPerDeg)
                        .toRotationMatrix()
                        .transpose())
    , m_detector(detectorSettingsFor(settings, m_foot))
    , m_tipStillness(tipStillnessFor(settings, calibration, hasButton))
    , m_filter(filterSettingsFor(settings, calibration, m_foot))
    , m_clock(settings.clock)
{
}

ImuReading ImuPipeline::withTipTestBias(ImuReading reading) const
{
    // The turn-on gyro bias the levelled rest measured: the calibration's may be a day old, and
    // 1 deg/s turns a still tip's gravity past the test's threshold in half a second. Not the
    // filter's later estimates: at a trembling hand's rests they wander more than the bias does
    // (held-out imu-tremor without its button: 0.102 cm RMS with them, 0.057 without).
    reading.angularRateRadps -= m_tipTestGyroBiasRadps;
    return reading;
}

ImuReading ImuPipeline::toReading(const Sample& raw) const
{
    ImuReading r;
    r.tS = raw.tS;
    // The body frame is the gyro's, as the pivot fit's (docs/pipeline.md §15.1): the
    // accelerometer's axes are turned onto it and the gyro's scale errors divided out.
    r.specificForceMs2 = m_accelToGyro * m_calibration.apply(raw.accelG) * m_settings.gravityMs2;
    const Vec3 rateDps = (raw.gyroDps - m_calibration.gyroBiasDps.value_or(Vec3::Zero())).cwiseQuotient(m_gyroScale);
    r.angularRateRadps = rateDps * kRadPerDeg;
    return r;
}

std::vector<ImuStroke> ImuPipeline::push(const Sample& raw)
{
    std::vector<ImuStroke> out;
    ++m_diagnostics.samples;
    // The steps are the sensor's clock's, not the stamps' (docs/pipeline.md §14.1).
    const std::optional<double> placedS = m_clock.place(raw);
    if (!placedS || (m_haveInput && !(*placedS > m_lastInputS))) {
        ++m_diagnostics.repeatedTimeStamps;   // a repeated row adds no time to integrate over
        return out;
    }
    m_lastInputS = *placedS;
    m_haveInput = true;
    Sample onClock = raw;
    onClock.tS = *placedS;
    // The detector gives a reading's verdict half a window later: its button and raw rate wait.
    m_awaitingVerdict.push_back({raw.button, raw.gyroDps, raw.accelG});
    if (auto verdict = m_detector.push(toReading(onClock)))
        labelNextVerdict(*verdict);
    releaseSettled(out, false);
    return out;
}

std::vector<ImuStroke> ImuPipeline::finish()
{
    std::vector<ImuStroke> out;
    for (const ZeroVelocityDetector::Verdict& v : m_detector.finish())
        labelNextVerdict(v);
    widenReleaseForwards();
    releaseSettled(out, true);
    if (m_inMotion && m_diagnostics.aligned) {
        out.push_back(finishStroke(ErrorVector::Zero(), true));
        m_inMotion = false;
    }
    return out;
}

void ImuPipeline::setReference(double tS)
{
    m_references.push_back(tS);
}

void ImuPipeline::labelNextVerdict(const ZeroVelocityDetector::Verdict& verdict)
{
    const RawExtras extras = m_awaitingVerdict.front();
    m_awaitingVerdict.pop_front();
    label(verdict, extras);
}

void ImuPipeline::label(const ZeroVelocityDetector::Verdict& verdict, const RawExtras& raw)
{
    const bool button = raw.button;
    Labelled s;
    s.reading = verdict.reading;
    s.rawGyroDps = raw.gyroDps;
    s.rawAccelG = raw.accelG;
    s.button = button;
    s.detectorStill = verdict.still;
    // A stance the gait's γ found and the fixed one did not is less still: σ grows as the
    // statistic's root (the statistic is a sum of squares).
    if (m_foot) {
        s.restSigmaScale = std::sqrt(std::max(1.0, verdict.statistic / m_settings.detector.threshold));
        s.stillOnlyForGait = verdict.still && verdict.statistic >= m_settings.detector.threshold;
    }
    s.edgeMoving = m_tipStillness && !m_tipStillness->push(withTipTestBias(s.reading));
    if (s.edgeMoving)
        widenTipMotionBackwards(s.reading.tS);
    if (m_hasButton) {
        s.motion = button;
        if (button) {
            if (m_lastButtonS < m_lastLabelledS) {   // a new press
                widenReleaseForwards();
                widenPressBackwards(s.reading.tS);
            }
            m_lastButtonS = s.reading.tS;
            m_releasePending = true;
        } else if (m_releasePending && s.reading.tS - m_lastButtonS > m_settings.releaseLagS) {
            widenReleaseForwards();
        }
    } else {
        s.motion = m_tipStillness ? s.edgeMoving : !s.detectorStill;
        if (s.motion)
            dropShortStillRun();
    }
    m_lastLabelledS = s.reading.tS;
    m_pending.push_back(s);
}

void ImuPipeline::widenPressBackwards(double pressS)
{
    // The tip often starts before the button goes down (seed §5.5): from the earliest motion
    // found within pressLeadS before the press, the samples are the stroke's. Not only a
    // contiguous run: halfway through a stroke the tip coasts and the accelerometer sees nothing.
    auto earliest = m_pending.rend();
    for (auto it = m_pending.rbegin(); it != m_pending.rend(); ++it) {
        if (it->motion || pressS - it->reading.tS > m_settings.pressLeadS)
            break;
        if (it->edgeMoving)
            earliest = it;
    }
    if (earliest == m_pending.rend())
        return;
    for (auto it = m_pending.rbegin(); it != std::next(earliest); ++it)
        it->motion = true;
}

void ImuPipeline::widenReleaseForwards()
{
    // … and often stops after the release: up to the last motion found within releaseLagS.
    if (!m_releasePending)
        return;
    m_releasePending = false;
    auto last = m_pending.end();
    for (auto it = m_pending.begin(); it != m_pending.end(); ++it) {
        const double sinceRelease = it->reading.tS - m_lastButtonS;
        if (sinceRelease <= 0.0)
            continue;
        if (sinceRelease > m_settings.releaseLagS || it->button)
            break;
        if (it->edgeMoving)
            last = it;
    }
    if (last == m_pending.end())
        return;
    for (auto it = m_pending.begin(); it != std::next(last); ++it)
        if (it->reading.tS > m_lastButtonS)
            it->motion = true;
}

void ImuPipeline::widenTipMotionBackwards(double movingS)
{
    markTipMotionBefore(m_pending.rbegin(), movingS);
}

void ImuPipeline::markTipMotionBefore(std::deque<Labelled>::reverse_iterator from, double movingS)
{
    // The tip test averages over a trailing window, so it sees a stroke's gentle start up to a
    // window late: the readings of that window are the stroke's (a rest integrated as motion
    // costs nothing, a motion held still by a rest's update loses its distance). Without a
    // button they are motion; with one, motion next to a press.
    const double windowS = m_settings.tipStillness.windowS;
    for (auto it = from; it != m_pending.rend() && movingS - it->reading.tS <= windowS; ++it) {
        it->edgeMoving = true;
        if (!m_hasButton)
            it->motion = true;
    }
}

void ImuPipeline::relabelWithTipTest()
{
    // The readings labelled ahead of the filter had only the calibration's gyro bias: the tip
    // test starts again on them with the bias the levelled rest measured.
    m_tipStillness->reset();
    for (auto it = m_pending.begin(); it != m_pending.end(); ++it) {
        it->edgeMoving = !m_tipStillness->push(withTipTestBias(it->reading));
        if (!m_hasButton)
            it->motion = it->edgeMoving;
        if (it->edgeMoving)
            markTipMotionBefore(std::make_reverse_iterator(it), it->reading.tS);
    }
}

void ImuPipeline::dropShortStillRun()
{
    auto it = m_pending.rbegin();
    if (it == m_pending.rend() || it->motion)
        return;
    const double lastStillS = it->reading.tS;
    auto first = it;
    while (it != m_pending.rend() && !it->motion) {
        first = it;
        ++it;
    }
    if (it == m_pending.rend())
        return;   // the run began among released samples: it was long enough
    if (lastStillS - first->reading.tS >= m_settings.minStillS)
        return;
    for (auto jt = m_pending.rbegin(); jt != it; ++jt)
        jt->motion = true;
}

void ImuPipeline::releaseSettled(std::vector<ImuStroke>& out, bool all)
{
    const double lookaheadS =
        std::max({m_settings.minStillS, m_settings.pressLeadS, m_settings.releaseLagS, m_settings.footLandingS}) + 0.05;
    while (!m_pending.empty()
           && (all || m_pending.back().reading.tS - m_pending.front().reading.tS > lookaheadS)) {
        const Labelled s = m_pending.front();
        m_pending.pop_front();
        process(s, out);
        // A stroke is handed over with the filter still at its end, so a live view's pose at
        // that moment is the stroke's place; the next readings go at the next push.
        if (!all && !out.empty())
            return;
    }
}

void ImuPipeline::process(const Labelled& sample, std::vector<ImuStroke>& out)
{
    if (!m_diagnostics.aligned) {
        align(sample);
        return;
    }
    if (sample.motion && !m_inMotion)
        m_filter.markStrokeStart(m_tipOffsetM);   // the tip as the last rest left it
    const ErrorStateFilter::Step& step = m_filter.predict(sample.reading);
    if (sample.motion || coasting(sample)) {
        m_readingsSinceRestUpdate = 0;
        if (!m_inMotion)
            startStroke(sample);
        motionStep(sample, step);
        return;
    }
    ++m_readingsSinceRestUpdate;
    if (settledRest(sample) && sample.reading.tS - m_lastRestUpdateS < m_settings.settledRestUpdateS) {
        applyReferences(sample.reading.tS);
        return;
    }
    restStep(sample, out);
}

bool ImuPipeline::coasting(const Labelled& sample)
{
    // A tip gliding at constant speed reads as still as a resting one (the middle of a slow
    // stroke, the cruise of a trapezoidal one): while the filter has it moving, the stroke goes
    // on, but not for longer than a hand glides, lest a velocity error hold a rest off for good.
    if (!m_tipStillness || m_hasButton || !m_inMotion || sample.motion) {
        m_stillInStroke = false;
        return false;
    }
    if (!m_stillInStroke)
        m_stillInStrokeSinceS = sample.reading.tS;
    m_stillInStroke = true;
    return m_filter.tipVelocityMps(m_tipOffsetM).norm() > m_settings.coastSpeedMps
        && sample.reading.tS - m_stillInStrokeSinceS < m_settings.maxCoastS;
}

bool ImuPipeline::settledRest(const Labelled& sample) const
{
    // Not the closing rest's first readings: the stroke is reported after its first update, and
    // the hand is still settling.
    return !sample.motion && !m_inMotion && m_settings.settledRestUpdateS > 0.0
        && sample.reading.tS - m_restStartS >= m_settings.fullRateRestS;
}

void ImuPipeline::align(const Labelled& sample)
{
    // Levelled on readings SHOE finds still as well: a button up is not enough. Not on the tip
    // test's: until the filter has a gyro bias, the tip test has only the calibration's, and a
    // turn-on bias a degree per second away from it turns a still tip's gravity past its threshold.
    const bool moving = (m_hasButton && sample.motion) || !sample.detectorStill;
    const double restS = m_alignmentRest.empty() ? 0.0 : sample.reading.tS - m_alignmentRest.front().reading.tS;
    const bool ready = moving ? restS >= m_settings.minAlignmentS : restS >= m_settings.alignmentS;
    if (!ready) {
        if (moving) {
            m_diagnostics.samplesBeforeAlignment += m_alignmentRest.size() + 1;
            m_alignmentRest.clear();
        } else {
            m_alignmentRest.push_back(sample);
        }
        return;
    }
    Vec3 meanForce = Vec3::Zero();
    Vec3 meanRate = Vec3::Zero();
    for (const Labelled& s : m_alignmentRest) {
        meanForce += s.reading.specificForceMs2;
        meanRate += s.reading.angularRateRadps;
    }
    meanForce /= static_cast<double>(m_alignmentRest.size());
    meanRate /= static_cast<double>(m_alignmentRest.size());
    NavigationState initial;
    initial.qBodyToNav = levelledAttitude(meanForce);
    // A pointer's levelled rest measures the gyro's bias now, whatever the calibration said; a
    // standing foot sways by a tenth of a degree per second, and keeps the calibration's.
    initial.gyroBiasRadps = m_foot ? Vec3::Zero() : meanRate;
    initial.positionM = -(initial.qBodyToNav * m_tipOffsetM);   // the tip at the origin
    m_filter.reset(initial, m_alignmentRest.back().reading);
    m_filter.markStrokeStart(m_tipOffsetM);
    if (m_tipStillness) {
        m_detector.setJudging(false);   // a pointer's rests are its button's or its tip's from here
        // The rest's mean rate is the gyro's bias only if the rest does not turn: SHOE lets a
        // slow turn's start (up to 17 deg/s) or a hand's tremor in.
        double spread = 0.0;
        for (const Labelled& s : m_alignmentRest)
            spread = std::max(spread, (s.reading.angularRateRadps - meanRate).norm());
        if (spread * kDegPerRad < m_settings.zeroRateMaxDps) {
            m_tipTestGyroBiasRadps = meanRate;
            relabelWithTipTest();
        }
    }
    m_alignmentRest.clear();
    m_diagnostics.aligned = true;
    m_restStartS = sample.reading.tS;
    m_lastRestUpdateS = sample.reading.tS;
    // The levelled frame is the first reference (docs/pipeline.md §14.1).
    while (!m_references.empty() && m_references.front() <= sample.reading.tS)
        m_references.pop_front();
    const ErrorStateFilter::Step& step = m_filter.predict(sample.reading);
    if (sample.motion) {
        startStroke(sample);
        motionStep(sample, step);
    } else {
        m_filter.zeroVelocityUpdate(m_tipOffsetM);
    }
}

void ImuPipeline::applyReferences(double tS)
{
    bool reference = false;
    while (!m_references.empty() && m_references.front() <= tS) {
        m_references.pop_front();
        reference = true;
    }
    if (!reference)
        return;
    m_filter.setReferenceHere(m_tipOffsetM);
    m_strokesSinceReference = 0;
    m_floorHeightM = 0.0;   // the tip, at rest on it, is the new origin
    m_onNewFloor = false;
}

void ImuPipeline::restStep(const Labelled& sample, std::vector<ImuStroke>& out)
{
    if (m_inMotion)
        m_closingRestPredicted = m_filter.covariance();   // the smoother starts from it
    const int readings = std::max(1, m_readingsSinceRestUpdate);
    ErrorVector correction =
        m_filter.zeroVelocityUpdate(m_tipOffsetM, readings, sample.restSigmaScale, restVertical(sample));
    if (!m_foot && m_filter.correctedRateRadps().norm() * kDegPerRad < m_settings.zeroRateMaxDps)
        correction += m_filter.zeroRateUpdate(readings);
    if (m_inMotion)
        correction += floorUpdate(sample);
    m_readingsSinceRestUpdate = 0;
    m_lastRestUpdateS = sample.reading.tS;
    m_diagnostics.gyroBiasDps = m_filter.state().gyroBiasRadps * kDegPerRad;
    if (m_inMotion) {
        m_inMotion = false;
        m_restStartS = sample.reading.tS;
        // Without a button a brief motion is the detector's doubt, not a stroke: the filter has
        // integrated it (the position holds it), it is only not reported.
        if (!m_hasButton && sample.reading.tS - m_stroke.startS < minReportedStrokeS())
            ++m_diagnostics.unreportedMotions;
        else
            out.push_back(finishStroke(correction, false));
        m_filter.endStroke();
    }
    applyReferences(sample.reading.tS);
}

RestVertical ImuPipeline::restVertical(const Labelled& sample)
{
    // A walking foot lands heel first and is still coming down, the forefoot onto the floor,
    // when SHOE first calls it still (docs/pipeline.md §14.4): a zero vertical velocity there
    // tells the filter its stride ended too low, and it lifts the stride. The landing's first
    // rest says instead that the vertical velocity is the one the accelerometer's next readings
    // bring to rest by the landing's end; the rests before that end say nothing of it.
    if (!m_foot || m_settings.footLandingS <= 0.0)
        return {};
    if (m_inMotion) {
        if (sample.stillOnlyForGait) {   // a runner's short stance: its middle is all there is
            m_landedS = -1.0e300;
            return {};
        }
        m_landedS = sample.reading.tS
            + std::min(m_settings.footLandingS, m_settings.footLandingShare * stillAheadS(sample));
        // The readings' noise over the landing, as the filter's velocity random walk has it.
        const double noise = m_filter.settings().accelNoiseMs2PerRtHz * std::sqrt(m_landedS - sample.reading.tS);
        return {true, velocityToRestMps(sample, m_landedS), noise};
    }
    if (sample.reading.tS < m_landedS)
        return {false, 0.0, 0.0};
    return {};
}

ErrorVector ImuPipeline::floorUpdate(const Labelled& sample)
{
    // Zero-velocity updates cannot see what makes a foot climb (an accelerometer turned from
    // the gyro about the axis the foot pitches about, docs/pipeline.md §14.6); the floor can.
    if (!m_foot || m_settings.footFloorSlope <= 0.0)
        return ErrorVector::Zero();
    const Vec3 tip = m_filter.tipPositionM(m_tipOffsetM);
    const double strideM = (tip - m_stroke.tipStartM).head<2>().norm();
    if (strideM < m_settings.footFloorMinStrideM)
        return ErrorVector::Zero();   // a shuffle, or a hand's stroke: not a stride
    // A landing foot is still coming down, its vertical velocity falling to zero by m_landedS.
    const double descentToComeM = 0.5 * m_filter.state().velocityMps.z() * std::max(0.0, m_landedS - sample.reading.tS);
    if (std::abs(tip.z() + descentToComeM - m_floorHeightM) > m_settings.footFloorSlope * strideM) {
        m_onNewFloor = true;
        return ErrorVector::Zero();
    }
    return m_filter.heightUpdate(m_tipOffsetM, m_floorHeightM - descentToComeM, m_settings.footFloorSigmaM);
}

double ImuPipeline::stillAheadS(const Labelled& sample) const
{
    double lastStillS = sample.reading.tS;
    for (const Labelled& next : m_pending) {
        if (next.motion)
            break;
        lastStillS = next.reading.tS;
    }
    return lastStillS - sample.reading.tS;
}

double ImuPipeline::velocityToRestMps(const Labelled& sample, double restS) const
{
    // The strapdown from this reading to restS, from the filter's attitude and zero velocity:
    // minus the vertical velocity it gains is the one that ends at rest. Only the vertical is
    // asked of it: a tilt error of δ turns gravity into δ·g horizontally but changes the
    // vertical by g·δ²/2.
    NavigationState state = m_filter.state();
    state.velocityMps.setZero();
    const double gravity = m_filter.settings().gravityMs2;
    ImuReading previous = sample.reading;
    Vec3 previousAccel = navigationAcceleration(state, previous, gravity);
    for (const Labelled& next : m_pending) {
        if (next.reading.tS > restS)
            break;
        if (next.reading.tS <= previous.tS)   // a repeated stamp: no step
            continue;
        previousAccel = propagate(state, previousAccel, previous, next.reading, gravity).accelNavMs2;
        previous = next.reading;
    }
    return -state.velocityMps.z();
}

double ImuPipeline::minReportedStrokeS() const
{
    // A pen's motions start a tip window early (widenTipMotionBackwards): a blip of the
    // detector is not a stroke for that.
    return m_settings.minStrokeS + (m_tipStillness && !m_hasButton ? m_settings.tipStillness.windowS : 0.0);
}

void ImuPipeline::startStroke(const Labelled& sample)
{
    m_inMotion = true;
    m_stroke = OpenStroke{};
    m_stroke.startS = sample.reading.tS;
    // The filter has stepped to this sample: the tip left the rest one sample earlier.
    m_stroke.tipStartM = m_filter.tipPositionM(m_tipOffsetM);
    m_stroke.qStart = m_filter.state().qBodyToNav;
    if (m_onNewFloor) {
        m_floorHeightM = m_stroke.tipStartM.z();
        m_onNewFloor = false;
    }
}

void ImuPipeline::motionStep(const Labelled& sample, const ErrorStateFilter::Step& step)
{
    checkMotionSample(sample, step.strapdown.dtS);
    m_stroke.peakAccelMs2 = std::max(m_stroke.peakAccelMs2, step.strapdown.accelNavMs2.norm());
    if (m_stroke.smoothable && sample.reading.tS - m_stroke.startS > m_settings.maxSmoothedS) {
        m_stroke.smoothable = false;
        std::vector<StepRecord>().swap(m_stroke.steps);
    }
    if (m_stroke.smoothable)
        m_stroke.steps.push_back({m_filter.state(), m_filter.covariance(), step.transition});
    if (m_settings.keepTrajectory || m_stroke.smoothable)
        m_stroke.stepTimesS.push_back(sample.reading.tS);
}

void ImuPipeline::checkMotionSample(const Labelled& sample, double dtS)
{
    if (sample.button) {
        if (m_stroke.buttonStartS < 0.0)
            m_stroke.buttonStartS = sample.reading.tS;
        m_stroke.buttonEndS = sample.reading.tS;
    }
    if (m_clock.periodS() > 0.0 && dtS > m_settings.gapFactor * m_clock.periodS()) {
        ++m_diagnostics.timeGaps;
        addFindingOnce(m_stroke.warnings, FindingCode::TimeGap,
                       "the time stamps jump by " + fixedText(dtS * 1000.0, 1) + " ms inside the stroke");
    }
    const Vec3& rate = sample.rawGyroDps;
    if (m_settings.gyroRangeDps > 0.0 && rate.allFinite() && rate.cwiseAbs().maxCoeff() >= 0.99 * m_settings.gyroRangeDps)
        addFindingOnce(m_stroke.warnings, FindingCode::GyroSaturated,
                       "the angular rate reached " + fixedText(rate.cwiseAbs().maxCoeff(), 0) + " deg/s of a "
                           + fixedText(m_settings.gyroRangeDps, 0) + " deg/s range");
    checkClippedAxes(rate);
    const double accelReadG = sample.rawAccelG.cwiseAbs().maxCoeff();
    if (m_settings.accelRangeG > 0.0 && accelReadG >= 0.99 * m_settings.accelRangeG)
        addFindingOnce(m_stroke.warnings, FindingCode::Saturated,
                       "a reading reached " + fixedText(accelReadG, 2) + " g of a ±" + fixedText(m_settings.accelRangeG, 0)
                           + " g range at " + fixedText(sample.reading.tS, 3) + " s");
    // Only while the accelerometer sees motion: a still tip before a late press reads one rate.
    if (sample.edgeMoving) {
        m_stroke.sameGyroRun = rate == m_stroke.lastRawGyroDps ? m_stroke.sameGyroRun + 1 : 0;
        m_stroke.lastRawGyroDps = rate;
    }
    if (m_stroke.sameGyroRun + 1 >= m_settings.stuckGyroSamples)
        addFindingOnce(m_stroke.warnings, FindingCode::GyroStuck,
                       "the gyro repeated one reading " + std::to_string(m_stroke.sameGyroRun + 1)
                           + " times while the pointer moved");
}

void ImuPipeline::checkClippedAxes(const Vec3& rateDps)
{
    // Real rates this fast change from one reading to the next by far more than a count; a
    // flat top is the gyro at the end of its range, whatever range the file states.
    for (int axis = 0; axis < 3; ++axis) {
        const double rate = rateDps[axis];
        const bool held = std::abs(rate) >= m_settings.clippedFloorDps && rate == m_stroke.lastAxisRateDps[axis];
        m_stroke.sameAxisRun[axis] = held ? m_stroke.sameAxisRun[axis] + 1 : 0;
        m_stroke.lastAxisRateDps[axis] = rate;
        if (m_stroke.sameAxisRun[axis] + 1 >= m_settings.clippedRunSamples)
            addFindingOnce(m_stroke.warnings, FindingCode::GyroSaturated,
                           "the " + std::string(1, static_cast<char>('x' + axis)) + " rate held at "
                               + fixedText(rate, 1) + " deg/s for " + std::to_string(m_stroke.sameAxisRun[axis] + 1)
                               + " readings: the gyro clips there");
    }
}

ImuStroke ImuPipeline::finishStroke(const ErrorVector& endCorrection, bool truncated)
{
    ImuStroke out;
    StrokeResult& r = out.stroke;
    r.index = m_strokeIndex++;
    r.startS = m_stroke.startS;
    r.endS = m_filter.lastReading().tS;
    const bool pressed = m_stroke.buttonStartS >= 0.0;
    r.buttonStartS = pressed ? m_stroke.buttonStartS : r.startS;
    r.buttonEndS = pressed ? m_stroke.buttonEndS : r.endS;
    const Vec3 tipEnd = m_filter.tipPositionM(m_tipOffsetM);
    r.displacementM = tipEnd - m_stroke.tipStartM;
    r.uncertaintyCm = sigmaAlong(m_filter.tipDisplacementCovariance(m_tipOffsetM), r.displacementM) * 100.0;
    r.tiltStart = tiltOf(m_stroke.qStart);
    r.tiltEnd = tiltOf(m_filter.state().qBodyToNav);
    r.tiltChangeDeg = m_stroke.qStart.angularDistance(m_filter.state().qBodyToNav) * kDegPerRad;
    r.peakAccelMs2 = m_stroke.peakAccelMs2;
    r.warnings = m_stroke.warnings;
    if (truncated)
        addFindingOnce(r.warnings, FindingCode::Truncated, "the data ended before the tip came to rest");
    r.headingDeg = headingDeg(m_filter.state().qBodyToNav);
    r.orientationEnd = m_filter.state().qBodyToNav;
    if (m_settings.smooth && m_stroke.smoothable && !truncated && !m_stroke.steps.empty())
        smoothPath(endCorrection, r);
    else
        forwardPath(r);
    if (!m_settings.keepTrajectory) {
        std::vector<double>().swap(r.trajectoryTS);
        std::vector<Vec3>().swap(r.positionNavM);
    }
    ++m_strokesSinceReference;
    out.chained = chainedHere(r);
    ++m_diagnostics.strokes;
    return out;
}

void ImuPipeline::smoothPath(const ErrorVector& endCorrection, StrokeResult& r) const
{
    // Rauch–Tung–Striebel backwards from the rest that ended the stroke (Groves §3.4.5): the
    // correction the zero-velocity update made there is spread over the stroke as the
    // filter's own model says the errors grew. δx_j = P_j Φ_{j+1}ᵀ P⁻¹_{j+1|j} δx_{j+1}; inside
    // a stroke nothing is measured, so P_{j+1|j} is the P_{j+1} that gave δx_{j+1} = P_{j+1} λ_{j+1}
    // and the recursion is λ_j = Φ_{j+1}ᵀ λ_{j+1}, δx_j = P_j λ_j (the same smoother in the
    // Bryson–Frazier form): one solve per stroke, at the closing rest, not one per sample.
    const std::vector<StepRecord>& steps = m_stroke.steps;
    const std::size_t n = steps.size();
    std::vector<Vec3> tip(n + 1);
    tip[n] = m_filter.tipPositionM(m_tipOffsetM);
    ErrorVector lambda = ErrorVector::Zero();
    if (!endCorrection.isZero())   // a stroke cut by the end of the data has no closing rest
        lambda = m_closingRestPredicted.ldlt().solve(endCorrection);
    const Transition* nextTransition = &m_filter.lastStep().transition;
    for (std::size_t j = n; j-- > 0;) {
        const StepRecord& s = steps[j];
        lambda = nextTransition->transposeTimes(lambda);
        const ErrorVector error = s.covariance * lambda;
        const Quat q = (quaternionFromRotationVector(error.segment<3>(error_index::kAttitude)) * s.state.qBodyToNav);
        tip[j] = s.state.positionM + error.segment<3>(error_index::kPosition) + q * m_tipOffsetM;
        nextTransition = &s.transition;
    }
    r.pathLengthM = 0.0;
    Vec3 previous = m_stroke.tipStartM;
    r.trajectoryTS.clear();
    r.positionNavM.clear();
    for (std::size_t j = 0; j <= n; ++j) {
        r.pathLengthM += (tip[j] - previous).norm();
        previous = tip[j];
        r.trajectoryTS.push_back(j < n ? m_stroke.stepTimesS[j] : r.endS);
        r.positionNavM.push_back(tip[j] - m_stroke.tipStartM);
    }
}

void ImuPipeline::forwardPath(StrokeResult& r) const
{
    // Without the smoother only the ends are kept: the path is the straight line between them.
    r.pathLengthM = r.displacementM.norm();
    r.trajectoryTS = {r.startS, r.endS};
    r.positionNavM = {Vec3::Zero(), r.displacementM};
}

ChainedStroke ImuPipeline::chainedHere(const StrokeResult& r) const
{
    ChainedStroke c;
    c.index = r.index;
    c.number = m_strokesSinceReference;
    c.positionM = m_filter.tipPositionM(m_tipOffsetM);
    c.startPositionM = m_stroke.tipStartM;
    const Mat3 covariance = m_filter.tipPositionCovariance(m_tipOffsetM);
    c.positionSigmaM = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
    c.distanceFromReferenceM = c.positionM.norm();
    c.distanceSigmaM = sigmaAlong(covariance, c.positionM);
    c.tiltStart = r.tiltStart;
    return c;
}

} // namespace accelnav::dsp::inertial
