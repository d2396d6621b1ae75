#pragma once

// What the acquisition worker hands to the GUI side: blocks of recent samples at
// 20–50 Hz, link health, and finished strokes. Plain values, copied across threads.

#include "acquisition/steady_time.h"
#include "dsp/calibration.h"
#include "dsp/enum_names.h"
#include "dsp/pipeline_settings.h"
#include "dsp/position_tracker.h"
#include "dsp/stroke_estimator.h"
#include "dsp/tilt.h"
#include "dsp/types.h"

#include <QMetaType>
#include <QString>

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace accelnav::acquisition {

/// Where the samples come from, and how the link to them is watched.
struct SourceConfig {
    enum class Kind { Simulated, Serial, Replay };
    enum class Protocol { Zstar3, Line };

    Kind kind = Kind::Simulated;

    // Serial (docs/protocols.md §8)
    QString portName;              ///< device path, a symbolic link to a tty allowed (never resolved)
    Protocol protocol = Protocol::Zstar3;
    int baud = 0;                  ///< 0: the protocol's default (ZSTAR3 38400, unverified; line 115200)
    double sampleRateHz = 120.0;   ///< data rate the pointer is set to (ZSTAR3: spacing of the samples in a frame), Hz
    quint16 sensorMask = 0x0001;   ///< ZSTAR3 boards to stream and record, bit i = board i
    bool zstar3SixteenBit = true;  ///< ZSTAR3 session mode: 16-bit ('r') or 8-bit ('R') samples
    int reconnectIntervalMs = 1000;///< retry period of the same path after a disconnect, ms

    // Replay of a session file
    QString replayPath;
    bool replayRealTime = true;    ///< false: as fast as possible

    // Simulated pointer (the default source)
    quint64 simulatorSeed = 1;
    int simulatorStrokes = 0;      ///< 0: strokes forever; N: the source finishes after N strokes
    bool simulatorRealTime = true; ///< false: as fast as possible (tests, demos)
    double simulatorPoseHoldS = 0.0; ///< > 0: holds calibration poses this long each instead of making strokes, s
    bool simulatorSixAxis = false; ///< a 6-axis pointer (accelerometer + gyroscope, tip offset; docs/simulator.md §5)
    bool simulatorPivoting = false;///< pivots about its still tip (the wizard's pivot step) instead of making strokes

    // Worker
    int pipelineSensor = 0;        ///< board whose samples run through the stroke pipeline and the plots (0–15)
    double staleAfterS = 1.0;      ///< watchdog: this long without a sample while connected → Stale, s (≤ 0: off)
};

/// The protocols' names (`accelnav-cli --protocol`, the console's settings).
inline constexpr dsp::EnumNames<SourceConfig::Protocol, 2> kProtocolNames = {{
    {SourceConfig::Protocol::Zstar3, "zstar3"},
    {SourceConfig::Protocol::Line, "line"},
}};
constexpr const auto& enumNames(SourceConfig::Protocol) { return kProtocolNames; }

/// State of the link to the pointer, as the status bar shows it.
struct LinkHealth {
    enum class State { Stopped, Connecting, Connected, Stale, Disconnected, Finished };

    State state = State::Stopped;
    QString sourceName;            ///< port path, file name or "simulated pointer"
    double measuredRateHz = 0.0;   ///< samples of the pipeline's sensor per second, over the last second
    quint64 samples = 0;           ///< samples received, all sensors
    quint64 badFrames = 0;         ///< ZSTAR3 bad frames or malformed protocol lines
    quint64 droppedSamples = 0;    ///< samples missing in the time line (receive counter or time stamps)
    double lastSampleAgeS = 0.0;   ///< steady-clock time since the last sample arrived (since connecting before any)
    int reconnects = 0;            ///< times the link came back after a disconnect
    quint64 pressesTooShort = 0;   ///< button presses too short to measure a stroke from (finding press-too-short)
    QString message;               ///< last error or note, human readable
    bool sourceFailed = false;     ///< the source ended on an error (a replay file that stopped parsing); message says why
};

/// A finished stroke as the worker reports it: the estimator's result and, from a 6-axis
/// pointer's filter (preset imu, docs/pipeline.md §14), its place in the reference's frame.
/// It is a StrokeResult, so a slot that takes one takes this; LiveNavigation reads the rest.
struct LiveStroke : dsp::StrokeResult {
    LiveStroke() = default;
    // Not explicit: an accelerometer-only result is a LiveStroke with nothing more to say.
    LiveStroke(dsp::StrokeResult result, std::optional<dsp::ChainedStroke> placed = std::nullopt)
        : dsp::StrokeResult(std::move(result))
        , chained(std::move(placed))
    {
    }

    std::optional<dsp::ChainedStroke> chained;   ///< preset imu: the tip's place from the filter; none: chain it (PositionTracker)
};

/// The 6-axis filter's tip now (preset imu, docs/architecture.md §3): the live pose between and during strokes.
struct FilterPose {
    double streamTimeS = 0.0;                           ///< the newest sample the filter took (it lags the stream by its labelling look-ahead)
    dsp::Vec3 tipPositionM = dsp::Vec3::Zero();         ///< reference frame
    dsp::Vec3 tipPositionSigmaM = dsp::Vec3::Zero();    ///< 1σ per axis, from the filter's covariance
    double distanceSigmaM = 0.0;                        ///< 1σ of |tipPositionM|
    Eigen::Quaterniond qBodyToNav = Eigen::Quaterniond::Identity();   ///< heading included
    bool inStroke = false;                              ///< the filter is inside a stroke's motion
    dsp::Vec3 gyroBiasDps = dsp::Vec3::Zero();          ///< the gyro's bias as the filter has it now (calibration included), deg/s
    dsp::Vec3 gyroBiasSigmaDps = dsp::Vec3::Zero();     ///< its 1σ per axis, from the filter's covariance
};

/// Recent samples of the pipeline's sensor since the previous block, for the live plots.
struct LiveBlock {
    std::vector<double> tS;
    std::vector<dsp::Vec3> rawG;        ///< as received
    std::vector<dsp::Vec3> rateDps;     ///< a 6-axis pointer: the gyro as received, deg/s, one per tS (empty: no gyro)
    std::vector<dsp::Vec3> filteredG;   ///< calibrated and low-passed (streaming, delayed by the FIR's group delay)
    std::vector<dsp::Tilt> tilt;        ///< roll/pitch of the filtered samples (seed eqs. 5.15–5.16)
    std::vector<bool> button;
    double filterDelayS = 0.0;          ///< group delay of filteredG and tilt behind tS
    bool inStroke = false;
    bool awaitingRestAfter = false;     ///< released, its result waits for the rest after it
    std::optional<dsp::StrokeResult> provisional;   ///< the stroke in progress or awaiting its rest, estimated so far (trajectory included)
    std::optional<SteadyTime> newestCapture;   ///< capture time of the newest sample in tS (none: no samples)
    std::optional<FilterPose> filterPose;      ///< preset imu, once levelled: where the filter has the tip (none: accelerometer only)
    LinkHealth health;
};

/// State of the session recording.
struct RecorderStatus {
    bool recording = false;
    QString path;                  ///< the session CSV
    QString rawPath;               ///< the raw byte stream beside it, empty when not recorded
    quint64 samplesWritten = 0;
    quint64 gapsMarked = 0;        ///< "# gap:" lines written (reconnects)
    quint64 samplesRefused = 0;    ///< samples not written (time going back, non-finite, gyro present or not unlike the first)
    QString firstRefusal;          ///< why the first of them was refused, naming the file; empty when none
    QString error;                 ///< first write error, naming the file; acquisition goes on regardless
};

[[nodiscard]] QString toString(LinkHealth::State state);

/// Registers the types above for queued connections (idempotent; the controller calls it).
void registerLiveTypes();

} // namespace accelnav::acquisition

Q_DECLARE_METATYPE(accelnav::acquisition::SourceConfig)
Q_DECLARE_METATYPE(accelnav::acquisition::LinkHealth)
Q_DECLARE_METATYPE(accelnav::acquisition::LiveBlock)
Q_DECLARE_METATYPE(accelnav::acquisition::RecorderStatus)
Q_DECLARE_METATYPE(accelnav::dsp::StrokeResult)
Q_DECLARE_METATYPE(accelnav::acquisition::LiveStroke)
Q_DECLARE_METATYPE(accelnav::dsp::Calibration)
Q_DECLARE_METATYPE(accelnav::dsp::PipelineSettings)
