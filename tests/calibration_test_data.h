#pragma once

// Test data for the calibration tests: a synthetic hand-held calibration recording
// with known device errors and known still windows, and a reader for the real imucal
// recording in data/imucal (a foreign format the session reader does not read).

#include "dsp/types.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace accelnav::test {

using dsp::IndexRange;
using dsp::Mat3;
using dsp::Sample;
using dsp::Vec3;

inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// raw = sensor · f + bias, f the true specific force in g.
struct SyntheticDevice {
    Mat3 sensor = Mat3::Identity();
    Vec3 biasG = Vec3::Zero();
};

/// One pose of the recording: the body direction that points up (x+ = (1, 0, 0)).
struct SyntheticPose {
    Vec3 upBody = Vec3::UnitZ();
    double holdS = -1.0;        ///< < 0: the recording's default
    double movingDeg = 0.0;     ///< the pose rotates through this angle while "held"
};

struct SyntheticSettings {
    std::uint64_t seed = 1;
    double rateHz = 120.0;
    double holdS = 3.0;
    double transitionS = 1.5;
    double noiseMg = 4.0;            ///< white noise per axis, 1σ
    double countsPerG = 64.0;        ///< quantisation (ZSTAR3 8-bit); 0 disables
    double rangeG = 2.0;             ///< clipping
    double gravityG = 1.0;
    double tremorDeg = 1.5;          ///< each pose is held up to this far from its ideal direction
    double tremorAccelMg = 2.0;      ///< physiological tremor, 8–12 Hz, amplitude
    double wobbleDeg = 0.3;          ///< slow sway of the held direction, 0.2–0.8 Hz, amplitude
    double transitionAccelG = 0.3;   ///< hand acceleration while moving between poses
    double unitsPerG = 1.0;          ///< output unit: 1 = g, e.g. 2048 = counts
};

struct SyntheticRecording {
    std::vector<Sample> samples;
    std::vector<IndexRange> holds;   ///< the true still windows, one per pose
    std::vector<Vec3> upBody;        ///< the direction actually held in each pose (mean for moving ones)
};

/// A random device within the acceptance bounds: bias ±biasMaxG, scale 1 ± scaleMax, cross-axis ±crossMax.
inline SyntheticDevice randomSyntheticDevice(std::mt19937_64& rng, double biasMaxG = 0.05, double scaleMax = 0.05,
                                             double crossMax = 0.03)
{
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    SyntheticDevice d;
    for (int i = 0; i < 3; ++i) {
        d.biasG[i] = biasMaxG * unit(rng);
        for (int j = 0; j < 3; ++j)
            d.sensor(i, j) = i == j ? 1.0 + scaleMax * unit(rng) : crossMax * unit(rng);
    }
    return d;
}

inline Vec3 anyPerpendicular(const Vec3& v)
{
    const Vec3 other = std::abs(v.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    return v.cross(other).normalized();
}

/// Rotation of `from` towards `to` by the fraction s of the angle between them.
inline Vec3 rotateTowards(const Vec3& from, const Vec3& to, double s)
{
    Vec3 axis = from.cross(to);
    const double angle = std::atan2(axis.norm(), from.dot(to));
    axis = axis.norm() > 1e-9 ? Vec3(axis.normalized()) : anyPerpendicular(from);
    return Eigen::AngleAxisd(s * angle, axis) * from;
}

inline double minimumJerk(double tau)
{
    const double t = std::clamp(tau, 0.0, 1.0);
    return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

/// The six axis poses x+ x- y+ y- z+ z-.
inline std::vector<SyntheticPose> sixAxisPoses()
{
    std::vector<SyntheticPose> poses;
    for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {1.0, -1.0}) {
            SyntheticPose p;
            p.upBody = sign * Vec3::Unit(axis);
            poses.push_back(p);
        }
    }
    return poses;
}

/// The six axis poses and six face-diagonal ones, spread over the sphere.
inline std::vector<SyntheticPose> twelvePoses()
{
    std::vector<SyntheticPose> poses = sixAxisPoses();
    for (const Vec3& d : {Vec3(1, 1, 0), Vec3(-1, 0, 1), Vec3(0, -1, 1), Vec3(1, 0, -1), Vec3(0, 1, -1), Vec3(-1, -1, 0)}) {
        SyntheticPose p;
        p.upBody = d.normalized();
        poses.push_back(p);
    }
    return poses;
}

/// A hand-held calibration recording: each pose held (with a small fixed error of
/// orientation and physiological tremor), minimum-jerk rotations with hand
/// acceleration between poses, sensor errors, white noise, quantisation and clipping.
inline SyntheticRecording synthesiseRecording(const SyntheticDevice& device, const std::vector<SyntheticPose>& poses,
                                              const SyntheticSettings& s)
{
    std::mt19937_64 rng(s.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const auto randomUnit = [&] { return Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized(); };

    SyntheticRecording out;
    std::vector<Vec3> trueForceG;
    Vec3 previousUp = Vec3::Zero();
    for (const SyntheticPose& pose : poses) {
        // The direction actually held: the ideal one tilted by up to tremorDeg.
        const Vec3 ideal = pose.upBody.normalized();
        const Vec3 tiltAxis = Eigen::AngleAxisd(2.0 * std::numbers::pi * uniform(rng), ideal) * anyPerpendicular(ideal);
        const Vec3 held = Eigen::AngleAxisd(s.tremorDeg * uniform(rng) * kDegToRad, tiltAxis) * ideal;
        const Vec3 moveAxis = anyPerpendicular(held);
        const Vec3 holdStart = Eigen::AngleAxisd(-0.5 * pose.movingDeg * kDegToRad, moveAxis) * held;

        if (previousUp.squaredNorm() > 0.0) {
            const auto n = static_cast<std::size_t>(std::round(s.transitionS * s.rateHz));
            const Vec3 pushDirection = randomUnit();
            for (std::size_t i = 0; i < n; ++i) {
                const double tau = static_cast<double>(i) / static_cast<double>(n);
                const Vec3 up = rotateTowards(previousUp, holdStart, minimumJerk(tau));
                const Vec3 hand = s.transitionAccelG * std::sin(2.0 * std::numbers::pi * tau) * pushDirection;
                trueForceG.push_back(s.gravityG * up + hand);
            }
        }
        const double holdS = pose.holdS >= 0.0 ? pose.holdS : s.holdS;
        const auto n = static_cast<std::size_t>(std::round(holdS * s.rateHz));
        const double tremorHz = 8.0 + 4.0 * uniform(rng);
        const double tremorPhase = 2.0 * std::numbers::pi * uniform(rng);
        const Vec3 tremorDirection = randomUnit();
        const double wobbleHz = 0.2 + 0.6 * uniform(rng);
        const double wobblePhase = 2.0 * std::numbers::pi * uniform(rng);
        const Vec3 wobbleAxis = Eigen::AngleAxisd(2.0 * std::numbers::pi * uniform(rng), held) * anyPerpendicular(held);
        const std::size_t begin = trueForceG.size();
        Vec3 up = holdStart;
        for (std::size_t i = 0; i < n; ++i) {
            const double tau = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
            const double tS = static_cast<double>(i) / s.rateHz;
            const double swayRad = s.wobbleDeg * kDegToRad * std::sin(2.0 * std::numbers::pi * wobbleHz * tS + wobblePhase);
            up = Eigen::AngleAxisd(swayRad, wobbleAxis)
                * (Eigen::AngleAxisd(pose.movingDeg * tau * kDegToRad, moveAxis) * holdStart);
            const Vec3 tremor = 0.001 * s.tremorAccelMg * std::sin(2.0 * std::numbers::pi * tremorHz * tS + tremorPhase)
                * tremorDirection;
            trueForceG.push_back(s.gravityG * up + tremor);
        }
        out.holds.push_back({begin, trueForceG.size()});
        out.upBody.push_back(held);
        previousUp = up;
    }

    out.samples.reserve(trueForceG.size());
    for (std::size_t i = 0; i < trueForceG.size(); ++i) {
        Vec3 raw = device.sensor * trueForceG[i] + device.biasG;
        for (int axis = 0; axis < 3; ++axis) {
            double v = raw[axis] + 0.001 * s.noiseMg * gauss(rng);
            if (s.countsPerG > 0.0)
                v = std::round(v * s.countsPerG) / s.countsPerG;
            if (s.rangeG > 0.0)
                v = std::clamp(v, -s.rangeG, s.rangeG);
            raw[axis] = v * s.unitsPerG;
        }
        Sample sample;
        sample.tS = static_cast<double>(i) / s.rateHz;
        sample.accelG = raw;
        out.samples.push_back(sample);
    }
    return out;
}

/// Mean raw reading over a window of samples.
inline Vec3 meanOver(const std::vector<Sample>& samples, IndexRange range)
{
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = range.begin; i < range.end; ++i)
        sum += samples[i].accelG;
    return sum / static_cast<double>(range.size());
}

/// The imucal annotated session (data/imucal/annotated_session.csv): raw accelerometer
/// counts and, kept apart, the pose label of each sample (for checking only).
struct ImucalSession {
    std::vector<Sample> samples;      ///< chronological (by the `samples` column), t = index / 204.8 Hz
    std::vector<std::string> labels;  ///< `part` column, same order; never given to the code under test
    std::string error;                ///< empty when read
};

inline constexpr double kImucalRateHz = 204.8;

/// Reads header `part,samples,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z`. The file is grouped
/// by label, not by time, so rows are put back in the order of their sample index.
inline ImucalSession readImucalSession(const std::string& path)
{
    ImucalSession session;
    std::ifstream in(path);
    if (!in) {
        session.error = path + ": cannot open";
        return session;
    }
    std::string line;
    std::getline(in, line);
    if (line.rfind("part,samples,acc_x,acc_y,acc_z", 0) != 0) {
        session.error = path + ":1: unexpected header";
        return session;
    }
    struct Row {
        long index;
        std::string label;
        Vec3 acc;
    };
    std::vector<Row> rows;
    int lineNumber = 1;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty())
            continue;
        std::stringstream fields(line);
        std::string part, index, ax, ay, az;
        if (!std::getline(fields, part, ',') || !std::getline(fields, index, ',') || !std::getline(fields, ax, ',')
            || !std::getline(fields, ay, ',') || !std::getline(fields, az, ',')) {
            session.error = path + ":" + std::to_string(lineNumber) + ": fewer than 5 fields";
            return session;
        }
        try {
            rows.push_back({std::stol(index), part, Vec3(std::stod(ax), std::stod(ay), std::stod(az))});
        } catch (const std::exception&) {
            session.error = path + ":" + std::to_string(lineNumber) + ": not a number";
            return session;
        }
    }
    std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.index < b.index; });
    for (const Row& row : rows) {
        Sample s;
        s.tS = static_cast<double>(row.index) / kImucalRateHz;
        s.accelG = row.acc;
        session.samples.push_back(s);
        session.labels.push_back(row.label);
    }
    return session;
}

} // namespace accelnav::test
