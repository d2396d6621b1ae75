// The JSON readers' promises on any document (core/io/calibration_file.h,
// core/io/ground_truth_file.h, docs/formats.md §3, §4): a refusal is a typed error naming the file, with
// the line and byte offset for a syntax error and the field's path ("poses[2].std_mg") for
// a wrong field; what is accepted passes validation and survives a write/read round trip
// byte for byte, so a file the console saves is always one it can open again.

#include "fuzz_checks.h"
#include "fuzz_support.h"

#include "io/calibration_file.h"
#include "io/ground_truth_file.h"

#include <QByteArray>

#include <string>

namespace accelnav::fuzz {

namespace {

using io::FileError;
using io::FileErrorKind;

/// Syntax problems have a place in the text; every other refusal names the field in quotes.
void checkRefusal(const FileError& problem, const std::string& name, std::size_t size, FuzzVerdict& verdict)
{
    const std::string text = problem.toString();
    verdict.report = text;
    if (problem.file != name)
        verdict.violate("'" + text + "' does not name the file");
    if (problem.reason.empty())
        verdict.violate("a refusal without a reason");
    if (problem.isWarning())
        verdict.violate("a refusal marked as a warning");
    const bool syntax = problem.kind == FileErrorKind::InvalidJson || problem.kind == FileErrorKind::BinaryData;
    if (syntax) {
        if (problem.line < 1 || problem.byteOffset < 0 || problem.byteOffset > static_cast<std::int64_t>(size))
            verdict.violate("syntax error '" + text + "' without a line and byte offset in the file (line "
                            + std::to_string(problem.line) + ", byte " + std::to_string(problem.byteOffset) + " of "
                            + std::to_string(size) + ")");
    } else if (problem.kind != FileErrorKind::EmptyFile && problem.reason.find('"') == std::string::npos
               && problem.kind != FileErrorKind::WrongFormat && problem.kind != FileErrorKind::UnsupportedVersion) {
        verdict.violate("'" + text + "' (" + io::toString(problem.kind) + ") names no field");
    }
}

} // namespace

FuzzVerdict checkCalibrationFile(std::span<const std::uint8_t> input)
{
    FuzzVerdict verdict;
    const std::string name = "fuzz-calibration.json";
    const QByteArray bytes(reinterpret_cast<const char*>(input.data()), static_cast<qsizetype>(input.size()));
    dsp::Calibration calibration;
    calibration.device = "unchanged";
    if (const std::optional<FileError> problem = io::parseCalibration(bytes, name, calibration)) {
        checkRefusal(*problem, name, input.size(), verdict);
        verdict.expect(calibration.device == "unchanged", "a refused calibration changed the output");
        return verdict;
    }
    verdict.accepted = 1;
    if (const std::optional<FileError> problem = io::validateCalibration(calibration, name))
        verdict.violate("accepted, then refused by validateCalibration: " + problem->toString());

    // What was read must be written, and what is written must read back to the same text.
    QByteArray first;
    if (const std::optional<FileError> problem = io::calibrationToJson(calibration, first, name)) {
        verdict.violate("accepted but cannot be written: " + problem->toString());
        return verdict;
    }
    dsp::Calibration again;
    if (const std::optional<FileError> problem = io::parseCalibration(first, name, again)) {
        verdict.violate("the written calibration is refused: " + problem->toString());
        return verdict;
    }
    QByteArray second;
    if (const std::optional<FileError> problem = io::calibrationToJson(again, second, name)) {
        verdict.violate("the re-read calibration cannot be written: " + problem->toString());
        return verdict;
    }
    if (first != second)
        verdict.violate("a write/read round trip changed the calibration");
    verdict.expect(again.biasG == calibration.biasG && again.scale == calibration.scale
                       && again.model == calibration.model && again.poses.size() == calibration.poses.size(),
                   "a write/read round trip changed the model's numbers");
    if (calibration.model == dsp::CalibrationModel::Full)
        verdict.expect(again.matrix == calibration.matrix, "a write/read round trip changed the matrix");
    return verdict;
}

FuzzVerdict checkGroundTruthFile(std::span<const std::uint8_t> input)
{
    FuzzVerdict verdict;
    const std::string name = "fuzz-ground-truth.json";
    const QByteArray bytes(reinterpret_cast<const char*>(input.data()), static_cast<qsizetype>(input.size()));
    io::GroundTruth truth;
    truth.seed = 424242;
    if (const std::optional<FileError> problem = io::parseGroundTruth(bytes, name, truth)) {
        checkRefusal(*problem, name, input.size(), verdict);
        verdict.expect(truth.seed == 424242, "a refused ground truth changed the output");
        return verdict;
    }
    verdict.accepted = truth.strokes.size();
    QByteArray first;
    if (const std::optional<FileError> problem = io::groundTruthToJson(truth, first, name)) {
        verdict.violate("accepted but cannot be written: " + problem->toString());
        return verdict;
    }
    io::GroundTruth again;
    if (const std::optional<FileError> problem = io::parseGroundTruth(first, name, again)) {
        verdict.violate("the written ground truth is refused: " + problem->toString());
        return verdict;
    }
    QByteArray second;
    if (const std::optional<FileError> problem = io::groundTruthToJson(again, second, name)) {
        verdict.violate("the re-read ground truth cannot be written: " + problem->toString());
        return verdict;
    }
    if (first != second)
        verdict.violate("a write/read round trip changed the ground truth");
    verdict.expect(again.seed == truth.seed && again.strokes.size() == truth.strokes.size(),
                   "a write/read round trip changed the seed or the strokes");
    return verdict;
}

} // namespace accelnav::fuzz
