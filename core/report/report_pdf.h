#pragma once

// The report as a PDF for people (Qt's PDF writer, QtGui without widgets): a title page
// with the data set and the calibration, the Table 4.3 and 4.2 comparison of every
// configuration with the seed's printed and per-stroke figures, Figures 4.10 and 4.11 of
// each configuration, and the Appendix A table of the best one. Texts follow the
// translator installed in the application, numbers the locale given.

#include "io/file_error.h"
#include "report/experiment_report.h"

#include <QLocale>

class QImage;

#include <optional>
#include <string>

namespace accelnav::report {

/// Writes the PDF. Needs a QGuiApplication for its fonts; when there is no application
/// at all, one is made for the call on the offscreen platform (accelnav-cli has none).
[[nodiscard]] std::optional<io::FileError> writeReportPdf(const ExperimentReport& report, const std::string& path,
                                                          const QLocale& locale = QLocale::c());

/// Paints one page (0-based) of the PDF into an image at the PDF's 300 dpi, for a preview
/// or a test; false for a page the report does not have.
[[nodiscard]] bool renderReportPage(const ExperimentReport& report, int page, QImage& image,
                                    const QLocale& locale = QLocale::c());

/// The pages writeReportPdf writes: title, comparison, one figure page per configuration
/// with strokes, then the Appendix A table of the best configuration.
[[nodiscard]] int reportPdfPageCount(const ExperimentReport& report);

} // namespace accelnav::report
