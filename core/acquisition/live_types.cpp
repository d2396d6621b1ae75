#include "acquisition/live_types.h"

namespace accelnav::acquisition {

QString toString(LinkHealth::State state)
{
    switch (state) {
    case LinkHealth::State::Stopped: return QStringLiteral("stopped");
    case LinkHealth::State::Connecting: return QStringLiteral("connecting");
    case LinkHealth::State::Connected: return QStringLiteral("connected");
    case LinkHealth::State::Stale: return QStringLiteral("stale");
    case LinkHealth::State::Disconnected: return QStringLiteral("disconnected");
    case LinkHealth::State::Finished: return QStringLiteral("finished");
    }
    return QStringLiteral("unknown");
}

void registerLiveTypes()
{
    qRegisterMetaType<SourceConfig>();
    qRegisterMetaType<LinkHealth>();
    qRegisterMetaType<LiveBlock>();
    qRegisterMetaType<RecorderStatus>();
    qRegisterMetaType<dsp::StrokeResult>();
    qRegisterMetaType<LiveStroke>();
    qRegisterMetaType<dsp::Calibration>();
    qRegisterMetaType<dsp::PipelineSettings>();
}

} // namespace accelnav::acquisition
