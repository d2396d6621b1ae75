#include "acquisition/sample_source.h"

#include <chrono>

namespace accelnav::acquisition {

std::int64_t steadyNowNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

SampleSource::SampleSource(QObject* parent)
    : QObject(parent)
{
}

SampleSource::~SampleSource() = default;

} // namespace accelnav::acquisition
