#include "ui/calibration/pose_capture.h"

#include "dsp/calibration_fit.h"
#include "dsp/still_pose_detector.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace accelnav::ui {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double angleBetweenDeg(const dsp::Vec3& a, const dsp::Vec3& b)
{
    const double na = a.norm();
    const double nb = b.norm();
    if (!(na > 0.0) || !(nb > 0.0))
        return 0.0;
    return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0)) * kRadToDeg;
}

} // namespace

PoseCapture::PoseCapture(const PoseCaptureSettings& settings)
    : m_settings(settings)
{
}

void PoseCapture::setSettings(const PoseCaptureSettings& settings)
{
    m_settings = settings;
    m_run = {};
    m_episode = {};
}

void PoseCapture::reset()
{
    m_window.clear();
    m_status = {};
    m_run = {};
    m_episode = {};
    m_poses.clear();
    m_poseSamples.clear();
    m_stream.clear();
    m_events.clear();
    m_freePoseCount = 0;
    m_smallestStep = 0.0;
}

void PoseCapture::push(std::span<const dsp::Sample> samples)
{
    for (const dsp::Sample& s : samples) {
        // Time running backwards is a new source (the simulated pointer restarted, a
        // replay began): the hold in progress ends there, the poses taken stay.
        if (!m_window.empty() && s.tS < m_window.back().tS) {
            m_window.clear();
            m_stream.clear();
            m_run = {};
            m_episode = {};
        }
        keepInStream(s);
        update(s);
    }
}

void PoseCapture::finish()
{
    endRun(true);
}

std::vector<PoseEvent> PoseCapture::takeEvents()
{
    return std::exchange(m_events, {});
}

bool PoseCapture::hasPose(const std::string& label) const
{
    return std::any_of(m_poses.begin(), m_poses.end(), [&](const dsp::CalibrationPose& p) { return p.label == label; });
}

void PoseCapture::removePose(const std::string& label)
{
    for (std::size_t p = m_poses.size(); p-- > 0;) {
        if (m_poses[p].label == label) {
            m_poses.erase(m_poses.begin() + static_cast<std::ptrdiff_t>(p));
            m_poseSamples.erase(m_poseSamples.begin() + static_cast<std::ptrdiff_t>(p));
        }
    }
    // The hold in progress may have been that pose: it must be held again from the start.
    m_run = {};
    m_episode = {};
}

std::string PoseCapture::labelFor(const dsp::Vec3& meanG, double& angleDeg) const
{
    angleDeg = dsp::angleToNearestAxisDeg(meanG);
    return angleDeg <= m_settings.axisMaxDeg ? dsp::nearestAxisLabel(meanG) : std::string();
}

void PoseCapture::unquantiseMeans()
{
    // As the command line's detector does (still_pose_detector.cpp), axis by axis.
    if (!(m_smallestStep > 0.0))
        return;
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<std::vector<double>> windows(m_poseSamples.size());
        for (std::size_t p = 0; p < m_poseSamples.size(); ++p) {
            windows[p].reserve(m_poseSamples[p].size());
            for (const dsp::Sample& s : m_poseSamples[p])
                windows[p].push_back(s.accelG[axis]);
        }
        const double sigma = dsp::quantisedNoiseSigma(windows, m_smallestStep);
        if (!(sigma > 0.0))
            continue;
        for (std::size_t p = 0; p < m_poses.size(); ++p)
            m_poses[p].meanRawG[axis] = dsp::unquantisedMean(windows[p], m_smallestStep, sigma);
    }
}

void PoseCapture::update(const dsp::Sample& sample)
{
    if (!m_window.empty()) {
        for (int a = 0; a < 3; ++a) {
            const double step = std::abs(sample.accelG[a] - m_window.back().accelG[a]);
            if (step > 1e-12 && (m_smallestStep == 0.0 || step < m_smallestStep))
                m_smallestStep = step;
        }
    }
    m_window.push_back(sample);
    while (m_window.size() > 1 && sample.tS - m_window.front().tS > m_settings.windowS)
        m_window.pop_front();

    const double spanS = sample.tS - m_window.front().tS;
    const bool full = m_window.size() >= 8 && spanS >= 0.8 * m_settings.windowS;
    const double n = static_cast<double>(m_window.size());
    dsp::Vec3 mean = dsp::Vec3::Zero();
    for (const dsp::Sample& s : m_window)
        mean += s.accelG;
    mean /= n;
    dsp::Vec3 sumSquares = dsp::Vec3::Zero();
    for (const dsp::Sample& s : m_window) {
        const dsp::Vec3 d = s.accelG - mean;
        sumSquares += d.cwiseProduct(d);
    }
    const double magnitude = mean.norm();
    const double stdRaw = n > 1.0 ? std::sqrt(sumSquares.maxCoeff() / (n - 1.0)) : 0.0;

    // Standard deviation in mg of gravity, whatever the raw unit (as summarisePose does).
    m_status.haveData = true;
    m_status.meanG = mean;
    m_status.magnitudeG = magnitude;
    m_status.windowStdMg = magnitude > 0.0 ? 1000.0 * m_settings.gravityG * stdRaw / magnitude : 0.0;
    m_status.nearestAxis = dsp::nearestAxisLabel(mean);
    m_status.axisAngleDeg = dsp::angleToNearestAxisDeg(mean);
    m_status.still = full && m_status.windowStdMg < m_settings.stillStdMg;
    if (!full)
        return;

    if (!m_status.still) {
        if (m_run.active)
            endRun(true);
        m_episode.unsteadyStdSumMg += m_status.windowStdMg;
        ++m_episode.unsteadyWindows;
    } else if (!m_run.active) {
        m_run.active = true;
        m_run.referenceG = mean;
        m_run.samples.assign(m_window.begin(), m_window.end());
        m_run.label = labelFor(mean, m_run.axisAngleDeg);
    } else {
        const double driftDeg = angleBetweenDeg(mean, m_run.referenceG);
        if (driftDeg > m_settings.driftDeg) {
            // Still from moment to moment, yet turning slowly: not one pose.
            m_episode.drifted = true;
            m_episode.worstDriftDeg = std::max(m_episode.worstDriftDeg, driftDeg);
            endRun(true);
            m_run.active = true;
            m_run.referenceG = mean;
            m_run.samples.assign(m_window.begin(), m_window.end());
            m_run.label = labelFor(mean, m_run.axisAngleDeg);
        } else if (!m_run.decided || m_run.capturedIndex) {
            m_run.samples.push_back(sample);
        }
    }

    const double runS = m_run.active && !m_run.samples.empty() ? m_run.samples.back().tS - m_run.samples.front().tS : 0.0;
    if (m_run.active)
        decide(sample.tS);
    m_status.holdingLabel = m_run.active ? m_run.label : std::string();
    m_status.holdProgress = m_run.active && !m_run.decided ? std::clamp(runS / m_settings.holdS, 0.0, 1.0)
                          : m_run.capturedIndex                 ? 1.0
                                                                : 0.0;
    watchEpisode(sample.tS, m_run.active && !m_run.decided ? runS : 0.0);
}

void PoseCapture::decide(double nowS)
{
    const double runS = m_run.samples.back().tS - m_run.samples.front().tS;
    if (m_run.capturedIndex) {
        if (runS >= m_settings.maxPoseS) {
            // Long enough: more samples would not make the mean any better than the tremor allows.
            summariseRun(false);
            m_events.push_back({PoseEvent::Kind::Finalised, m_run.label, {}, 0.0, 0.0});
            m_run.capturedIndex.reset();
        } else if (nowS - m_run.lastSummaryS >= 0.25) {
            summariseRun(false);
            m_run.lastSummaryS = nowS;
        }
        return;
    }
    if (m_run.decided || runS < m_settings.holdS)
        return;
    m_run.decided = true;

    std::string label = m_run.label;
    if (label.empty() && !m_settings.freePoses) {
        PoseEvent e{PoseEvent::Kind::Refused, m_status.nearestAxis, PoseRefusal::NotNearAxis, 0.0, m_run.axisAngleDeg};
        m_events.push_back(e);
        return;
    }
    // The same orientation twice would weigh it double in the fit; the user retakes instead.
    for (const dsp::CalibrationPose& p : m_poses) {
        const bool sameLabel = !label.empty() && p.label == label;
        const bool sameFree = label.empty() && angleBetweenDeg(p.meanRawG, m_run.referenceG) < m_settings.sameOrientationDeg;
        if (sameLabel || sameFree) {
            m_events.push_back({PoseEvent::Kind::Refused, p.label, PoseRefusal::Duplicate, 0.0, 0.0});
            return;
        }
    }
    if (label.empty())
        label = "pose " + std::to_string(++m_freePoseCount);
    m_run.label = label;
    m_poses.push_back({});
    m_poseSamples.emplace_back();
    m_run.capturedIndex = m_poses.size() - 1;
    m_run.lastSummaryS = nowS;
    summariseRun(false);
    m_events.push_back({PoseEvent::Kind::Captured, label, {}, 0.0, 0.0});
    m_episode = {};
}

void PoseCapture::summariseRun(bool trimEnd)
{
    if (!m_run.capturedIndex || m_run.samples.empty())
        return;
    // The guard keeps the last of a turn and the first of the next out of the mean.
    const double fromS = m_run.samples.front().tS + m_settings.guardS;
    const double toS = m_run.samples.back().tS - (trimEnd ? m_settings.guardS : 0.0);
    auto first = std::lower_bound(m_run.samples.begin(), m_run.samples.end(), fromS,
                                  [](const dsp::Sample& s, double t) { return s.tS < t; });
    auto last = std::upper_bound(m_run.samples.begin(), m_run.samples.end(), toS,
                                 [](double t, const dsp::Sample& s) { return t < s.tS; });
    std::span<const dsp::Sample> used(m_run.samples);
    if (last - first >= 10)
        used = std::span<const dsp::Sample>(&*first, static_cast<std::size_t>(last - first));
    const std::size_t index = *m_run.capturedIndex;
    m_poses[index] = dsp::summarisePose(used, m_run.label, m_settings.gravityG);
    m_poseSamples[index].assign(used.begin(), used.end());
    if (m_settings.unquantisedMean)
        unquantiseMeans();
}

void PoseCapture::keepInStream(const dsp::Sample& sample)
{
    if (!sample.hasGyro) {
        m_stream.clear();   // the turns need the gyro all along
        return;
    }
    m_stream.push_back(sample);
    // Trimmed a tenth at a time, so that the copy is rare.
    if (sample.tS - m_stream.front().tS > m_settings.keptStreamS) {
        const double keepFromS = sample.tS - 0.9 * m_settings.keptStreamS;
        const auto first = std::lower_bound(m_stream.begin(), m_stream.end(), keepFromS,
                                            [](const dsp::Sample& s, double t) { return s.tS < t; });
        m_stream.erase(m_stream.begin(), first);
    }
}

std::optional<dsp::GyroBiasEstimate> PoseCapture::gyroBias() const
{
    // The poses' windows laid end to end, each a still pose of the recording they make.
    std::vector<dsp::Sample> samples;
    std::vector<dsp::StillPose> poses;
    for (const std::vector<dsp::Sample>& window : m_poseSamples) {
        dsp::StillPose pose;
        pose.range.begin = samples.size();
        samples.insert(samples.end(), window.begin(), window.end());
        pose.range.end = samples.size();
        poses.push_back(pose);
    }
    return dsp::gyroBiasFromStillPoses(samples, poses);
}

void PoseCapture::endRun(bool finalise)
{
    if (m_run.capturedIndex && finalise) {
        summariseRun(true);
        m_events.push_back({PoseEvent::Kind::Finalised, m_run.label, {}, 0.0, 0.0});
    }
    m_run = {};
}

void PoseCapture::watchEpisode(double nowS, double runS)
{
    // An episode is the time spent near one axis not yet captured. Most of it unsteady
    // for a whole hold time: the user is trying to hold that pose and cannot; say why.
    const std::string& nearest = m_status.nearestAxis;
    if (m_status.axisAngleDeg > m_settings.axisMaxDeg || hasPose(nearest) || m_run.capturedIndex) {
        m_episode = {};
        return;
    }
    if (m_episode.label != nearest) {
        m_episode = {};
        m_episode.label = nearest;
        m_episode.startS = nowS;
        return;
    }
    const double unsteadyS = nowS - m_episode.startS - runS;
    if (m_episode.reported || unsteadyS < m_settings.holdS)
        return;
    m_episode.reported = true;
    const double typicalStdMg =
        m_episode.unsteadyWindows > 0 ? m_episode.unsteadyStdSumMg / m_episode.unsteadyWindows : 0.0;
    const bool moving = !m_episode.drifted || typicalStdMg >= m_settings.stillStdMg;
    PoseEvent e;
    e.kind = PoseEvent::Kind::Refused;
    e.label = nearest;
    e.refusal = moving ? PoseRefusal::Moving : PoseRefusal::Drifting;
    e.valueMg = typicalStdMg;
    e.valueDeg = m_episode.worstDriftDeg;
    m_events.push_back(e);
}

} // namespace accelnav::ui
