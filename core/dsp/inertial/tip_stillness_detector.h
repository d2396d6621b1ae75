#pragma once

// The rest detector of a pointer without a button (docs/pipeline.md §14.4): the tip is still
// when it does not accelerate, however the body turns about it. Through the lever arm r
// (body frame, sensor to tip) the tip reads the specific force
//
//   f_tip = f + ω̇ × r + ω × (ω × r),
//
// which for a still tip is gravity, fixed in the navigation frame and so turning in the body
// frame with the gyro (ġ_b = −ω × g_b). The test compares the mean tip force over a short
// window, every reading turned into the newest one's frame, with that turning gravity; the
// gravity is the rests' own reading (it carries the accelerometer's residual bias) and follows
// them. SHOE (zero_velocity_detector.h), a foot's test, reads a turn about the still tip as
// motion and does not see a pointer's 0.1–0.6 m/s² strokes; this test does both.
//
// What no accelerometer can see is a tip gliding at constant speed: the pipeline keeps such
// a stretch in the stroke while its filter still has the tip moving (ImuPipeline, coasting).

#include "dsp/inertial/strapdown.h"

#include <deque>
#include <utility>

namespace accelnav::dsp::inertial {

class TipStillnessDetector final {
public:
    /// Defaults in docs/pipeline.md §14.4.
    struct Settings {
        double windowS = 0.06;                 ///< the tip force is averaged over this
        double thresholdMs2 = 0.07;            ///< still below this tip acceleration …
        double leverArmTolerance = 0.04;       ///< … plus this share of the lever arm's terms (a 2 mm error in 10 cm)
        double gravityTimeConstantS = 1.0;     ///< how fast the rests' gravity follows a long rest
        double regainS = 0.5;                  ///< a tip force held this long is a rest again …
        double regainSpreadMs2 = 0.05;         ///< … when it stays within this
    };

    TipStillnessDetector(const Vec3& tipOffsetBodyM, const Settings& settings);

    /// Feeds one reading, in time order, its rate free of the gyro's bias; true when the tip is
    /// still at it.
    [[nodiscard]] bool push(const ImuReading& reading);
    /// Forgets every reading (the next one starts a new window and a new gravity).
    void reset();

private:
    /// One step's tip force, in the window's frame, and the size of its lever-arm terms.
    struct Entry {
        double tS = 0.0;
        Vec3 tipForceMs2 = Vec3::Zero();
        double leverArmMs2 = 0.0;
    };
    void add(const Entry& entry);
    /// Whether a tip acceleration this large is still within the test's threshold.
    [[nodiscard]] bool within(double deviationMs2) const;
    void followDrift(const Vec3& meanForce, double dt);

    Settings m_settings;
    Vec3 m_tipOffsetM;
    // Every vector is kept in one frame that does not turn with the body: the body's at the
    // first reading, carried by the gyro. A still tip's gravity is then a constant there, and
    // no reading of the window is turned again at every step.
    Quat m_bodyToWindow = Quat::Identity();   ///< the newest reading's body frame in that frame
    std::deque<Entry> m_window;
    Vec3 m_windowSum = Vec3::Zero();   ///< of the window's tip forces
    ImuReading m_previous;
    Vec3 m_previousForceInWindow = Vec3::Zero();
    bool m_havePrevious = false;
    Vec3 m_gravity = Vec3::Zero();       ///< what a still tip reads
    bool m_haveGravity = false;
    Vec3 m_holdingForce = Vec3::Zero();  ///< the tip force the window has held for m_holdingForS
    double m_holdingForS = 0.0;
};

} // namespace accelnav::dsp::inertial
