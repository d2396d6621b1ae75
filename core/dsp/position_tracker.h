#pragma once

// Chained position (docs/pipeline.md §11): each stroke's displacement placed end to end from a
// reference point, with the accumulated 1σ uncertainty.
//
// Assumptions, stated because an accelerometer cannot check them:
// - Heading is not observable (no gyroscope, no magnetometer): every stroke is measured
//   in its own navigation frame with yaw 0, and the chain takes all those frames as one.
//   The frame of the chain is therefore the pointer's own heading at the reference; a
//   pointer turned about the vertical between strokes bends the chained path by that turn.
// - Between strokes the tip is still: nothing moves it but the strokes, so the position
//   only changes at a stroke's end.
// - Stroke errors are independent and isotropic: a stroke adds uncertaintyCm² to the
//   variance of every axis (its distance σ is the σ along its displacement; the error model
//   does not split it by direction, so the other axes get the same).

#include "dsp/stroke_estimator.h"
#include "dsp/tilt.h"
#include "dsp/types.h"

#include <limits>
#include <vector>

namespace accelnav::dsp {

/// One stroke placed in the chain.
struct ChainedStroke {
    int index = 0;                        ///< the stroke's own index
    int number = 0;                       ///< 1 for the first stroke after the reference
    Vec3 startPositionM = Vec3::Zero();   ///< tip before the stroke, reference frame
    Vec3 positionM = Vec3::Zero();        ///< tip after the stroke, reference frame
    Vec3 positionSigmaM = Vec3::Zero();   ///< 1σ per axis of positionM
    double distanceFromReferenceM = 0.0;  ///< |positionM|
    double distanceSigmaM = 0.0;          ///< 1σ of that distance
    Tilt tiltStart;                       ///< the tilt the stroke started from
    bool chainedBeforeReference = false;  ///< started before the latest reference: placed on the chain that reference ended
};

/// Places stroke displacements end to end from the latest reference.
class PositionTracker {
public:
    /// Where the tip is, with its uncertainty; also what a chain was when a reference ended it.
    struct Chain {
        Vec3 positionM = Vec3::Zero();
        Mat3 covarianceM2 = Mat3::Zero();   ///< of positionM, reference frame
        int strokes = 0;                    ///< strokes chained since the reference
        double referenceS = -std::numeric_limits<double>::infinity();
    };

    /// A tracker whose reference is before any data (the chain starts at the first stroke).
    PositionTracker() = default;

    /// Forgets every reference and stroke.
    void reset();
    /// The tip, at rest at stream time tS, becomes the origin. A stroke that started before
    /// tS and is reported later is placed on the chain this ends (the tip came to rest at its
    /// end before the reference was taken), so the new chain stays at the origin.
    void setReference(double tS);
    /// Chains a finished stroke and returns where it left the tip.
    ChainedStroke add(const StrokeResult& stroke);
    /// Where the tip would be if a stroke in progress ended with this provisional estimate.
    [[nodiscard]] Vec3 provisionalPositionM(const StrokeResult& provisional) const;

    [[nodiscard]] const Chain& chain() const { return m_chain; }
    [[nodiscard]] const Vec3& positionM() const { return m_chain.positionM; }
    [[nodiscard]] Vec3 positionSigmaM() const { return sigmaPerAxis(m_chain.covarianceM2); }
    [[nodiscard]] double distanceFromReferenceM() const { return m_chain.positionM.norm(); }
    [[nodiscard]] double distanceSigmaM() const { return distanceSigma(m_chain); }
    [[nodiscard]] double referenceS() const { return m_chain.referenceS; }
    [[nodiscard]] int strokesSinceReference() const { return m_chain.strokes; }

    /// √diag(C).
    [[nodiscard]] static Vec3 sigmaPerAxis(const Mat3& covarianceM2);
    /// 1σ of |p| to first order: √(p̂ᵀ C p̂); at the origin, where the direction is
    /// undefined, the largest axis σ.
    [[nodiscard]] static double distanceSigma(const Chain& chain);

private:
    [[nodiscard]] static ChainedStroke append(Chain& chain, const StrokeResult& stroke);

    Chain m_chain;
    Chain m_ended;            ///< the chain the latest reference ended, for strokes reported late
    bool m_hasEnded = false;
};

/// A recorded session's strokes (in order) chained as the live console chained them: each
/// reference time (any order) applies before the first stroke starting at or after it.
/// With no references the chain starts before the first stroke.
[[nodiscard]] std::vector<ChainedStroke> chainStrokes(const std::vector<StrokeResult>& strokes,
                                                      std::vector<double> referenceTimesS);

} // namespace accelnav::dsp
