#pragma once

// A foot-mounted IMU's accelerometer rotation from the gyro about the foot's lateral axis,
// fitted on a walk that ends where it began (docs/pipeline.md §14.7).
//
// Zero-velocity updates cannot see that rotation: with m the rotation, the navigation-frame
// force error (C m) × a integrates over a stride to (C m) × Δv = 0 at the next stance and
// leaves (C m) × Δp, a climb of |m| times each stride's length. A closed walk's end height
// measures it: preset imu runs the walk with the accelerometer turned by ±trialAngleDeg about
// the gyro's principal axis (the axis the foot pitches about), the end height is a line in
// the angle, and its zero is the fit; a last run at the fit checks that it closes the walk.

#include "dsp/calibration.h"
#include "dsp/finding.h"
#include "dsp/types.h"

#include <span>
#include <vector>

namespace accelnav::dsp {

struct ClosedWalkSettings {
    double trialAngleDeg = 0.5;       ///< the turns about the lateral axis the end height is measured at
    int minStrides = 8;               ///< fewer strides are refused …
    double minWalkedM = 10.0;         ///< … and a shorter walk, m
    double maxRotationDeg = 3.0;      ///< a larger fit is not a sensor's misalignment
    double closingShare = 0.25;       ///< the fit must bring the end height under this share of the first …
    double closedMm = 10.0;           ///< … or under this, mm
};

struct ClosedWalkResult {
    bool accepted = false;
    std::vector<Finding> reasons;     ///< why it was refused (empty when accepted)

    Vec3 lateralAxisBody = Vec3::UnitY();   ///< the gyro's principal axis, body frame (unit)
    double rotationDeg = 0.0;               ///< the fitted turn about it
    Vec3 accelRotationDeg = Vec3::Zero();   ///< the calibration's accel_rotation_deg with it
    int strides = 0;
    double walkedM = 0.0;                   ///< the strides' distances summed
    Vec3 endBeforeM = Vec3::Zero();         ///< where the walk ends from its start, with the calibration given
    Vec3 endAfterM = Vec3::Zero();          ///< … and with the fitted rotation
};

/// Fits the rotation on a foot's walk (6-axis, no button) that ends where it began.
[[nodiscard]] ClosedWalkResult fitClosedWalk(std::span<const Sample> samples, const Calibration& calibration,
                                             bool hasButton, const ClosedWalkSettings& settings = {});

/// `calibration` with the fitted rotation.
[[nodiscard]] Calibration withClosedWalkResult(Calibration calibration, const ClosedWalkResult& fit);

} // namespace accelnav::dsp
