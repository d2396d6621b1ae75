#pragma once

// The live acquisition as a raw sample feed: the raw readings of each LiveBlock.

#include "ui/calibration/raw_sample_feed.h"

namespace accelnav::acquisition {
class AcquisitionController;
struct LiveBlock;
} // namespace accelnav::acquisition

namespace accelnav::ui {

/// Publishes the raw samples of the pipeline's sensor from the acquisition controller.
class ControllerSampleFeed final : public RawSampleFeed {
    Q_OBJECT
public:
    explicit ControllerSampleFeed(acquisition::AcquisitionController& controller, QObject* parent = nullptr);

    /// Converts one block (also called by the main window for blocks it relays).
    void takeBlock(const acquisition::LiveBlock& block);
};

} // namespace accelnav::ui
