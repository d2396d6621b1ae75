#pragma once

// Shared value types of the estimator pipeline. Plain C++ and Eigen: nothing in
// core/dsp may include a Qt header, so the pipeline can run anywhere.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace accelnav::dsp {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Standard gravity in m/s² (docs/pipeline.md §1); a calibration may carry a measured local value.
inline constexpr double kStandardGravityMs2 = 9.80665;

/// One reading as a sensor or a session file delivers it: the accelerometer always, the
/// gyroscope where the pointer has one (docs/formats.md §2).
struct Sample {
    double tS = 0.0;                ///< capture time in seconds
    Vec3 accelG = Vec3::Zero();     ///< specific force in g (raw or calibrated, as the context says)
    Vec3 gyroDps = Vec3::Zero();    ///< angular rate about the accelerometer's body axes, deg/s, right-hand rule
    bool hasGyro = false;           ///< gyroDps holds a reading (a 6-axis pointer)
    bool button = false;            ///< stroke switch held
    std::uint8_t sensor = 0;        ///< board index 0–15
};

/// Half-open range of sample indices [begin, end).
struct IndexRange {
    std::size_t begin = 0;
    std::size_t end = 0;
    [[nodiscard]] std::size_t size() const { return end > begin ? end - begin : 0; }
    [[nodiscard]] bool empty() const { return end <= begin; }
};

/// A level measured over the rest before and over the rest after a motion: each stands
/// in for the other when its rest range is empty.
template <typename Level>
void shareMissingRest(Level& before, Level& after, IndexRange restBefore, IndexRange restAfter)
{
    if (restBefore.empty())
        before = after;
    if (restAfter.empty())
        after = before;
}

/// Time of a motion's first and last sample, s (the first's, or 0, where tS has none).
struct MotionTimes {
    double startS = 0.0;
    double endS = 0.0;
    [[nodiscard]] double spanS() const { return endS - startS; }
};

[[nodiscard]] inline MotionTimes motionTimes(const std::vector<double>& tS, IndexRange motion)
{
    MotionTimes out;
    out.startS = motion.begin < tS.size() ? tS[motion.begin] : 0.0;
    out.endS = motion.end > 0 && motion.end <= tS.size() ? tS[motion.end - 1] : out.startS;
    return out;
}

/// Mean of v over range (zero for an empty range).
[[nodiscard]] inline Vec3 meanOver(const std::vector<Vec3>& v, IndexRange range)
{
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = range.begin; k < range.end; ++k)
        sum += v[k];
    return range.empty() ? sum : Vec3(sum / static_cast<double>(range.size()));
}

} // namespace accelnav::dsp
