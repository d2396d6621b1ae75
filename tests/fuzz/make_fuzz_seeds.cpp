// Writes the generated seeds of the fuzz corpus: ZSTAR3 burst streams made with the
// project's own encoder (both widths, 1–4 samples, several boards, the button, a counter
// wrap, a dropped frame, garbage and line ends between frames) and line-protocol streams.
// The committed corpus holds its output; run it again only when the formats change:
//   accelnav_fuzz_seeds tests/fuzz/corpus

#include "io/zstar3_protocol.h"

#include <QByteArray>
#include <QDir>
#include <QFile>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using accelnav::dsp::Vec3;
using accelnav::io::Zstar3Format;
using accelnav::io::Zstar3SampleWidth;

bool writeSeed(const QString& directory, const QString& name, const QByteArray& bytes)
{
    if (!QDir().mkpath(directory))
        return false;
    QFile file(directory + QLatin1Char('/') + name);
    return file.open(QIODevice::WriteOnly | QIODevice::Truncate) && file.write(bytes) == bytes.size();
}

/// `frames` frames of `perFrame` samples of a slow wobble, 120 Hz, for boards 0..boards−1.
QByteArray burst(Zstar3SampleWidth width, std::size_t perFrame, int frames, int boards, std::uint32_t startTicks,
                 const QByteArray& between, int buttonFrom = -1, int skipFrame = -1)
{
    const Zstar3Format format;
    const auto frameTicks = static_cast<std::uint32_t>(std::lround(
        static_cast<double>(perFrame) / format.sampleRateHz / format.tickS));
    QByteArray bytes;
    for (int f = 0; f < frames; ++f) {
        if (f == skipFrame)
            continue;
        for (int board = 0; board < boards; ++board) {
            std::vector<Vec3> accel;
            for (std::size_t s = 0; s < perFrame; ++s) {
                const double phase = 0.3 * (static_cast<double>(f) * static_cast<double>(perFrame)
                                            + static_cast<double>(s)) + board;
                accel.emplace_back(0.25 * std::sin(phase), -0.5 * std::cos(phase), 1.0 - 0.01 * board);
            }
            const std::uint32_t ticks = startTicks + static_cast<std::uint32_t>(f) * frameTicks
                + static_cast<std::uint32_t>(board) * 7;
            const bool button = buttonFrom >= 0 && f >= buttonFrom;
            bytes += accelnav::io::encodeZstar3Frame(accelnav::io::makeZstar3Frame(
                ticks, static_cast<std::uint8_t>(board), accel, button, width, format));
            bytes += between;
        }
    }
    return bytes;
}

QByteArray lines(int count, bool crlf, bool withButton, bool counts)
{
    QByteArray bytes;
    for (int i = 0; i < count; ++i) {
        char line[128];
        const double t = 1000.0 + 8.333 * i;
        if (counts) {
            std::snprintf(line, sizeof line, "%.0f,%d,%d,%d%s", t, 512 + (i % 7), 500 - (i % 5), 576,
                          withButton ? (i > count / 2 ? ",1" : ",0") : "");
        } else {
            std::snprintf(line, sizeof line, "%.3f,%.6f,%.6f,%.6f%s", t, 0.015625 * (i % 4), -0.03125, 0.984375,
                          withButton ? (i > count / 2 ? ",1" : ",0") : "");
        }
        bytes += line;
        bytes += crlf ? "\r\n" : "\n";
    }
    return bytes;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: accelnav_fuzz_seeds CORPUS_DIR\n");
        return 2;
    }
    const QString root = QString::fromLocal8Bit(argv[1]);
    const QString zstar3 = root + QStringLiteral("/zstar3_decoder");
    const QString line = root + QStringLiteral("/line_decoder");
    bool ok = true;
    ok &= writeSeed(zstar3, QStringLiteral("gen_16bit_4samples.txt"),
                    burst(Zstar3SampleWidth::Bits16, 4, 6, 1, 0xBBBCDC, "", 3));
    ok &= writeSeed(zstar3, QStringLiteral("gen_8bit_4samples.txt"),
                    burst(Zstar3SampleWidth::Bits8, 4, 6, 1, 0x000100, "\r\n"));
    ok &= writeSeed(zstar3, QStringLiteral("gen_16bit_1sample.txt"),
                    burst(Zstar3SampleWidth::Bits16, 1, 8, 1, 0x001000, ""));
    ok &= writeSeed(zstar3, QStringLiteral("gen_8bit_2samples_3boards.txt"),
                    burst(Zstar3SampleWidth::Bits8, 2, 4, 3, 0x200000, "\n"));
    ok &= writeSeed(zstar3, QStringLiteral("gen_16bit_3samples_wrap.txt"),
                    burst(Zstar3SampleWidth::Bits16, 3, 6, 1, 0xFFF000, ""));
    ok &= writeSeed(zstar3, QStringLiteral("gen_16bit_dropped_frame.txt"),
                    burst(Zstar3SampleWidth::Bits16, 4, 7, 1, 0x010000, "", -1, 3));
    ok &= writeSeed(zstar3, QStringLiteral("gen_garbage_between.txt"),
                    "xx" + burst(Zstar3SampleWidth::Bits16, 4, 2, 1, 0x400000, "?]")
                        + "[0123" + burst(Zstar3SampleWidth::Bits8, 4, 2, 2, 0x400100, " "));
    ok &= writeSeed(line, QStringLiteral("gen_g_button.txt"), lines(24, false, true, false));
    ok &= writeSeed(line, QStringLiteral("gen_g_crlf.txt"), lines(16, true, false, false));
    ok &= writeSeed(line, QStringLiteral("gen_counts.txt"), lines(16, false, true, true));
    ok &= writeSeed(line, QStringLiteral("gen_mixed.txt"),
                    "12,0.1,0.2\n" + lines(6, false, true, false) + "\n  \n+1100.5, +0.5 ,-0.25,1e0,1.0\n"
                        + "1090,0,0,1\n1200,nan,0,1\n1201,0,0,1,2\n" + lines(3, true, false, false));
    if (!ok) {
        std::fprintf(stderr, "accelnav_fuzz_seeds: cannot write under %s\n", argv[1]);
        return 1;
    }
    return 0;
}
