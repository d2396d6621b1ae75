// The stable texts of the finding codes: a file format (result JSON/CSV, the CLI's text
// output, the OpenIGTLink StrokeResult, calibrate --json), so every one is pinned here.

#include "dsp/finding.h"

#include <QTest>

#include <set>
#include <string>
#include <vector>

using accelnav::dsp::Finding;
using accelnav::dsp::FindingCode;

Q_DECLARE_METATYPE(FindingCode)

class TestFinding final : public QObject {
    Q_OBJECT
private slots:
    void everyCodeKeepsItsStableText_data();
    void everyCodeKeepsItsStableText();
    void textsAreUniqueAndSafeInCsvAndJson();
    void aStrokeSaysEachCodeOnce();
    void codesJoinInOrder();
    void anUnknownTextHasNoCode();
};

namespace {

// The enum's last code: one added after it must move this, and then needs a row below.
constexpr FindingCode kLastCode = FindingCode::ClosedWalkImplausible;

[[nodiscard]] std::vector<FindingCode> allCodes()
{
    std::vector<FindingCode> codes;
    for (int i = 0; i <= static_cast<int>(kLastCode); ++i)
        codes.push_back(static_cast<FindingCode>(i));
    return codes;
}

} // namespace

void TestFinding::everyCodeKeepsItsStableText_data()
{
    QTest::addColumn<FindingCode>("code");
    QTest::addColumn<QString>("text");
    const std::vector<std::pair<FindingCode, const char*>> rows = {
        {FindingCode::MovedDuringRest, "moved-during-rest"}, {FindingCode::Saturated, "saturation"},
        {FindingCode::ShortRest, "short-rest-window"}, {FindingCode::DroppedSamples, "dropped-samples"},
        {FindingCode::BelowResolution, "below-resolution"}, {FindingCode::NotRefined, "refinement-failed"},
        {FindingCode::LargeTiltChange, "large-tilt-change"}, {FindingCode::Truncated, "truncated-by-end-of-data"},
        {FindingCode::ButtonWindow, "button-window"}, {FindingCode::LowPassSkipped, "low-pass-skipped"},
        {FindingCode::PressTooShort, "press-too-short"}, {FindingCode::GyroSaturated, "gyro-saturated"},
        {FindingCode::GyroStuck, "gyro-stuck"}, {FindingCode::TimeGap, "time-gap"},
        {FindingCode::NoPoses, "no-poses"}, {FindingCode::UnsupportedModel, "unsupported-model"},
        {FindingCode::InvalidPose, "invalid-pose"}, {FindingCode::MissingPose, "missing-pose"},
        {FindingCode::TooFewPoses, "too-few-poses"}, {FindingCode::PoorlyConditioned, "poorly-conditioned"},
        {FindingCode::DidNotConverge, "did-not-converge"}, {FindingCode::PoseNotStill, "pose-not-still"},
        {FindingCode::AxisInverted, "axis-inverted"}, {FindingCode::ImplausibleScale, "implausible-scale"},
        {FindingCode::ResidualTooLarge, "residual-too-large"}, {FindingCode::PoseFarFromAxis, "pose-far-from-axis"},
        {FindingCode::LowRedundancy, "low-redundancy"}, {FindingCode::DuplicatePose, "duplicate-pose"},
        {FindingCode::DetectionWarning, "detection-warning"}, {FindingCode::TooFewSamples, "too-few-samples"},
        {FindingCode::NonFiniteSample, "non-finite-sample"}, {FindingCode::UnknownSampleRate, "unknown-sample-rate"},
        {FindingCode::NoisyRest, "noisy-rest"}, {FindingCode::PivotTooFewSamples, "pivot-too-few-samples"},
        {FindingCode::PivotSingleAxis, "pivot-single-axis"}, {FindingCode::PivotSweepTooSmall, "pivot-sweep-too-small"},
        {FindingCode::PivotNoGyro, "pivot-no-gyro"}, {FindingCode::PivotPartialCalibration, "pivot-partial-calibration"},
        {FindingCode::FirDesignRefused, "fir-design-refused"},
        {FindingCode::GyroAlignmentNotFitted, "gyro-alignment-not-fitted"},
        {FindingCode::ClosedWalkNotAFoot, "closed-walk-not-a-foot"}, {FindingCode::ClosedWalkTooShort, "closed-walk-too-short"},
        {FindingCode::ClosedWalkImplausible, "closed-walk-implausible"},
    };
    QCOMPARE(rows.size(), allCodes().size());
    for (const auto& [code, text] : rows)
        QTest::newRow(text) << code << QString::fromLatin1(text);
}

void TestFinding::everyCodeKeepsItsStableText()
{
    QFETCH(FindingCode, code);
    QFETCH(QString, text);
    QCOMPARE(QString::fromLatin1(accelnav::dsp::toString(code)), text);
    const std::optional<FindingCode> parsed = accelnav::dsp::findingCodeFromString(text.toStdString());
    QVERIFY(parsed);
    QVERIFY(*parsed == code);
}

void TestFinding::textsAreUniqueAndSafeInCsvAndJson()
{
    // The CSV joins codes with ';' inside one field and the JSON writes them unescaped.
    std::set<std::string> seen;
    for (FindingCode code : allCodes()) {
        const std::string text = accelnav::dsp::toString(code);
        QVERIFY2(text != "unknown", text.c_str());
        QVERIFY2(seen.insert(text).second, text.c_str());
        for (char c : text)
            QVERIFY2((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-', text.c_str());
    }
}

void TestFinding::aStrokeSaysEachCodeOnce()
{
    std::vector<Finding> findings;
    accelnav::dsp::addFindingOnce(findings, FindingCode::Saturated, "first");
    accelnav::dsp::addFindingOnce(findings, FindingCode::ShortRest, "rest");
    accelnav::dsp::addFindingOnce(findings, FindingCode::Saturated, "second");
    QCOMPARE(findings.size(), std::size_t{2});
    QCOMPARE(findings[0].message, std::string("first"));
    QVERIFY(accelnav::dsp::hasFinding(findings, FindingCode::ShortRest));
    QVERIFY(!accelnav::dsp::hasFinding(findings, FindingCode::Truncated));
}

void TestFinding::codesJoinInOrder()
{
    const std::vector<Finding> findings = {{FindingCode::NotRefined, "a", {}}, {FindingCode::ButtonWindow, "b", {}}};
    QCOMPARE(accelnav::dsp::joinedCodes(findings, ","), std::string("refinement-failed,button-window"));
    QCOMPARE(accelnav::dsp::joinedCodes({}, ";"), std::string());
    QCOMPARE(accelnav::dsp::fixedText(2.0 / 3.0, 2), std::string("0.67"));
}

void TestFinding::anUnknownTextHasNoCode()
{
    QVERIFY(!accelnav::dsp::findingCodeFromString("unknown"));
    QVERIFY(!accelnav::dsp::findingCodeFromString("Saturation"));
    QVERIFY(!accelnav::dsp::findingCodeFromString(""));
}

QTEST_APPLESS_MAIN(TestFinding)
#include "tst_finding.moc"
