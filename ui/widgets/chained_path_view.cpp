#include "ui/widgets/chained_path_view.h"

#include "dsp/inertial/strapdown.h"
#include "ui/widgets/plot_refresher.h"
#include "ui/widgets/plot_style.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>

#include <algorithm>

namespace accelnav::ui {

namespace {

constexpr double kMToCm = 100.0;
constexpr double kMinSpanCm = 4.0;
constexpr int kMaxNumbers = 200;   ///< numbered ends drawn; a longer chain numbers its newest
constexpr std::size_t kMaxPathPointsPerStroke = 60;   ///< a stroke's drawn path, thinned to this many points

const QColor kPathColour(0x1f, 0x77, 0xb4);
const QColor kTipColour(0xd6, 0x27, 0x28);

} // namespace

/// One projection of the chain: the path, the numbered ends, the reference and the tip with
/// its 1σ ellipse, in the plane of two navigation axes (`across` to the right, `up` upwards).
class ChainedPathView::PathPlot {
public:
    PathPlot(QWidget* parent, const QString& title, Eigen::Index across, Eigen::Index up, const QString& upLabel)
        : m_plot(new QCustomPlot(parent))
        , m_across(across)
        , m_up(up)
    {
        setupPlanView(*m_plot, title);
        m_plot->yAxis->setLabel(upLabel);
        m_plot->setMinimumSize(160, 160);
        m_path = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
        m_path->setPen(QPen(kPathColour, 2.5));
        m_path->setName(ChainedPathView::tr("strokes"));
        m_ends = m_plot->addGraph();
        m_ends->setLineStyle(QCPGraph::lsNone);
        m_ends->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, kPathColour, 6));
        m_ends->removeFromLegend();
        m_reference = m_plot->addGraph();
        m_reference->setLineStyle(QCPGraph::lsNone);
        m_reference->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QPen(QColor(0x2c, 0xa0, 0x2c), 2.0), Qt::NoBrush, 14));
        m_reference->setName(ChainedPathView::tr("reference"));
        m_reference->addData(0.0, 0.0);
        m_tip = m_plot->addGraph();
        m_tip->setLineStyle(QCPGraph::lsNone);
        m_tip->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(kTipColour.darker(140), 1.5), kTipColour, 12));
        m_tip->setName(ChainedPathView::tr("tip ± 1σ"));
    }

    [[nodiscard]] QCustomPlot* plot() const { return m_plot; }

    void clear()
    {
        m_path->data()->clear();
        m_path->addData(0.0, 0.0, 0.0);
        m_ends->data()->clear();
        m_plot->clearItems();   // the numbers and the ellipse
        m_ellipse = new QCPItemEllipse(m_plot);
        m_ellipse->setPen(QPen(QColor(kTipColour.red(), kTipColour.green(), kTipColour.blue(), 200), 1.5, Qt::DashLine));
        m_ellipse->setBrush(QColor(kTipColour.red(), kTipColour.green(), kTipColour.blue(), 35));
        m_ellipse->setVisible(false);
    }

    void addStroke(const std::vector<dsp::Vec3>& pathCm, const dsp::Vec3& endCm, int number)
    {
        for (const dsp::Vec3& point : pathCm) {
            const QPointF q = project(point);
            m_path->addData(static_cast<double>(m_path->dataCount()), q.x(), q.y());
        }
        const QPointF p = project(endCm);
        m_path->addData(static_cast<double>(m_path->dataCount()), p.x(), p.y());
        m_ends->addData(p.x(), p.y());
        auto* text = new QCPItemText(m_plot);
        text->setObjectName(QStringLiteral("strokeNumber"));
        text->position->setCoords(p);
        text->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
        text->setPadding(QMargins(3, 0, 0, 2));
        text->setText(QString::number(number));
        // Only the newest keep their number: a long session stays readable and bounded.
        const QList<QCPItemText*> numbers = numberItems();
        for (int i = 0; i + kMaxNumbers < numbers.size(); ++i)
            m_plot->removeItem(numbers[i]);
    }

    void showTip(const dsp::Vec3& tipCm, const dsp::Vec3& sigmaCm)
    {
        m_tipCm = project(tipCm);
        m_sigmaCm = QPointF(sigmaCm[m_across], sigmaCm[m_up]);
        m_tip->data()->clear();
        m_tip->addData(m_tipCm.x(), m_tipCm.y());
        m_ellipse->topLeft->setCoords(m_tipCm.x() - m_sigmaCm.x(), m_tipCm.y() + m_sigmaCm.y());
        m_ellipse->bottomRight->setCoords(m_tipCm.x() + m_sigmaCm.x(), m_tipCm.y() - m_sigmaCm.y());
        m_ellipse->setVisible(m_sigmaCm.x() > 0.0 || m_sigmaCm.y() > 0.0);
    }

    /// The reference, every stroke end and the tip's ellipse, in this view's plane.
    [[nodiscard]] QRectF bounds() const
    {
        double x0 = std::min(0.0, m_tipCm.x() - m_sigmaCm.x());
        double x1 = std::max(0.0, m_tipCm.x() + m_sigmaCm.x());
        double y0 = std::min(0.0, m_tipCm.y() - m_sigmaCm.y());
        double y1 = std::max(0.0, m_tipCm.y() + m_sigmaCm.y());
        for (auto it = m_path->data()->constBegin(); it != m_path->data()->constEnd(); ++it) {
            x0 = std::min(x0, it->key);
            x1 = std::max(x1, it->key);
            y0 = std::min(y0, it->value);
            y1 = std::max(y1, it->value);
        }
        return QRectF(QPointF(x0, y0), QPointF(x1, y1));
    }

    void showAt(const QPointF& centreCm, double cmPerPixel) { m_fitted = showAtScale(*m_plot, centreCm, cmPerPixel); }
    [[nodiscard]] bool needsRefit() const { return ui::needsRefit(*m_plot, m_fitted); }

    [[nodiscard]] QStringList numberLabels() const
    {
        QStringList labels;
        for (const QCPItemText* t : numberItems())
            labels.append(t->text());
        return labels;
    }

private:
    [[nodiscard]] QPointF project(const dsp::Vec3& cm) const { return QPointF(cm[m_across], cm[m_up]); }

    [[nodiscard]] QList<QCPItemText*> numberItems() const
    {
        QList<QCPItemText*> numbers;
        for (int i = 0; i < m_plot->itemCount(); ++i)
            if (auto* t = qobject_cast<QCPItemText*>(m_plot->item(i)))
                numbers.append(t);
        return numbers;
    }

    QCustomPlot* m_plot;
    Eigen::Index m_across;
    Eigen::Index m_up;
    QCPCurve* m_path = nullptr;
    QCPGraph* m_ends = nullptr;
    QCPGraph* m_reference = nullptr;
    QCPGraph* m_tip = nullptr;
    QCPItemEllipse* m_ellipse = nullptr;
    QPointF m_tipCm;
    QPointF m_sigmaCm;
    QSize m_fitted;
};

ChainedPathView::ChainedPathView(PlotRefresher* refresher, QWidget* parent)
    : QWidget(parent)
    , m_refresher(refresher)
    , m_readout(new QLabel(this))
{
    m_views[0] = std::make_unique<PathPlot>(this, tr("Top view (Pnx against Pny)"), 0, 1,
                                            QCoreApplication::translate("accelnav::ui::TrajectoryView", "Pny (cm)"));
    m_views[1] = std::make_unique<PathPlot>(this, tr("Side view (Pnx against Pnz)"), 0, 2, tr("Pnz (cm)"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_readout);
    auto* views = new QHBoxLayout;
    views->setSpacing(4);
    for (const auto& view : m_views) {
        views->addWidget(view->plot(), 1);
        connect(view->plot(), &QCustomPlot::beforeReplot, this, &ChainedPathView::fit);
        connect(view->plot(), &QCustomPlot::afterLayout, this, &ChainedPathView::checkLayout);
    }
    layout->addLayout(views, 1);
    m_readout->setObjectName(QStringLiteral("tipReadout"));
    m_readout->setWordWrap(true);
    QFont big = m_readout->font();
    big.setPointSizeF(big.pointSizeF() * 1.25);
    big.setBold(true);
    m_readout->setFont(big);
    setMinimumSize(340, 240);
    clear();
}

ChainedPathView::~ChainedPathView() = default;

QString ChainedPathView::tipText(const acquisition::TipPose& pose)
{
    const QLocale locale;
    auto cm = [&locale](double m) { return locale.toString(m * kMToCm, 'f', 2); };
    QString text = tr("Tip x %1  y %2  z %3 cm · %4 ± %5 cm from the reference")
                       .arg(cm(pose.positionM.x()), cm(pose.positionM.y()), cm(pose.positionM.z()),
                            cm(pose.distanceFromReferenceM), cm(pose.distanceSigmaM));
    if (pose.orientation)
        text += QStringLiteral(" · ") + tr("heading %1°").arg(locale.toString(dsp::inertial::headingDeg(*pose.orientation), 'f', 1));
    else
        text += QStringLiteral(" · ") + tr("heading not observed (accelerometer only)");
    if (pose.provisional)
        text += tr(" (stroke in progress)");
    return text;
}

QCustomPlot* ChainedPathView::plot(Projection projection) const
{
    return m_views[projection == Projection::Top ? 0 : 1]->plot();
}

void ChainedPathView::clear()
{
    m_strokes = 0;
    for (const auto& view : m_views)
        view->clear();
    showTip(acquisition::TipPose{});
}

void ChainedPathView::addStroke(const dsp::ChainedStroke& chained, const std::vector<dsp::Vec3>& pathM)
{
    if (chained.chainedBeforeReference)
        return;
    ++m_strokes;
    // The tip's own path, thinned (a long session stays bounded), placed at the stroke's start.
    std::vector<dsp::Vec3> pathCm;
    const std::size_t step = std::max<std::size_t>(1, (pathM.size() + kMaxPathPointsPerStroke - 1) / kMaxPathPointsPerStroke);
    for (std::size_t k = 0; k < pathM.size(); k += step)
        pathCm.push_back((chained.startPositionM + pathM[k]) * kMToCm);
    for (const auto& view : m_views)
        view->addStroke(pathCm, chained.positionM * kMToCm, chained.number);
    changed();
}

void ChainedPathView::showTip(const acquisition::TipPose& pose)
{
    m_tipCm = pose.positionM * kMToCm;
    m_tipSigmaCm = pose.positionSigmaM * kMToCm;
    for (const auto& view : m_views)
        view->showTip(m_tipCm, m_tipSigmaCm);
    m_readout->setText(tipText(pose) + QStringLiteral(" · ") + tr("%n stroke(s) since the reference", nullptr, m_strokes));
    changed();
}

QStringList ChainedPathView::numberLabels(Projection projection) const
{
    return m_views[projection == Projection::Top ? 0 : 1]->numberLabels();
}

QPointF ChainedPathView::centimetresPerPixel(Projection projection) const
{
    const QCustomPlot* p = plot(projection);
    const QSize rect = p->axisRect()->rect().size();
    if (rect.isEmpty())
        return {};
    return QPointF(p->xAxis->range().size() / rect.width(), p->yAxis->range().size() / rect.height());
}

QString ChainedPathView::readoutText() const
{
    return m_readout->text();
}

void ChainedPathView::fit()
{
    // One scale for both views: the coarser of what each needs, so a centimetre is the same
    // length in the top and the side view and a height compares with a sideways distance.
    double cmPerPixel = 0.0;
    std::array<QRectF, 2> bounds;
    for (std::size_t k = 0; k < m_views.size(); ++k) {
        bounds[k] = m_views[k]->bounds();
        cmPerPixel = std::max(cmPerPixel, centimetresPerPixelToShow(bounds[k], axisRectSize(*m_views[k]->plot()), kMinSpanCm));
    }
    for (std::size_t k = 0; k < m_views.size(); ++k)
        m_views[k]->showAt(bounds[k].center(), cmPerPixel);
}

void ChainedPathView::checkLayout()
{
    // A view laid out anew changes the common scale: both are redrawn at it.
    const bool refit = std::any_of(m_views.begin(), m_views.end(), [](const auto& view) { return view->needsRefit(); });
    if (!refit)
        return;
    for (const auto& view : m_views)
        view->plot()->replot(QCustomPlot::rpQueuedReplot);
}

void ChainedPathView::changed()
{
    for (const auto& view : m_views)
        PlotRefresher::requestReplot(m_refresher, view->plot());
}

} // namespace accelnav::ui
