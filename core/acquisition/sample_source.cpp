#include "acquisition/sample_source.h"

namespace accelnav::acquisition {

SampleSource::SampleSource(QObject* parent)
    : QObject(parent)
{
}

SampleSource::~SampleSource() = default;

} // namespace accelnav::acquisition
