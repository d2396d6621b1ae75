// Every input a fuzzer (or a hand-made probe) once broke a promise with, fed through the
// very check the fuzz target runs (tests/fuzz/fuzz_checks.h), so a fixed bug stays fixed in
// the normal suite, without clang or libFuzzer. Each tests/fuzz/regressions/<target>/FILE
// has a FILE.expect beside it: the typed error or warning the input must draw, as printed.
// The committed seed corpus goes through the same checks, so the seeds themselves keep
// every promise.

#include "fuzz_checks.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <cstdint>
#include <span>
#include <string>

class TestFuzzRegressions final : public QObject {
    Q_OBJECT

private:
    static QString fuzzDir(const QString& sub) { return QStringLiteral(ACCELNAV_FUZZ_DIR "/") + sub; }

    static QByteArray readAll(const QString& path)
    {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return {};
        return file.readAll();
    }

    static accelnav::fuzz::FuzzVerdict runCheck(const QString& target, const QByteArray& bytes)
    {
        const accelnav::fuzz::FuzzTarget* entry = accelnav::fuzz::findFuzzTarget(target.toStdString());
        Q_ASSERT(entry != nullptr);
        return entry->check(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                                          static_cast<std::size_t>(bytes.size())));
    }

    static QString violations(const accelnav::fuzz::FuzzVerdict& verdict)
    {
        QStringList lines;
        for (const std::string& v : verdict.violations)
            lines << QString::fromStdString(v);
        return lines.join(QStringLiteral("; "));
    }

    /// One row per input file of `root`/<target>/ (the .expect files excluded).
    static void addInputRows(const QString& root, bool needExpectation)
    {
        QTest::addColumn<QString>("target");
        QTest::addColumn<QString>("path");
        int rows = 0;
        for (const accelnav::fuzz::FuzzTarget& target : accelnav::fuzz::fuzzTargets()) {
            const QString name = QString::fromLatin1(target.name);
            const QDir dir(root + QLatin1Char('/') + name);
            const QStringList files = dir.entryList(QDir::Files, QDir::Name);
            for (const QString& file : files) {
                if (file.endsWith(QStringLiteral(".expect")) || file.startsWith(QLatin1Char('.')))
                    continue;
                if (needExpectation && !files.contains(file + QStringLiteral(".expect")))
                    QTest::newRow(qPrintable(name + QLatin1Char('/') + file + QStringLiteral(" (no .expect)")))
                        << QString() << dir.filePath(file);
                else
                    QTest::newRow(qPrintable(name + QLatin1Char('/') + file)) << name << dir.filePath(file);
                ++rows;
            }
        }
        if (rows == 0)
            QTest::newRow("no inputs found") << QString() << root;
    }

private slots:
    void everyTargetHasACheckAndASeedCorpus()
    {
        QCOMPARE(accelnav::fuzz::fuzzTargets().size(), std::size_t{6});
        for (const accelnav::fuzz::FuzzTarget& target : accelnav::fuzz::fuzzTargets()) {
            QVERIFY(accelnav::fuzz::findFuzzTarget(target.name) == &target);
            const QDir corpus(fuzzDir(QStringLiteral("corpus/")) + QLatin1String(target.name));
            QVERIFY2(corpus.entryList(QDir::Files).size() >= 2, target.name);
        }
        QVERIFY(accelnav::fuzz::findFuzzTarget("no_such_target") == nullptr);
    }

    void regressionInputDrawsItsTypedReport_data() { addInputRows(fuzzDir(QStringLiteral("regressions")), true); }

    void regressionInputDrawsItsTypedReport()
    {
        QFETCH(QString, target);
        QFETCH(QString, path);
        QVERIFY2(!target.isEmpty(), qPrintable(path + ": no regression input, or no .expect file beside it"));
        const QByteArray expected = readAll(path + QStringLiteral(".expect")).trimmed();
        QVERIFY2(!expected.isEmpty(), qPrintable(path + ".expect is empty"));

        const accelnav::fuzz::FuzzVerdict verdict = runCheck(target, readAll(path));
        QVERIFY2(verdict.violations.empty(), qPrintable(violations(verdict)));
        QVERIFY2(verdict.report.has_value(), "the input drew no typed error or warning");
        QVERIFY2(QByteArray::fromStdString(*verdict.report).contains(expected),
                 qPrintable(QStringLiteral("report '%1' lacks '%2'")
                                .arg(QString::fromStdString(*verdict.report), QString::fromUtf8(expected))));
    }

    void seedCorpusKeepsEveryPromise_data() { addInputRows(fuzzDir(QStringLiteral("corpus")), false); }

    void seedCorpusKeepsEveryPromise()
    {
        QFETCH(QString, target);
        QFETCH(QString, path);
        QVERIFY2(!target.isEmpty(), qPrintable(path));
        const accelnav::fuzz::FuzzVerdict verdict = runCheck(target, readAll(path));
        QVERIFY2(verdict.violations.empty(), qPrintable(violations(verdict)));
    }

    void manualFrameDecodesToFourSamplesWithoutAReport()
    {
        const QByteArray frame = readAll(fuzzDir(QStringLiteral("corpus/zstar3_decoder/manual_frame.txt")));
        QVERIFY(frame.startsWith("[BBBCDCA0"));
        const accelnav::fuzz::FuzzVerdict clean = runCheck(QStringLiteral("zstar3_decoder"), frame.trimmed());
        QVERIFY2(clean.violations.empty(), qPrintable(violations(clean)));
        QCOMPARE(clean.accepted, std::size_t{4});
        QVERIFY(!clean.report.has_value());
    }
};

QTEST_APPLESS_MAIN(TestFuzzRegressions)
#include "tst_fuzz_regressions.moc"
