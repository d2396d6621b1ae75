#include "dsp/stroke_estimator.h"

#include "dsp/error_model.h"
#include "dsp/fir_filter.h"
#include "dsp/gravity_trend.h"
#include "dsp/integrator.h"
#include "dsp/rotation.h"
#include "dsp/zvc.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace accelnav::dsp {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kMovedDuringRestG = 0.03;   ///< about two counts of a 64 counts/g sensor
constexpr double kLargeTiltChangeDeg = 5.0;
constexpr double kNegligiblePathEffectM = 1e-7;   ///< 0.1 µm: below the result's 0.1 µm (1e-5 cm) rounding

double restNoiseAxisG(const std::vector<Vec3>& a, IndexRange r)
{
    if (r.size() < 2)
        return 0.0;
    const Vec3 mean = meanOver(a, r);
    double sum2 = 0.0;
    for (std::size_t k = r.begin; k < r.end; ++k)
        sum2 += (a[k] - mean).squaredNorm();
    return std::sqrt(sum2 / (3.0 * static_cast<double>(r.size() - 1)));
}

double maxDeviationG(const std::vector<Vec3>& a, IndexRange r)
{
    if (r.empty())
        return 0.0;
    const Vec3 mean = meanOver(a, r);
    double worst = 0.0;
    for (std::size_t k = r.begin; k < r.end; ++k)
        worst = std::max(worst, (a[k] - mean).norm());
    return worst;
}

/// The part of v at right angles to the direction of gravity g: what tilts the
/// navigation frame's horizontal plane.
double horizontalPart(const Vec3& v, const Vec3& gravityG)
{
    const double g2 = gravityG.squaredNorm();
    if (!(g2 > 0.0))
        return v.norm();
    return (v - (v.dot(gravityG) / g2) * gravityG).norm();
}

} // namespace

StrokeEstimator::StrokeEstimator(const PipelineSettings& settings)
    : m_settings(settings)
{
}

StrokeResult StrokeEstimator::estimate(const StrokeWindow& fullWindow, int index)
{
    StrokeResult r;
    r.index = index;
    const StrokeWindow window = trimNeighbours(fullWindow);
    loadWindow(window);
    if (m_tS.size() < 2) {
        addFindingOnce(r.warnings, FindingCode::ShortRest, "the stroke's window holds fewer than 2 samples");
        return r;
    }
    lowPass(window.sampleRateHz, r.warnings);
    const double resolutionG = window.resolutionG > 0.0 ? window.resolutionG
        : (m_settings.countsPerG > 0.0 ? 1.0 / m_settings.countsPerG : 0.0);
    const MotionBounds bounds = findMotion(window, resolutionG, r.warnings);
    if (bounds.motion.size() < 2) {
        addFindingOnce(r.warnings, FindingCode::ShortRest, "the motion between the rests is shorter than 2 samples");
        return r;
    }
    const GravityOutcome gravity = removeGravity(bounds, window.sampleRateHz);
    compensateAndIntegrate(bounds, window.sampleRateHz);
    describe(window, bounds, gravity, r);
    addWarnings(window, bounds, r);
    addUncertainty(window, bounds, gravity, resolutionG, r);
    if (m_settings.keepTraces)
        keepTraces(r);
    return r;
}

StrokeWindow StrokeEstimator::trimNeighbours(const StrokeWindow& window) const
{
    // A hand may finish a stroke after releasing the button and start the next before
    // pressing it: next to a neighbour's button edge the "rest" may still be moving.
    const double rateHz = window.sampleRateHz;
    const std::size_t n = window.samples.size();
    std::size_t begin = 0;
    std::size_t end = n;
    const auto samples = [rateHz](double seconds) { return static_cast<std::size_t>(std::lround(std::max(0.0, seconds) * rateHz)); };
    if (window.startsAtPreviousRelease)
        begin = std::min(samples(m_settings.neighbourLagS), window.pressIndex / 2);
    if (window.endsAtNextPress)
        end = n - std::min(samples(m_settings.neighbourLeadS), (n - std::min(n, window.releaseIndex)) / 2);
    if (begin == 0 && end == n)
        return window;
    StrokeWindow trimmed = window;
    trimmed.samples.assign(window.samples.begin() + static_cast<std::ptrdiff_t>(begin),
                           window.samples.begin() + static_cast<std::ptrdiff_t>(end));
    trimmed.pressIndex = window.pressIndex - begin;
    trimmed.releaseIndex = std::min(window.releaseIndex, end) - begin;
    return trimmed;
}

void StrokeEstimator::loadWindow(const StrokeWindow& window)
{
    const std::size_t n = window.samples.size();
    m_tS.resize(n);
    m_bodyG.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        m_tS[k] = window.samples[k].tS;
        m_bodyG[k] = window.samples[k].accelG;
    }
}

void StrokeEstimator::lowPass(double sampleRateHz, std::vector<Finding>& warnings)
{
    // seed §3.3.2: low-pass, offline without the group delay.
    FirFilter::Settings fir = m_settings.lowPass;
    fir.sampleRateHz = sampleRateHz;
    fir = FirFilter::fitToRate(fir);
    std::optional<Finding> refused = m_settings.lowPassEnabled ? FirFilter::check(fir) : std::nullopt;
    if (refused)
        addFindingOnce(warnings, FindingCode::LowPassSkipped, refused->message);
    if (!m_settings.lowPassEnabled || refused) {
        m_filteredG = m_bodyG;
        return;
    }
    FirFilter(fir).filterZeroDelay(m_bodyG, m_filteredG);
}

MotionBounds StrokeEstimator::findMotion(const StrokeWindow& window, double resolutionG,
                                         std::vector<Finding>& warnings) const
{
    // seed §3.5, docs/pipeline.md §5.2: where the motion is.
    const std::size_t n = m_tS.size();
    if (m_settings.segmentation == SegmentationMode::Button)
        return buttonMotionBounds(n, window.pressIndex, window.releaseIndex);
    RefineSettings refine = m_settings.refine;
    if (resolutionG > 0.0 && m_settings.refineFloorCounts > 0.0)
        refine.minThresholdG = std::max(m_settings.refineFloorCounts * resolutionG, refine.minMotionG);
    const MotionBounds bounds = refineMotionBounds(m_filteredG, window.pressIndex, window.releaseIndex,
                                                   window.sampleRateHz, refine);
    if (!bounds.refined) {
        addFindingOnce(warnings, FindingCode::NotRefined,
                       "no motion above " + fixedText(1000.0 * refine.minThresholdG, 1)
                           + " mg between the rests: the button times were used");
        if (refine.fallbackLeadS > 0.0 || refine.fallbackLagS > 0.0) {
            addFindingOnce(warnings, FindingCode::ButtonWindow,
                           "measured over the button window widened by " + fixedText(refine.fallbackLeadS, 2)
                               + " s before and " + fixedText(refine.fallbackLagS, 2) + " s after");
        }
    }
    return bounds;
}

StrokeEstimator::GravityOutcome StrokeEstimator::removeGravity(const MotionBounds& bounds, double sampleRateHz)
{
    // seed §3.4–3.6: tilt through the stroke, to the navigation frame, gravity out.
    const PipelineSettings& s = m_settings;
    GravityOutcome out;
    if (s.gravity == GravityReference::RestLevels)
        return removeRestLevelGravity(bounds, sampleRateHz);
    if (s.gravity == GravityReference::ObservedTrend) {
        const GravityTrend trend = fitGravityTrend(m_tS, m_filteredG, bounds.restBefore, bounds.restAfter);
        removeGravityTrend(m_tS, m_filteredG, trend, s.gravityMs2, m_tilt, m_navMs2);
        out.before = m_tilt[bounds.motion.begin];
        out.after = m_tilt[bounds.motion.end - 1];
        return out;
    }
    TiltEstimator tilt(s.tilt);
    tilt.estimate(m_tS, m_filteredG, bounds.restBefore, bounds.motion, bounds.restAfter, m_tilt);
    GravityRemover::Settings gs;
    gs.mode = s.gravity == GravityReference::Nominal ? GravityRemover::Mode::Nominal : GravityRemover::Mode::Observed;
    gs.gravityMs2 = s.gravityMs2;
    GravityRemover gravity(gs);
    gravity.process(m_tS, m_filteredG, m_tilt, bounds.restBefore, bounds.motion, bounds.restAfter, m_navMs2);
    out.before = tilt.diagnostics().before;
    out.after = tilt.diagnostics().after;
    out.residualMg = gravity.diagnostics().gravityResidualMg;
    return out;
}

StrokeEstimator::GravityOutcome StrokeEstimator::removeRestLevelGravity(const MotionBounds& bounds,
                                                                        double sampleRateHz)
{
    const PipelineSettings& s = m_settings;
    // Fitted to the readings before the low-pass: their samples are independent, as the
    // comparison of the two models in fitRestLevels assumes, and the filter has not
    // smeared the motion's edges into them.
    const RestLevels levels = fitRestLevels(m_tS, m_bodyG, bounds.restBefore, bounds.restAfter, m_tS[bounds.motion.begin],
                                            m_tS[bounds.motion.end - 1], s.restLevels);
    // A first pass spreads the turn linearly in time; its trajectory gives the motion's
    // progress, and the second pass spreads the turn over the blend of both shapes.
    // The constant ZVC and the integration read the motion alone; the rests are needed
    // only for eq. 5.36's fit and the review's traces.
    const IndexRange needed = s.zvc == ZvcMode::LinearDrift || s.keepTraces
        ? IndexRange{0, m_tS.size()} : bounds.motion;
    turnShare(m_tS, bounds.motion, bounds.found, {}, 1.0, m_turnShare);
    removeRestLevels(m_tS, m_filteredG, levels, m_turnShare, s.gravityMs2, m_navMs2, nullptr, needed);
    const Vec3 turn = levels.turnG();
    // A second pass only where the turn's path can matter: whatever the path, a turn
    // moves the end of the stroke by less than |turn|·T²/8, here far below a micrometre
    // when the rests agree with one line.
    const double spanS = m_tS[bounds.motion.end - 1] - m_tS[bounds.motion.begin];
    const double largestPathEffectM = s.gravityMs2 * turn.norm() * spanS * spanS / 8.0;
    if (s.turnLinearWeight < 1.0 && largestPathEffectM > kNegligiblePathEffectM) {
        compensateAndIntegrate(bounds, sampleRateHz);
        progressAlong(m_positionM, m_progress);
        turnShare(m_tS, bounds.motion, bounds.found, m_progress, s.turnLinearWeight, m_turnShare);
        removeRestLevels(m_tS, m_filteredG, levels, m_turnShare, s.gravityMs2, m_navMs2, nullptr, needed);
    }
    // The per-sample tilt only for the review's traces; the description needs its ends.
    m_tilt.resize(m_tS.size());
    for (std::size_t k = 0; k < m_tS.size(); ++k)
        if (s.keepTraces || k == bounds.motion.begin || k == bounds.motion.end - 1)
            m_tilt[k] = tiltFromGravity(stillReadingG(levels, m_tS[k], m_turnShare[k]));
    GravityOutcome out;
    out.before = m_tilt[bounds.motion.begin];
    out.after = m_tilt[bounds.motion.end - 1];
    out.turnMs2 = s.gravityMs2 * horizontalPart(turn, levels.beforeG);
    out.levelChangeMs2 = s.gravityMs2 * horizontalPart(levels.afterG - levels.beforeG, levels.beforeG);
    out.driftMs2PerS = s.gravityMs2 * horizontalPart(levels.driftGPerS, levels.beforeG);
    return out;
}

void StrokeEstimator::compensateAndIntegrate(const MotionBounds& bounds, double sampleRateHz)
{
    // seed §3.7–3.8: ZVC and double integration over the motion.
    ZeroVelocityCompensator zvc({m_settings.zvc, m_settings.integrator, sampleRateHz});
    zvc.process(m_navMs2, bounds.restBefore, bounds.motion, bounds.restAfter, m_compensatedMs2, m_velocityRawMps,
                m_velocityMps);
    Integrator positionIntegrator({m_settings.integrator, sampleRateHz});
    positionIntegrator.integrate(m_velocityMps, m_positionM);
}

void StrokeEstimator::describe(const StrokeWindow& window, const MotionBounds& bounds, const GravityOutcome& gravity,
                               StrokeResult& r) const
{
    const std::size_t n = m_tS.size();
    const std::size_t m = bounds.motion.size();
    r.startS = m_tS[bounds.motion.begin];
    r.endS = m_tS[bounds.motion.end - 1];
    r.buttonStartS = m_tS[std::min(window.pressIndex, n - 1)];
    r.buttonEndS = m_tS[std::clamp<std::size_t>(window.releaseIndex, 1, n) - 1];
    r.displacementM = m_positionM.back();
    r.trajectoryTS.assign(m_tS.begin() + static_cast<std::ptrdiff_t>(bounds.motion.begin),
                          m_tS.begin() + static_cast<std::ptrdiff_t>(bounds.motion.end));
    r.positionNavM = m_positionM;
    for (std::size_t k = 1; k < m; ++k)
        r.pathLengthM += (m_positionM[k] - m_positionM[k - 1]).norm();
    for (std::size_t k = 0; k < m; ++k)
        r.peakAccelMs2 = std::max(r.peakAccelMs2, m_compensatedMs2[k].norm());
    r.tiltStart = gravity.before;
    r.tiltEnd = gravity.after;
    r.tiltChangeDeg = kRadToDeg * std::acos(std::clamp(
        gravityInBody(gravity.before, 1.0).dot(gravityInBody(gravity.after, 1.0)), -1.0, 1.0));
}

void StrokeEstimator::addWarnings(const StrokeWindow& window, const MotionBounds& bounds, StrokeResult& r) const
{
    // docs/pipeline.md §9.
    const PipelineSettings& s = m_settings;
    const double minRest = s.refine.minRestS * window.sampleRateHz;
    const auto before = static_cast<double>(bounds.restBefore.size());
    const auto after = static_cast<double>(bounds.restAfter.size());
    if (before < minRest || after < minRest) {
        addFindingOnce(r.warnings, FindingCode::ShortRest,
                       "rests of " + fixedText(before / window.sampleRateHz, 2) + " s before and "
                           + fixedText(after / window.sampleRateHz, 2) + " s after, " + fixedText(s.refine.minRestS, 2)
                           + " s wanted");
    }
    const double restMovedG
        = std::max(maxDeviationG(m_filteredG, bounds.restBefore), maxDeviationG(m_filteredG, bounds.restAfter));
    if (restMovedG > kMovedDuringRestG) {
        addFindingOnce(r.warnings, FindingCode::MovedDuringRest,
                       "a rest strayed " + fixedText(1000.0 * restMovedG, 0) + " mg from its mean (at most "
                           + fixedText(1000.0 * kMovedDuringRestG, 0) + " mg)");
    }
    const double clipG = s.rangeG - 1.0 / std::max(s.countsPerG, 1.0);
    for (std::size_t k = bounds.motion.begin; k < bounds.motion.end; ++k) {
        if (m_bodyG[k].cwiseAbs().maxCoeff() >= clipG) {
            addFindingOnce(r.warnings, FindingCode::Saturated,
                           "a reading reached the ±" + fixedText(s.rangeG, 1) + " g range at " + fixedText(m_tS[k], 3)
                               + " s");
            break;
        }
    }
    if (window.droppedSamples > 0) {
        addFindingOnce(r.warnings, FindingCode::DroppedSamples,
                       std::to_string(window.droppedSamples) + " samples missing in the window");
    }
    if (r.tiltChangeDeg > kLargeTiltChangeDeg) {
        addFindingOnce(r.warnings, FindingCode::LargeTiltChange,
                       "the tilt changed by " + fixedText(r.tiltChangeDeg, 1) + "° (at most "
                           + fixedText(kLargeTiltChangeDeg, 0) + "°)");
    }
    if (window.endOfData && after < minRest) {
        addFindingOnce(r.warnings, FindingCode::Truncated,
                       "the data ended after a rest of " + fixedText(after / window.sampleRateHz, 2) + " s");
    }
}

void StrokeEstimator::addUncertainty(const StrokeWindow& window, const MotionBounds& bounds,
                                     const GravityOutcome& gravity, double resolutionG, StrokeResult& r) const
{
    // Uncertainty (seed ch. 5, docs/pipeline.md §10).
    const PipelineSettings& s = m_settings;
    const double rateHz = window.sampleRateHz;
    const IndexRange motionOnly{bounds.motion.begin, bounds.stillTail.empty() ? bounds.motion.end : bounds.stillTail.begin};
    ErrorModelInputs em;
    em.motionDurationS = (static_cast<double>(motionOnly.size()) - 1.0) / rateHz;
    em.buttonDurationS = r.buttonEndS - r.buttonStartS;
    em.integrationDurationS = (static_cast<double>(bounds.motion.size()) - 1.0) / rateHz;
    em.sampleRateHz = rateHz;
    em.noiseAxisMs2 = s.gravityMs2 * std::max(restNoiseAxisG(m_bodyG, bounds.restBefore), restNoiseAxisG(m_bodyG, bounds.restAfter));
    em.restSamples = std::min(bounds.restBefore.size(), bounds.restAfter.size());
    em.tiltChangeRad = r.tiltChangeDeg / kRadToDeg;
    em.gravityMs2 = s.gravityMs2;
    if (s.gravity == GravityReference::Nominal)
        em.gravityResidualMs2 = gravity.residualMg * 1e-3 * s.gravityMs2;
    em.segmentationSigmaS = s.segmentationSigmaS;
    em.distanceM = r.displacementM.norm();
    em.peakAccelMs2 = r.peakAccelMs2;
    em.resolutionMs2 = s.gravityMs2 * resolutionG;
    if (s.gravity == GravityReference::RestLevels) {
        em.turnPath = true;
        em.turnMs2 = gravity.turnMs2;
        em.turnLinearWeight = s.turnLinearWeight;
        em.levelChangeMs2 = gravity.levelChangeMs2;
    }
    em.buttonWindow = hasFinding(r.warnings, FindingCode::ButtonWindow);
    r.uncertainty = estimateUncertainty(em, r.uncertaintyCm);
    if (r.uncertainty.resolutionCm > 0.0) {
        addFindingOnce(r.warnings, FindingCode::BelowResolution,
                       fixedText(r.uncertainty.resolutionCm, 3) + " cm of the motion may be below the sensor's resolution");
    }
}

void StrokeEstimator::keepTraces(StrokeResult& r) const
{
    StrokeTraces& tr = r.traces;
    tr.tS = m_tS;
    tr.accelBodyG = m_bodyG;
    tr.accelFilteredG = m_filteredG;
    tr.tiltSample.resize(m_tS.size());
    for (std::size_t k = 0; k < m_tS.size(); ++k)
        tr.tiltSample[k] = tiltFromGravity(m_filteredG[k]);
    tr.tiltEstimate = m_tilt;
    tr.accelNavMs2 = m_navMs2;
    tr.velocityRawMps = m_velocityRawMps;
    tr.accelCompensatedMs2 = m_compensatedMs2;
    tr.velocityMps = m_velocityMps;
}

} // namespace accelnav::dsp
