#include "ui/calibration/raw_sample_feed.h"

namespace accelnav::ui {

RawSampleFeed::RawSampleFeed(QObject* parent)
    : QObject(parent)
{
}

RawSampleFeed::~RawSampleFeed() = default;

void RawSampleFeed::publish(const std::vector<dsp::Sample>& samples)
{
    if (!samples.empty())
        emit samplesArrived(samples);
}

} // namespace accelnav::ui
