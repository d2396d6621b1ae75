// Held-out malformed inputs (issue 6): sessions, calibrations and calibration recordings
// mutated in ways no fixture spells out, given to the real accelnav-cli as a user would, and
// serial byte streams mutated the same way and fed to the decoders in random reads. The
// mutations are drawn from fixed seeds, so every row is the same input on every run.
//
// What must hold (docs/formats.md, docs/protocols.md and docs/cli.md): accelnav-cli ends within a timeout with exit code 0, 1 or 2
// and no sanitizer report; 0 prints a result, 1 a message; 2 names the refused file and a
// line or byte offset (a JSON field path for a calibration whose syntax is fine but whose
// field is wrong, since JSON values keep no line; nothing more for the few problems of a
// whole file: an empty file, one that ends before its header). Decoders keep their buffers
// bounded and still decode every intact frame or line after the damage.

#include "io/line_decoder.h"
#include "io/zstar3_decoder.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

using accelnav::io::DecodedBatch;
using accelnav::io::DecoderWarningKind;

/// What one run of accelnav-cli did.
struct CliRun {
    bool finished = false;
    bool crashed = false;
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

/// Deterministic mutations of text inputs; each call says what it did, for failure messages.
class Mutator final {
public:
    explicit Mutator(std::uint64_t seed)
        : m_rng(seed)
    {
    }

    std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(m_rng() % n); }
    const char* pick(std::initializer_list<const char*> items)
    {
        return items.begin()[below(items.size())];
    }

    /// Byte-level damage that knows nothing of the format.
    QByteArray damageBytes(QByteArray bytes, QStringList& what)
    {
        if (bytes.isEmpty())
            return bytes;
        const auto at = [&] { return static_cast<qsizetype>(below(static_cast<std::size_t>(bytes.size()))); };
        switch (below(7)) {
        case 0: {
            const std::size_t flips = 1 + below(8);
            for (std::size_t i = 0; i < flips; ++i) {
                const qsizetype p = at();
                bytes[p] = static_cast<char>(bytes[p] ^ static_cast<char>(1 << below(8)));
            }
            what << QStringLiteral("flip %1 bits").arg(flips);
            break;
        }
        case 1: {
            static constexpr std::array<char, 14> kBytes = {'\0', '\r', '\n', ',', '#', '-', '.', 'e', '\xff',
                                                          '\xc3', '9', ' ', '"', '\t'};
            const qsizetype p = at();
            bytes[p] = kBytes[below(kBytes.size())];
            what << QStringLiteral("byte at %1 replaced").arg(p);
            break;
        }
        case 2: {
            QByteArray run;
            const std::size_t n = 1 + below(16);
            for (std::size_t i = 0; i < n; ++i)
                run.append(static_cast<char>(m_rng() & 0xFF));
            const qsizetype p = at();
            bytes.insert(p, run);
            what << QStringLiteral("%1 random bytes inserted at %2").arg(n).arg(p);
            break;
        }
        case 3: {
            const qsizetype p = at();
            const auto n = static_cast<qsizetype>(1 + below(200));
            bytes.remove(p, n);
            what << QStringLiteral("%1 bytes deleted at %2").arg(n).arg(p);
            break;
        }
        case 4: {
            const qsizetype p = at();
            bytes.truncate(p);
            what << QStringLiteral("truncated at byte %1").arg(p);
            break;
        }
        case 5: {
            const qsizetype p = at();
            const auto n = static_cast<qsizetype>(1 + below(64));
            bytes.insert(p, bytes.mid(p, n));
            what << QStringLiteral("%1 bytes repeated at %2").arg(n).arg(p);
            break;
        }
        default: {
            // A line longer than the session reader's 256 KiB buffer.
            const qsizetype p = at();
            bytes.insert(p, QByteArray(300 * 1024, pick({"7", ",", "x"})[0]));
            what << QStringLiteral("300 KiB run inserted at %1").arg(p);
            break;
        }
        }
        return bytes;
    }

    /// Damage that knows lines and fields: extreme numbers, reordered or repeated lines,
    /// other line ends, a changed header or metadata value.
    QByteArray damageLines(const QByteArray& bytes, QStringList& what)
    {
        QList<QByteArray> lines = bytes.split('\n');
        if (lines.size() < 3)
            return damageBytes(bytes, what);
        const auto line = [&] { return static_cast<qsizetype>(below(static_cast<std::size_t>(lines.size() - 1))); };
        switch (below(6)) {
        case 0: {
            const qsizetype l = line();
            QList<QByteArray> fields = lines[l].split(',');
            const auto f = static_cast<qsizetype>(below(static_cast<std::size_t>(fields.size())));
            const char* value = extremeNumber();
            fields[f] = value;
            lines[l] = fields.join(',');
            what << QStringLiteral("line %1 field %2 = '%3'").arg(l + 1).arg(f + 1).arg(QLatin1String(value));
            break;
        }
        case 1: {
            const qsizetype a = line();
            const qsizetype b = line();
            lines.swapItemsAt(a, b);
            what << QStringLiteral("lines %1 and %2 swapped").arg(a + 1).arg(b + 1);
            break;
        }
        case 2: {
            const qsizetype l = line();
            lines.insert(l, lines[l]);
            what << QStringLiteral("line %1 repeated").arg(l + 1);
            break;
        }
        case 3: {
            const char* end = pick({"\r\n", "\r", "\n\n"});
            what << QStringLiteral("line ends %1").arg(QString::fromLatin1(QByteArray(end).toPercentEncoding()));
            return lines.join(end);
        }
        case 4: {
            for (QByteArray& l : lines) {
                if (l.startsWith("# sample_rate_hz:") || l.startsWith("# range_g:") || l.startsWith("# accelnav-session:")) {
                    if (below(2) == 0) {
                        const char* value = extremeNumber();
                        l = l.left(l.indexOf(':') + 1) + ' ' + value;
                        what << QStringLiteral("metadata '%1'").arg(QString::fromUtf8(l));
                        break;
                    }
                }
            }
            break;
        }
        default: {
            for (QByteArray& l : lines) {
                if (l.startsWith("t_s,")) {
                    const char* header = pick({"t_s,ax_g,ay_g,button", "t_s,ax_g,ay_g,az_g,az_g,button",
                                               "t_s,az_g,ay_g,ax_g,button,sensor", "ax_g,ay_g,az_g,t_s,button",
                                               "t_s;ax_g;ay_g;az_g;button", "\"t_s\",\"ax_g\",\"ay_g\",\"az_g\""});
                    l = header;
                    what << QStringLiteral("header '%1'").arg(QLatin1String(header));
                    break;
                }
            }
            break;
        }
        }
        return lines.join('\n');
    }

    /// Damage that knows JSON: a value replaced by another type or an extreme number, a key
    /// renamed, a bracket lost.
    QByteArray damageJson(QByteArray bytes, QStringList& what)
    {
        static const QRegularExpression kValue(QStringLiteral("(-?[0-9][0-9.eE+-]*|\"[^\"]*\"|true|false|null)"));
        std::vector<QRegularExpressionMatch> values;
        for (QRegularExpressionMatchIterator it = kValue.globalMatch(QString::fromUtf8(bytes)); it.hasNext();)
            values.push_back(it.next());
        if (values.empty() || below(4) == 0)
            return damageBytes(bytes, what);
        const QRegularExpressionMatch& m = values[below(values.size())];
        const char* replacement = pick({"1e400", "-1e400", "1e308", "-0", "0", "1e-320", "null", "\"\"", "\"x\"",
                                        "[]", "{}", "true", "[1,2]", "[[1,0,0],[0,1,0]]", "-1", "16",
                                        "9223372036854775808", "\"six-position\"", "\"identity\"", "\"full\"",
                                        "\"\\u0000\"", "\"\\ud800\"", "[0,0,0]"});
        QString text = QString::fromUtf8(bytes);
        text.replace(m.capturedStart(), m.capturedLength(), QLatin1String(replacement));
        what << QStringLiteral("'%1' -> '%2'").arg(m.captured(), QLatin1String(replacement));
        return text.toUtf8();
    }

    const char* extremeNumber()
    {
        return pick({"1e308", "-1e308", "1e309", "nan", "inf", "-inf", "-0", "5e-324", "", "+", "0x1p3", "1e-400",
                     "99999999999999999999", "2", "0.5", "-1", "16", "1e300", "1e-300", "0", "1.0", " 3 "});
    }

private:
    std::mt19937_64 m_rng;
};

QByteArray readFile(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

bool writeFile(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly | QIODevice::Truncate) && file.write(bytes) == bytes.size();
}

/// The problems of a file as a whole, which have no line to name.
bool isWholeFileReason(const QString& reason)
{
    return reason.startsWith(QStringLiteral("empty file"))
        || reason.startsWith(QStringLiteral("missing header line: the file ends"))
        || reason.startsWith(QStringLiteral("top level must be a JSON object"))
        || reason.startsWith(QStringLiteral("unsupported version"));
}

} // namespace

class TestMalformedInputs final : public QObject {
    Q_OBJECT

private:
    static constexpr int kTimeoutMs = 60000;

    QTemporaryDir m_dir;
    QByteArray m_session;              ///< the demo session's first 600 lines: two strokes
    QByteArray m_sixAxisSession;       ///< the same with gx_dps,gy_dps,gz_dps columns (docs/formats.md §2.2)
    QByteArray m_xioSession;           ///< the first 600 lines of x-io's short walk (docs/formats.md §2.6)
    QByteArray m_calibration;          ///< the demo calibration (full model)
    QByteArray m_calibrationSession;   ///< the demo calibration recording
    std::array<int, 3> m_sessionExits{};
    std::array<int, 3> m_calibrationExits{};
    std::array<int, 3> m_recordingExits{};

    static CliRun run(const QStringList& args)
    {
        QProcess p;
        p.start(QStringLiteral(ACCELNAV_CLI), args);
        CliRun r;
        if (!p.waitForStarted(kTimeoutMs))
            return r;
        r.finished = p.waitForFinished(kTimeoutMs);
        if (!r.finished) {
            p.kill();
            p.waitForFinished(5000);
            return r;
        }
        r.crashed = p.exitStatus() != QProcess::NormalExit;
        r.exitCode = p.exitCode();
        r.out = p.readAllStandardOutput();
        r.err = p.readAllStandardError();
        return r;
    }

    /// Empty when the run kept docs/cli.md §8's promises; otherwise what it broke.
    static QString brokenPromise(const CliRun& r, const QStringList& files)
    {
        if (!r.finished)
            return QStringLiteral("did not finish within %1 s").arg(kTimeoutMs / 1000);
        if (r.crashed)
            return QStringLiteral("crashed: %1").arg(QString::fromUtf8(r.err.right(600)));
        if (r.err.contains("runtime error:") || r.err.contains("Sanitizer") || r.err.contains("internal error"))
            return QStringLiteral("sanitizer or internal error: %1").arg(QString::fromUtf8(r.err.left(600)));
        if (r.exitCode < 0 || r.exitCode > 2)
            return QStringLiteral("exit code %1").arg(r.exitCode);
        if (r.exitCode == 0 && r.out.isEmpty())
            return QStringLiteral("exit 0 without output");
        if (r.exitCode == 1 && r.err.trimmed().isEmpty())
            return QStringLiteral("exit 1 without a message");
        if (r.exitCode != 2)
            return {};
        // Exit 2: one message line names a given file and where in it.
        for (const QString& line : QString::fromUtf8(r.err).split(QLatin1Char('\n'))) {
            for (const QString& file : files) {
                const qsizetype at = line.indexOf(file);
                if (at < 0)
                    continue;
                const QString rest = line.mid(at + file.size());
                static const QRegularExpression kLine(QStringLiteral("^:\\d+: \\S"));
                static const QRegularExpression kByte(QStringLiteral("^: byte \\d+: \\S"));
                if (kLine.match(rest).hasMatch() || kByte.match(rest).hasMatch())
                    return {};
                if (rest.startsWith(QStringLiteral(": "))) {
                    const QString reason = rest.mid(2);
                    if (isWholeFileReason(reason))
                        return {};
                    if (file.endsWith(QStringLiteral(".json")) && reason.contains(QLatin1Char('"')))
                        return {};   // a JSON field, named by its path
                }
            }
        }
        return QStringLiteral("exit 2 without a message naming %1 and a line or byte: %2")
            .arg(files.join(QStringLiteral(" or ")), QString::fromUtf8(r.err.left(600)));
    }

    QString path(const QString& name) const { return m_dir.filePath(name); }

    /// A session's lines with three gyro columns after az_g: a slow turn about z, small x and y rates.
    static QByteArray withGyroColumns(const QList<QByteArray>& lines)
    {
        QByteArray out;
        int row = 0;
        for (const QByteArray& line : lines) {
            if (line.startsWith('#') || line.isEmpty()) {
                out += line + '\n';
                continue;
            }
            QList<QByteArray> fields = line.split(',');
            if (fields.size() < 4) {
                out += line + '\n';
                continue;
            }
            const bool header = fields[0] == "t_s";
            char rates[64];
            std::snprintf(rates, sizeof rates, "%.6f,%.6f,%.6f", 0.25 * std::sin(row * 0.01), -0.125, 12.5);
            fields.insert(4, header ? QByteArray("gx_dps,gy_dps,gz_dps") : QByteArray(rates));
            out += fields.join(',') + '\n';
            if (!header)
                ++row;
        }
        return out;
    }

    static void addSeedRows(const char* prefix, int count)
    {
        QTest::addColumn<int>("seed");
        for (int seed = 0; seed < count; ++seed)
            QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(prefix)).arg(seed, 3, 10, QLatin1Char('0'))))
                << seed;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const QList<QByteArray> lines = readFile(QStringLiteral(ACCELNAV_DATA_DIR "/demo/session.csv")).split('\n');
        QVERIFY(lines.size() > 600);
        m_session = lines.mid(0, 600).join('\n') + '\n';
        m_sixAxisSession = withGyroColumns(lines.mid(0, 600));
        const QList<QByteArray> walk = readFile(QStringLiteral(ACCELNAV_DATA_DIR "/xio-gait/short_walk.csv")).split('\n');
        QVERIFY(walk.size() > 600);
        m_xioSession = walk.mid(0, 600).join('\n') + '\n';
        m_calibration = readFile(QStringLiteral(ACCELNAV_DATA_DIR "/demo/calibration.json"));
        m_calibrationSession = readFile(QStringLiteral(ACCELNAV_DATA_DIR "/demo/calibration_session.csv"));
        QVERIFY(!m_calibration.isEmpty());
        QVERIFY(!m_calibrationSession.isEmpty());
    }

    /// The unmutated inputs work, so a refusal below is the mutation's doing.
    void unmutatedInputsAreAccepted()
    {
        QVERIFY(writeFile(path(QStringLiteral("base.csv")), m_session));
        QVERIFY(writeFile(path(QStringLiteral("base.json")), m_calibration));
        const CliRun r = run({QStringLiteral("process"), path(QStringLiteral("base.csv")), QStringLiteral("--calibration"),
                              path(QStringLiteral("base.json")), QStringLiteral("--csv")});
        QVERIFY2(brokenPromise(r, {}).isEmpty(), qPrintable(brokenPromise(r, {})));
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out.trimmed().split('\n').size(), qsizetype(3));   // header + the two strokes of the first 5 s
        const CliRun live = run({QStringLiteral("live"), QStringLiteral("--replay"), path(QStringLiteral("base.csv")),
                                 QStringLiteral("--fast")});
        QCOMPARE(live.exitCode, 0);
        QVERIFY(live.out.contains("\"strokes\":2"));
    }

    void mutatedSessionNeverCrashesTheCli_data() { addSeedRows("session", 160); }

    void mutatedSessionNeverCrashesTheCli()
    {
        QFETCH(int, seed);
        Mutator mutate(0x5E55'0000ULL + static_cast<std::uint64_t>(seed));
        QStringList what;
        QByteArray bytes = m_session;
        const std::size_t rounds = 1 + mutate.below(3);
        for (std::size_t i = 0; i < rounds; ++i)
            bytes = mutate.below(2) == 0 ? mutate.damageBytes(bytes, what) : mutate.damageLines(bytes, what);
        const QString file = path(QStringLiteral("session_%1.csv").arg(seed));
        QVERIFY(writeFile(file, bytes));
        const QString how = what.join(QStringLiteral(", "));

        const CliRun processed = run({QStringLiteral("process"), file, QStringLiteral("--json")});
        const QString processProblem = brokenPromise(processed, {file});
        QVERIFY2(processProblem.isEmpty(), qPrintable(QStringLiteral("process (%1): %2").arg(how, processProblem)));
        ++m_sessionExits[static_cast<std::size_t>(processed.exitCode)];

        const CliRun live = run({QStringLiteral("live"), QStringLiteral("--replay"), file, QStringLiteral("--fast")});
        const QString liveProblem = brokenPromise(live, {file});
        QVERIFY2(liveProblem.isEmpty(), qPrintable(QStringLiteral("live --replay (%1): %2").arg(how, liveProblem)));
        QFile::remove(file);
    }

    void mutatedSixAxisAndXioSessionsNeverCrashTheCli_data()
    {
        QTest::addColumn<int>("seed");
        QTest::addColumn<bool>("xio");
        for (int seed = 0; seed < 40; ++seed) {
            QTest::newRow(qPrintable(QStringLiteral("six-axis %1").arg(seed, 3, 10, QLatin1Char('0')))) << seed << false;
            QTest::newRow(qPrintable(QStringLiteral("x-io %1").arg(seed, 3, 10, QLatin1Char('0')))) << seed << true;
        }
    }

    void mutatedSixAxisAndXioSessionsNeverCrashTheCli()
    {
        QFETCH(int, seed);
        QFETCH(bool, xio);
        Mutator mutate((xio ? 0x0510'0000ULL : 0x6A05'0000ULL) + static_cast<std::uint64_t>(seed));
        QStringList what;
        QByteArray bytes = xio ? m_xioSession : m_sixAxisSession;
        const std::size_t rounds = 1 + mutate.below(3);
        for (std::size_t i = 0; i < rounds; ++i)
            bytes = mutate.below(2) == 0 ? mutate.damageBytes(bytes, what) : mutate.damageLines(bytes, what);
        const QString file = path(QStringLiteral("%1_%2.csv").arg(xio ? QStringLiteral("xio") : QStringLiteral("six"))
                                      .arg(seed));
        QVERIFY(writeFile(file, bytes));
        const QString how = what.join(QStringLiteral(", "));

        const CliRun processed = run({QStringLiteral("process"), file, QStringLiteral("--json")});
        const QString processProblem = brokenPromise(processed, {file});
        QVERIFY2(processProblem.isEmpty(), qPrintable(QStringLiteral("process (%1): %2").arg(how, processProblem)));
        const CliRun live = run({QStringLiteral("live"), QStringLiteral("--replay"), file, QStringLiteral("--fast")});
        const QString liveProblem = brokenPromise(live, {file});
        QVERIFY2(liveProblem.isEmpty(), qPrintable(QStringLiteral("live --replay (%1): %2").arg(how, liveProblem)));
        QFile::remove(file);
    }

    /// Bad gyro fields and headers are refused by the command line with file:line: reason.
    void badGyroFieldsAreRefusedWithFileLineAndReason_data()
    {
        QTest::addColumn<bool>("xio");
        QTest::addColumn<int>("line");       // 1-based line of the file to change
        QTest::addColumn<int>("field");      // 0-based field of that line
        QTest::addColumn<QString>("value");
        QTest::addColumn<QString>("expected");   // what follows the file name in the message
        // The demo session's header is line 6; gyro fields 4–6 in the six-axis copy.
        QTest::newRow("six-axis gx_dps 'abc'") << false << 50 << 4 << "abc"
                                               << ":50: field 5 (gx_dps) is not a number: 'abc'";
        QTest::newRow("six-axis gz_dps nan") << false << 50 << 6 << "nan" << ":50: field 7 (gz_dps) is not finite: 'nan'";
        QTest::newRow("six-axis header without gy_dps") << false << 6 << 5 << "gyro"
                                                        << ":6: incomplete gyroscope columns: 'gy_dps' missing (a "
                                                           "gyroscope needs all three axes or none)";
        QTest::newRow("x-io Gyroscope Y 'x'") << true << 40 << 2 << "x"
                                              << ":40: field 3 (Gyroscope Y (deg/s)) is not a number: 'x'";
        QTest::newRow("x-io Accelerometer Z inf") << true << 40 << 6 << "inf"
                                                  << ":40: field 7 (Accelerometer Z (g)) is not finite: 'inf'";
        QTest::newRow("x-io time going back") << true << 40 << 0 << "0.001"
                                              << ":40: time goes backwards: Time (s) 0.001 after ";
    }

    void badGyroFieldsAreRefusedWithFileLineAndReason()
    {
        QFETCH(bool, xio);
        QFETCH(int, line);
        QFETCH(int, field);
        QFETCH(QString, value);
        QFETCH(QString, expected);
        QList<QByteArray> lines = (xio ? m_xioSession : m_sixAxisSession).split('\n');
        QList<QByteArray> fields = lines[line - 1].split(',');
        fields[field] = value.toUtf8();
        lines[line - 1] = fields.join(',');
        const QString file = path(QStringLiteral("bad_gyro.csv"));
        QVERIFY(writeFile(file, lines.join('\n')));
        const CliRun processed = run({QStringLiteral("process"), file, QStringLiteral("--json")});
        QCOMPARE(processed.exitCode, 2);
        const QString message = QString::fromUtf8(processed.err);
        QVERIFY2(message.contains(file + expected), qPrintable(message));
    }

    void extremeValueNeverCrashesTheCli_data()
    {
        // Every extreme number in every metadata value and every column of one data row.
        QTest::addColumn<QString>("find");
        QTest::addColumn<QString>("value");
        const QStringList numbers = {QStringLiteral("1e308"), QStringLiteral("-1e308"), QStringLiteral("1e309"),
                                     QStringLiteral("nan"), QStringLiteral("inf"), QStringLiteral("-0"),
                                     QStringLiteral("5e-324"), QString(), QStringLiteral("1e300"),
                                     QStringLiteral("1e-300"), QStringLiteral("0"), QStringLiteral("-1"),
                                     QStringLiteral("99999999999999999999"), QStringLiteral("1000001"),
                                     QStringLiteral("0x10"), QStringLiteral("2.5")};
        const QStringList places = {QStringLiteral("# sample_rate_hz: 120"), QStringLiteral("# range_g: 2"),
                                    QStringLiteral("# accelnav-session: 1"), QStringLiteral("t_s"),
                                    QStringLiteral("ax_g"), QStringLiteral("ay_g"), QStringLiteral("az_g"),
                                    QStringLiteral("button")};
        for (const QString& place : places) {
            for (const QString& number : numbers)
                QTest::newRow(qPrintable(place + QStringLiteral(" = '") + number + QLatin1Char('\''))) << place << number;
        }
    }

    void extremeValueNeverCrashesTheCli()
    {
        QFETCH(QString, find);
        QFETCH(QString, value);
        QList<QByteArray> lines = m_session.split('\n');
        if (find.startsWith(QLatin1Char('#'))) {
            const qsizetype at = lines.indexOf(find.toUtf8());
            QVERIFY(at >= 0);
            lines[at] = find.left(find.indexOf(QLatin1Char(':')) + 2).toUtf8() + value.toUtf8();
        } else {
            // The column in the header, the value in the row of the first button press (line 99).
            const QList<QByteArray> header = lines[5].split(',');
            const qsizetype column = header.indexOf(find.toUtf8());
            QVERIFY(column >= 0);
            QList<QByteArray> fields = lines[98].split(',');
            fields[column] = value.toUtf8();
            lines[98] = fields.join(',');
        }
        const QString file = path(QStringLiteral("extreme.csv"));
        QVERIFY(writeFile(file, lines.join('\n')));

        // A rate below twice the 10 Hz low-pass cut-off once made the FIR design throw
        // (std::terminate in live, "internal error" in process); the filter now fits its
        // cut-off to the rate, so these rows are ordinary inputs.
        const CliRun live = run({QStringLiteral("live"), QStringLiteral("--replay"), file, QStringLiteral("--fast")});
        const QString liveProblem = brokenPromise(live, {file});
        QVERIFY2(liveProblem.isEmpty(), qPrintable(QStringLiteral("live --replay: ") + liveProblem));

        const CliRun processed = run({QStringLiteral("process"), file, QStringLiteral("--json")});
        const QString processProblem = brokenPromise(processed, {file});
        QVERIFY2(processProblem.isEmpty(), qPrintable(QStringLiteral("process: ") + processProblem));
    }

    void mutatedCalibrationNeverCrashesTheCli_data() { addSeedRows("calibration", 100); }

    void mutatedCalibrationNeverCrashesTheCli()
    {
        QFETCH(int, seed);
        Mutator mutate(0xCA1'0000ULL + static_cast<std::uint64_t>(seed));
        QStringList what;
        QByteArray bytes = m_calibration;
        const std::size_t rounds = 1 + mutate.below(2);
        for (std::size_t i = 0; i < rounds; ++i)
            bytes = mutate.damageJson(bytes, what);
        const QString file = path(QStringLiteral("calibration_%1.json").arg(seed));
        QVERIFY(writeFile(file, bytes));
        QVERIFY(writeFile(path(QStringLiteral("base.csv")), m_session));

        const CliRun r = run({QStringLiteral("process"), path(QStringLiteral("base.csv")), QStringLiteral("--calibration"), file});
        const QString problem = brokenPromise(r, {file});
        QVERIFY2(problem.isEmpty(), qPrintable(QStringLiteral("%1: %2").arg(what.join(QStringLiteral(", ")), problem)));
        ++m_calibrationExits[static_cast<std::size_t>(r.exitCode)];
        QFile::remove(file);
    }

    void mutatedCalibrationRecordingNeverCrashesTheCli_data() { addSeedRows("recording", 24); }

    void mutatedCalibrationRecordingNeverCrashesTheCli()
    {
        QFETCH(int, seed);
        Mutator mutate(0x2EC'0000ULL + static_cast<std::uint64_t>(seed));
        QStringList what;
        QByteArray bytes = m_calibrationSession;
        const std::size_t rounds = 1 + mutate.below(3);
        for (std::size_t i = 0; i < rounds; ++i)
            bytes = mutate.below(2) == 0 ? mutate.damageBytes(bytes, what) : mutate.damageLines(bytes, what);
        const QString file = path(QStringLiteral("recording_%1.csv").arg(seed));
        const QString out = path(QStringLiteral("recording_%1.json").arg(seed));
        QVERIFY(writeFile(file, bytes));

        const CliRun r = run({QStringLiteral("calibrate"), file, QStringLiteral("--model"),
                              QLatin1String(mutate.pick({"six-position", "full"})), QStringLiteral("-o"), out});
        const QString problem = brokenPromise(r, {file});
        QVERIFY2(problem.isEmpty(), qPrintable(QStringLiteral("%1: %2").arg(what.join(QStringLiteral(", ")), problem)));
        ++m_recordingExits[static_cast<std::size_t>(r.exitCode)];
        QFile::remove(file);
        QFile::remove(out);
    }

    /// The mutations reach both sides: some inputs still work, many are refused.
    void mutationsAreBothAcceptedAndRefused()
    {
        const auto report = [](const char* what, const std::array<int, 3>& exits) {
            return QStringLiteral("%1: exit 0 x%2, 1 x%3, 2 x%4").arg(QLatin1String(what)).arg(exits[0]).arg(exits[1]).arg(exits[2]);
        };
        qInfo().noquote() << report("sessions", m_sessionExits) << "|" << report("calibrations", m_calibrationExits)
                          << "|" << report("recordings", m_recordingExits);
        QVERIFY2(m_sessionExits[0] >= 16 && m_sessionExits[2] >= 16, qPrintable(report("sessions", m_sessionExits)));
        QVERIFY2(m_calibrationExits[0] >= 10 && m_calibrationExits[2] >= 10,
                 qPrintable(report("calibrations", m_calibrationExits)));
        QVERIFY2(m_recordingExits[2] >= 2 && m_recordingExits[0] + m_recordingExits[1] >= 2,
                 qPrintable(report("recordings", m_recordingExits)));
    }

    void mutatedZstar3StreamStillDecodesTheIntactFrames_data() { addSeedRows("zstar3", 300); }

    void mutatedZstar3StreamStillDecodesTheIntactFrames()
    {
        QFETCH(int, seed);
        Mutator mutate(0x25'0000ULL + static_cast<std::uint64_t>(seed));
        const accelnav::io::Zstar3Format format;
        const auto width = mutate.below(3) == 0 ? accelnav::io::Zstar3SampleWidth::Bits8
                                                : accelnav::io::Zstar3SampleWidth::Bits16;
        constexpr std::uint32_t kFrameTicks = 8333;   // 4 samples at 120 Hz in 4 µs ticks
        std::uint32_t ticks = 0xFFF000;                // wraps inside the stream
        const auto frameAt = [&](int k) {
            std::vector<accelnav::dsp::Vec3> accel;
            for (int s = 0; s < 4; ++s)
                accel.emplace_back(0.25 * std::sin(0.1 * (4 * k + s)), -0.5, 1.0 - 0.03125 * (k % 3));
            return accelnav::io::makeZstar3Frame(ticks + static_cast<std::uint32_t>(k) * kFrameTicks,
                                                 static_cast<std::uint8_t>(k % 2), accel, k % 5 == 0, width, format);
        };
        constexpr int kDamaged = 40;
        constexpr int kIntact = 12;
        QByteArray prefix;
        for (int k = 0; k < kDamaged; ++k)
            prefix += accelnav::io::encodeZstar3Frame(frameAt(k)) + (k % 7 == 0 ? "\r\n" : "");
        QStringList what;
        const std::size_t rounds = 1 + mutate.below(4);
        for (std::size_t i = 0; i < rounds; ++i)
            prefix = mutate.damageBytes(prefix, what);
        QByteArray stream = prefix;
        std::vector<accelnav::io::Zstar3Frame> intact;
        std::vector<std::uint64_t> intactOffsets;
        for (int k = kDamaged; k < kDamaged + kIntact; ++k) {
            intact.push_back(frameAt(k));
            intactOffsets.push_back(static_cast<std::uint64_t>(stream.size()));
            stream += accelnav::io::encodeZstar3Frame(intact.back());
        }
        const auto tailStart = static_cast<std::uint64_t>(prefix.size());
        const QString how = what.join(QStringLiteral(", "));

        accelnav::io::Zstar3Decoder decoder;
        DecodedBatch batch;
        std::vector<accelnav::io::Zstar3Frame> frames;
        qsizetype done = 0;
        while (done < stream.size()) {
            const auto n = std::min<qsizetype>(stream.size() - done, static_cast<qsizetype>(1 + mutate.below(90)));
            decoder.feed(std::span<const char>(stream.constData() + done, static_cast<std::size_t>(n)), batch, &frames);
            done += n;
            QVERIFY2(decoder.bufferedBytes() <= accelnav::io::Zstar3Decoder::kMaxBufferedBytes, qPrintable(how));
        }
        std::array<double, 16> last{};
        std::array<bool, 16> seen{};
        for (const accelnav::dsp::Sample& s : batch.samples) {
            QVERIFY2(std::isfinite(s.tS) && s.accelG.allFinite(), qPrintable(how));
            QVERIFY2(!seen[s.sensor] || s.tS >= last[s.sensor], qPrintable(how + QStringLiteral(": time went back")));
            seen[s.sensor] = true;
            last[s.sensor] = s.tS;
        }
        // No framing complaint about the intact tail, and every intact frame decoded as sent.
        for (const accelnav::io::DecoderWarning& w : batch.warnings) {
            if (accelnav::io::isBadFrame(w.kind) || w.kind == DecoderWarningKind::GarbageBytes)
                QVERIFY2(w.byteOffset < tailStart, qPrintable(how + QStringLiteral(": ") + w.toString()));
        }
        QVERIFY2(frames.size() >= intact.size(), qPrintable(how));
        const std::size_t first = frames.size() - intact.size();
        for (std::size_t k = 0; k < intact.size(); ++k) {
            QVERIFY2(frames[first + k].sameWireContent(intact[k]), qPrintable(how + QStringLiteral(": frame %1").arg(k)));
            QCOMPARE(frames[first + k].byteOffset, intactOffsets[k]);
        }
        const std::size_t tailSamples = intact.size() * 4;
        QVERIFY(batch.samples.size() >= tailSamples);
        const double countsPerG = format.countsPerG(width);
        for (std::size_t k = 0; k < tailSamples; ++k) {
            const accelnav::io::Zstar3RawSample& raw = intact[k / 4].samples[k % 4];
            const accelnav::dsp::Sample& s = batch.samples[batch.samples.size() - tailSamples + k];
            QCOMPARE(s.accelG.x(), raw.x / countsPerG);
            QCOMPARE(s.accelG.y(), raw.y / countsPerG);
            QCOMPARE(s.accelG.z(), raw.z / countsPerG);
            QCOMPARE(s.button, (intact[k / 4].frameStatus & format.buttonMask) != 0);
        }
    }

    void mutatedLineStreamStillDecodesTheIntactLines_data() { addSeedRows("line", 300); }

    void mutatedLineStreamStillDecodesTheIntactLines()
    {
        QFETCH(int, seed);
        Mutator mutate(0x11E'0000ULL + static_cast<std::uint64_t>(seed));
        QByteArray prefix;
        for (int k = 0; k < 60; ++k) {
            char line[96];
            std::snprintf(line, sizeof line, "%d,%.6f,%.6f,%.6f,%d\n", 1000 + 8 * k, 0.015625 * (k % 5), -0.25,
                          0.984375, k % 9 == 0 ? 1 : 0);
            prefix += line;
        }
        QStringList what;
        const std::size_t rounds = 1 + mutate.below(4);
        for (std::size_t i = 0; i < rounds; ++i)
            prefix = mutate.below(2) == 0 ? mutate.damageBytes(prefix, what) : mutate.damageLines(prefix, what);
        // The intact lines start after a newline of their own; their stamps lie far beyond the damaged ones.
        QByteArray stream = prefix + '\n';
        constexpr int kIntact = 20;
        std::vector<std::uint64_t> starts;
        std::vector<accelnav::dsp::Vec3> expected;
        for (int k = 0; k < kIntact; ++k) {
            starts.push_back(static_cast<std::uint64_t>(stream.size()));
            char line[96];
            const double ax = 0.5 - 0.0625 * k;   // four decimals print it exactly
            std::snprintf(line, sizeof line, "%d,%.4f,%.4f,%.4f\r\n", 50000000 + 8 * k, ax, 0.125, 1.0);
            expected.emplace_back(ax, 0.125, 1.0);
            stream += line;
        }
        const std::uint64_t tailStart = starts.front();
        const QString how = what.join(QStringLiteral(", "));

        accelnav::io::LineDecoder decoder;
        DecodedBatch batch;
        qsizetype done = 0;
        while (done < stream.size()) {
            const auto n = std::min<qsizetype>(stream.size() - done, static_cast<qsizetype>(1 + mutate.below(70)));
            decoder.feed(std::span<const char>(stream.constData() + done, static_cast<std::size_t>(n)), batch);
            done += n;
            QVERIFY2(decoder.bufferedBytes() <= decoder.settings().maxLineBytes, qPrintable(how));
        }
        double last = 0.0;
        for (std::size_t i = 0; i < batch.samples.size(); ++i) {
            const accelnav::dsp::Sample& s = batch.samples[i];
            QVERIFY2(std::isfinite(s.tS) && s.accelG.allFinite(), qPrintable(how));
            QVERIFY2(i == 0 || s.tS >= last, qPrintable(how + QStringLiteral(": time went back")));
            last = s.tS;
        }
        // Each intact line is a sample with its values, or refused only for its time (the
        // damaged part can hold a later or a far-away stamp); nothing else about it is wrong.
        std::size_t refused = 0;
        for (const accelnav::io::DecoderWarning& w : batch.warnings) {
            QVERIFY2(w.lineNumber >= 1, qPrintable(how));
            if (w.byteOffset < tailStart)
                continue;
            QVERIFY2(std::find(starts.begin(), starts.end(), w.byteOffset) != starts.end(),
                     qPrintable(how + QStringLiteral(": ") + w.toString()));
            QVERIFY2(w.kind == DecoderWarningKind::DecreasingTime || w.kind == DecoderWarningKind::NonFiniteValue,
                     qPrintable(how + QStringLiteral(": ") + w.toString()));
            ++refused;
        }
        const std::size_t decoded = kIntact - refused;
        QVERIFY2(batch.samples.size() >= decoded, qPrintable(how));
        std::size_t k = kIntact - decoded;
        for (std::size_t i = batch.samples.size() - decoded; i < batch.samples.size(); ++i, ++k) {
            QVERIFY2(batch.samples[i].accelG == expected[k] && !batch.samples[i].button,
                     qPrintable(how + QStringLiteral(": intact line %1 decoded differently").arg(k)));
        }
    }
};

QTEST_APPLESS_MAIN(TestMalformedInputs)
#include "tst_malformed_inputs.moc"
