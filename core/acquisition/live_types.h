#pragma once

// What the acquisition worker hands to the GUI side: blocks of recent samples at
// 20–50 Hz, link health, and finished strokes. Plain values, copied across threads.

#include "dsp/stroke_estimator.h"
#include "dsp/tilt.h"
#include "dsp/types.h"

#include <QMetaType>
#include <QString>

#include <optional>
#include <vector>

namespace accelnav::acquisition {

/// Where the samples come from.
struct SourceConfig {
    enum class Kind { Simulated, Serial, Replay };
    enum class Protocol { Zstar3, Line };

    Kind kind = Kind::Simulated;
    QString portName;              ///< device path, a symbolic link to a tty allowed
    Protocol protocol = Protocol::Zstar3;
    int baud = 0;                  ///< 0: the protocol's default (ZSTAR3 38400, line 115200)
    QString replayPath;
    bool replayRealTime = true;    ///< false: as fast as possible
    quint64 simulatorSeed = 1;
};

/// State of the link to the pointer, as the status bar shows it.
struct LinkHealth {
    enum class State { Stopped, Connecting, Connected, Stale, Disconnected, Finished };

    State state = State::Stopped;
    QString sourceName;            ///< port path, file name or "simulated pointer"
    double measuredRateHz = 0.0;   ///< over the last second
    quint64 samples = 0;
    quint64 badFrames = 0;
    quint64 droppedSamples = 0;
    double lastSampleAgeS = 0.0;   ///< since the last sample arrived (steady clock)
    int reconnects = 0;
    QString message;               ///< last error or note, human readable
};

/// Recent samples since the previous block, for the live plots.
struct LiveBlock {
    std::vector<double> tS;
    std::vector<dsp::Vec3> rawG;        ///< as received
    std::vector<dsp::Vec3> filteredG;   ///< calibrated and low-passed (streaming, delayed by the FIR)
    std::vector<dsp::Tilt> tilt;        ///< roll/pitch of the filtered samples
    std::vector<bool> button;
    bool inStroke = false;
    std::optional<dsp::StrokeResult> provisional;   ///< the stroke in progress, estimated so far
    LinkHealth health;
};

/// State of the session recording.
struct RecorderStatus {
    bool recording = false;
    QString path;
    quint64 samplesWritten = 0;
    QString error;                 ///< last write error; acquisition goes on regardless
};

[[nodiscard]] QString toString(LinkHealth::State state);

} // namespace accelnav::acquisition

Q_DECLARE_METATYPE(accelnav::acquisition::SourceConfig)
Q_DECLARE_METATYPE(accelnav::acquisition::LinkHealth)
Q_DECLARE_METATYPE(accelnav::acquisition::LiveBlock)
Q_DECLARE_METATYPE(accelnav::acquisition::RecorderStatus)
Q_DECLARE_METATYPE(accelnav::dsp::StrokeResult)
