#include "ui/live/controller_sample_feed.h"

#include "acquisition/acquisition_controller.h"
#include "acquisition/live_types.h"

#include <algorithm>

namespace accelnav::ui {

ControllerSampleFeed::ControllerSampleFeed(acquisition::AcquisitionController& controller, QObject* parent)
    : RawSampleFeed(parent)
{
    connect(&controller, &acquisition::AcquisitionController::blockReady, this, &ControllerSampleFeed::takeBlock);
}

void ControllerSampleFeed::takeBlock(const acquisition::LiveBlock& block)
{
    const std::size_t n = std::min(block.tS.size(), block.rawG.size());
    // A 6-axis pointer's rates come along: the wizard's gyro bias and pivot step need them.
    const bool gyro = block.rateDps.size() == block.tS.size();
    std::vector<dsp::Sample> samples(n);
    for (std::size_t k = 0; k < n; ++k) {
        samples[k].tS = block.tS[k];
        samples[k].accelG = block.rawG[k];
        samples[k].button = k < block.button.size() && block.button[k];
        if (gyro) {
            samples[k].gyroDps = block.rateDps[k];
            samples[k].hasGyro = true;
        }
    }
    if (!block.health.sourceName.isEmpty())
        setDescription(block.health.sourceName);
    publish(samples);
}

} // namespace accelnav::ui
