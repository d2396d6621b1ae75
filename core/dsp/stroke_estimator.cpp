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

double restNoiseAxisG(const std::vector<Vec3>& a, IndexRange r)
{
    if (r.size() < 2)
        return 0.0;
    Vec3 mean = Vec3::Zero();
    for (std::size_t k = r.begin; k < r.end; ++k)
        mean += a[k];
    mean /= static_cast<double>(r.size());
    double sum2 = 0.0;
    for (std::size_t k = r.begin; k < r.end; ++k)
        sum2 += (a[k] - mean).squaredNorm();
    return std::sqrt(sum2 / (3.0 * static_cast<double>(r.size() - 1)));
}

double maxDeviationG(const std::vector<Vec3>& a, IndexRange r)
{
    if (r.empty())
        return 0.0;
    Vec3 mean = Vec3::Zero();
    for (std::size_t k = r.begin; k < r.end; ++k)
        mean += a[k];
    mean /= static_cast<double>(r.size());
    double worst = 0.0;
    for (std::size_t k = r.begin; k < r.end; ++k)
        worst = std::max(worst, (a[k] - mean).norm());
    return worst;
}

void addWarning(std::vector<std::string>& warnings, const char* code)
{
    if (std::find(warnings.begin(), warnings.end(), code) == warnings.end())
        warnings.emplace_back(code);
}

} // namespace

StrokeEstimator::StrokeEstimator(const PipelineSettings& settings)
    : m_settings(settings)
{
}

StrokeResult StrokeEstimator::estimate(const StrokeWindow& window, int index)
{
    const PipelineSettings& s = m_settings;
    StrokeResult r;
    r.index = index;
    const std::size_t n = window.samples.size();
    m_tS.resize(n);
    m_bodyG.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        m_tS[k] = window.samples[k].tS;
        m_bodyG[k] = window.samples[k].accelG;
    }
    if (n < 2) {
        addWarning(r.warnings, warning::kShortRest);
        return r;
    }

    // seed §3.3.2: low-pass, offline without the group delay.
    if (s.lowPassEnabled) {
        FirFilter::Settings fir = s.lowPass;
        fir.sampleRateHz = window.sampleRateHz;
        FirFilter(fir).filterZeroDelay(m_bodyG, m_filteredG);
    } else {
        m_filteredG = m_bodyG;
    }

    // seed §3.5 / SPEC §4.3: where the motion is.
    MotionBounds bounds = buttonMotionBounds(n, window.pressIndex, window.releaseIndex);
    if (s.segmentation != SegmentationMode::Button) {
        RefineSettings refine = s.refine;
        bounds = refineMotionBounds(m_filteredG, window.pressIndex, window.releaseIndex, window.sampleRateHz, refine);
        if (!bounds.refined)
            addWarning(r.warnings, warning::kNotRefined);
    }
    if (bounds.motion.size() < 2) {
        addWarning(r.warnings, warning::kShortRest);
        return r;
    }

    // seed §3.4–3.6: tilt through the stroke, to the navigation frame, gravity out.
    Tilt tiltBefore;
    Tilt tiltAfter;
    double gravityResidualMg = 0.0;
    if (s.gravity == GravityReference::ObservedTrend) {
        const GravityTrend trend = fitGravityTrend(m_tS, m_filteredG, bounds.restBefore, bounds.restAfter);
        removeGravityTrend(m_tS, m_filteredG, trend, s.gravityMs2, m_tilt, m_navMs2);
        tiltBefore = m_tilt[bounds.motion.begin];
        tiltAfter = m_tilt[bounds.motion.end - 1];
    } else {
        TiltEstimator tilt(s.tilt);
        tilt.estimate(m_tS, m_filteredG, bounds.restBefore, bounds.motion, bounds.restAfter, m_tilt);
        GravityRemover::Settings gs;
        gs.mode = s.gravity == GravityReference::Nominal ? GravityRemover::Mode::Nominal : GravityRemover::Mode::Observed;
        gs.gravityMs2 = s.gravityMs2;
        GravityRemover gravity(gs);
        gravity.process(m_tS, m_filteredG, m_tilt, bounds.restBefore, bounds.motion, bounds.restAfter, m_navMs2);
        tiltBefore = tilt.diagnostics().before;
        tiltAfter = tilt.diagnostics().after;
        gravityResidualMg = gravity.diagnostics().gravityResidualMg;
    }
    const double tiltChangeRad = std::acos(std::clamp(
        gravityInBody(tiltBefore, 1.0).dot(gravityInBody(tiltAfter, 1.0)), -1.0, 1.0));

    // seed §3.7–3.8: ZVC and double integration over the motion.
    ZeroVelocityCompensator zvc({s.zvc, s.integrator, window.sampleRateHz});
    zvc.process(m_navMs2, bounds.restBefore, bounds.motion, bounds.restAfter, m_compensatedMs2, m_velocityRawMs,
                m_velocityMs);
    Integrator positionIntegrator({s.integrator, window.sampleRateHz});
    positionIntegrator.integrate(m_velocityMs, m_positionM);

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

    r.tiltStart = tiltBefore;
    r.tiltEnd = tiltAfter;
    r.tiltChangeDeg = tiltChangeRad * kRadToDeg;

    // Warnings (SPEC §4.8).
    const double minRest = s.refine.minRestS * window.sampleRateHz;
    if (static_cast<double>(bounds.restBefore.size()) < minRest || static_cast<double>(bounds.restAfter.size()) < minRest)
        addWarning(r.warnings, warning::kShortRest);
    if (maxDeviationG(m_filteredG, bounds.restBefore) > kMovedDuringRestG
        || maxDeviationG(m_filteredG, bounds.restAfter) > kMovedDuringRestG)
        addWarning(r.warnings, warning::kMovedDuringRest);
    const double clipG = s.rangeG - 1.0 / std::max(s.countsPerG, 1.0);
    for (std::size_t k = bounds.motion.begin; k < bounds.motion.end; ++k) {
        if (m_bodyG[k].cwiseAbs().maxCoeff() >= clipG) {
            addWarning(r.warnings, warning::kSaturated);
            break;
        }
    }
    if (window.droppedSamples > 0)
        addWarning(r.warnings, warning::kDroppedSamples);
    if (r.tiltChangeDeg > kLargeTiltChangeDeg)
        addWarning(r.warnings, warning::kLargeTiltChange);
    if (window.endOfData && static_cast<double>(bounds.restAfter.size()) < minRest)
        addWarning(r.warnings, warning::kTruncated);

    // Uncertainty (seed ch. 5).
    const IndexRange motionOnly{bounds.motion.begin, bounds.stillTail.empty() ? bounds.motion.end : bounds.stillTail.begin};
    ErrorModelInputs em;
    em.motionDurationS = (static_cast<double>(motionOnly.size()) - 1.0) / window.sampleRateHz;
    em.buttonDurationS = r.buttonEndS - r.buttonStartS;
    em.integrationDurationS = (static_cast<double>(m) - 1.0) / window.sampleRateHz;
    em.sampleRateHz = window.sampleRateHz;
    em.noiseAxisMs2 = s.gravityMs2 * std::max(restNoiseAxisG(m_bodyG, bounds.restBefore), restNoiseAxisG(m_bodyG, bounds.restAfter));
    em.restSamples = std::min(bounds.restBefore.size(), bounds.restAfter.size());
    em.tiltChangeRad = tiltChangeRad;
    em.gravityMs2 = s.gravityMs2;
    if (s.gravity == GravityReference::Nominal)
        em.gravityResidualMs2 = gravityResidualMg * 1e-3 * s.gravityMs2;
    em.segmentationSigmaS = s.segmentationSigmaS;
    em.distanceM = r.displacementM.norm();
    em.peakAccelMs2 = r.peakAccelMs2;
    em.resolutionMs2 = s.countsPerG > 0.0 ? s.gravityMs2 / s.countsPerG : 0.0;
    r.uncertainty = estimateUncertainty(em, r.uncertaintyCm);
    if (r.uncertainty.resolutionCm > 0.0)
        addWarning(r.warnings, warning::kBelowResolution);

    if (s.keepTraces) {
        StrokeTraces& tr = r.traces;
        tr.tS = m_tS;
        tr.accelBodyG = m_bodyG;
        tr.accelFilteredG = m_filteredG;
        tr.tiltSample.resize(n);
        for (std::size_t k = 0; k < n; ++k)
            tr.tiltSample[k] = tiltFromGravity(m_filteredG[k]);
        tr.tiltEstimate = m_tilt;
        tr.accelNavMs2 = m_navMs2;
        tr.velocityRawMs = m_velocityRawMs;
        tr.accelCompensatedMs2 = m_compensatedMs2;
        tr.velocityMs = m_velocityMs;
    }
    return r;
}

} // namespace accelnav::dsp
