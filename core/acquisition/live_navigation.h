#pragma once

// The live tip position (docs/pipeline.md §11): the acquisition's blocks and finished strokes turned into
// the pose a navigation display or an OpenIGTLink client wants, through one PositionTracker.
// Lives on the thread of the AcquisitionController that feeds it (the GUI or the CLI loop).
//
// The pose: the chained position of the strokes since the reference, plus the provisional
// displacement of a stroke in progress (or released and awaiting its rest); the orientation
// is roll and pitch with yaw 0 (heading is not observable), from the stroke's start tilt while
// it moves (the accelerometer then reads motion as well as gravity) and from the filtered
// gravity while still.
//
// A 6-axis pointer (preset imu, docs/architecture.md §3): the filter places the tip, so the pose
// is the filter's — its tip position and full orientation (heading included) from each block's
// FilterPose, and at a stroke's end the place the pipeline gave it (LiveStroke::chained); the
// tracker is not used. "Set reference" re-origins the filter at the rest (the worker's
// markReference); until the filter has reached that time the tip is shown at the new origin.

#include "acquisition/live_types.h"
#include "dsp/position_tracker.h"
#include "dsp/stroke_estimator.h"
#include "dsp/tilt.h"
#include "dsp/types.h"

#include <QObject>

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>

namespace accelnav::acquisition {

/// Where the tip is now, as a tracker reports it.
struct TipPose {
    dsp::Vec3 positionM = dsp::Vec3::Zero();       ///< reference frame (the pointer's heading at the reference)
    dsp::Vec3 positionSigmaM = dsp::Vec3::Zero();  ///< 1σ per axis of the chained part
    double distanceFromReferenceM = 0.0;
    double distanceSigmaM = 0.0;
    dsp::Tilt tilt;                                ///< roll/pitch of the pointer
    std::optional<Eigen::Quaterniond> orientation; ///< 6-axis: body to reference frame, heading included (none: roll/pitch only, yaw 0)
    std::optional<SteadyTime> capturedAt;          ///< capture time of the newest sample it uses (none before any)
    double streamTimeS = 0.0;                      ///< stream time of that sample
    bool provisional = false;                      ///< includes a stroke not yet compensated
    int strokesSinceReference = 0;
};

/// Feeds a PositionTracker from live acquisition and says where the tip is.
class LiveNavigation final : public QObject {
    Q_OBJECT
public:
    explicit LiveNavigation(QObject* parent = nullptr);

    [[nodiscard]] const dsp::PositionTracker& tracker() const { return m_tracker; }
    [[nodiscard]] const TipPose& pose() const { return m_pose; }
    /// Stream time of the newest sample seen (the time a reference set now would get).
    [[nodiscard]] double latestStreamTimeS() const { return m_latestS; }
    [[nodiscard]] bool hasSamples() const { return m_hasSamples; }

public slots:
    /// A block from the acquisition: updates the tilt and the provisional position.
    void addBlock(const accelnav::acquisition::LiveBlock& block);
    /// A finished stroke: chains it (or takes the filter's place for it); the pose becomes its compensated end.
    void addStroke(const accelnav::acquisition::LiveStroke& stroke);
    /// The tip, at rest now, becomes the origin (stream time of the newest sample).
    void setReferenceNow();
    /// As setReferenceNow() at a given stream time.
    void setReference(double tS);
    /// A new acquisition: forgets the chain; the reference is its first sample.
    void reset();

signals:
    /// The pose changed (a block or a stroke); at the block rate, not per sample.
    void poseChanged(const accelnav::acquisition::TipPose& pose);
    /// A stroke was chained; pose is its compensated end.
    void strokeChained(const accelnav::dsp::StrokeResult& stroke, const accelnav::dsp::ChainedStroke& chained,
                       const accelnav::acquisition::TipPose& pose);
    /// A reference was set at stream time tS (to be recorded as "# reference: tS").
    void referenceSet(double tS);

private:
    void refreshChainedPart();
    void takeFilterPose(const FilterPose& filter);
    void takeFilterPlace(const dsp::ChainedStroke& chained, const std::optional<Eigen::Quaterniond>& orientation);
    [[nodiscard]] bool referencePending(double filterTimeS) const;

    dsp::PositionTracker m_tracker;
    TipPose m_pose;
    bool m_filterDriven = false;                ///< the pose comes from a 6-axis filter
    std::optional<double> m_pendingReferenceS;  ///< a reference the filter has not reached yet
    double m_latestS = 0.0;
    bool m_hasSamples = false;
};

} // namespace accelnav::acquisition

Q_DECLARE_METATYPE(accelnav::acquisition::TipPose)
Q_DECLARE_METATYPE(accelnav::dsp::ChainedStroke)
