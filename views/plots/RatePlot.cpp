#include "views/plots/RatePlot.h"

#include "views/plots/QCustomPlotHeader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace coalesce::views {
namespace {

constexpr std::array kMethods{RatePlot::Method::Threshold, RatePlot::Method::Mfpt};
const QColor kMethodColour(110, 110, 110); // the legend's method entries and the sweep lines

QString methodKey(RatePlot::Method method) {
    return method == RatePlot::Method::Threshold ? QStringLiteral("threshold")
                                                 : QStringLiteral("mfpt");
}

QString methodName(RatePlot::Method method) {
    return method == RatePlot::Method::Threshold ? RatePlot::tr("threshold method")
                                                 : RatePlot::tr("MFPT");
}

QCPScatterStyle markerOf(RatePlot::Method method, const QColor& colour) {
    return method == RatePlot::Method::Threshold
               ? QCPScatterStyle(QCPScatterStyle::ssDisc, colour, colour, 9)
               : QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(colour, 2.0), Qt::white, 9);
}

QCPItemText* noteIn(QCustomPlot& plot, QCPAxisRect& pane) {
    auto* note = new QCPItemText(&plot);
    note->setClipAxisRect(&pane);
    note->position->setAxisRect(&pane);
    note->position->setType(QCPItemPosition::ptAxisRectRatio);
    note->position->setCoords(0.5, 0.03);
    note->setPositionAlignment(Qt::AlignTop | Qt::AlignHCenter);
    note->setColor(QColor(150, 60, 0));
    return note;
}

} // namespace

RatePlot::Estimate RatePlot::estimateOf(const model::ClusterRun& run, Method method) {
    const model::Observables& o = run.observables();
    Estimate e;
    if (method == Method::Threshold) {
        e.rateUnit = QString::fromStdString(o.nucleationRate().unit);
        if (o.nucleationRate().found)
            e.rate = o.nucleationRate().rate;
        if (o.criticalSize().found)
            e.criticalSize = o.criticalSize().size;
    } else {
        e.rateUnit = QString::fromStdString(o.mfpt().unit);
        if (o.mfpt().found) {
            e.rate = o.mfpt().rate;
            e.criticalSize = o.mfpt().criticalSize;
        }
    }
    return e;
}

RatePlot::RatePlot(QWidget* parent)
    : ObservablesPlot(QStringLiteral("rate_and_critical_size"),
                      tr("Nucleation rate J and critical size n*"), parent) {
    QCustomPlot& p = plot();
    ratePane_ = p.axisRect();
    criticalSizePane_ = new QCPAxisRect(&p);
    // The two panes side by side where ObservablesPlot put the one, between title and legend.
    p.plotLayout()->take(ratePane_);
    auto* panes = new QCPLayoutGrid;
    p.plotLayout()->addElement(1, 0, panes);
    panes->addElement(0, 0, ratePane_);
    panes->addElement(0, 1, criticalSizePane_);
    p.legend->setWrap(4);
    for (QCPAxisRect* pane : {ratePane_, criticalSizePane_}) {
        styleAxes(*pane);
        for (QCPAxis* axis : pane->axes())
            axis->setLayer(QStringLiteral("axes"));
    }
    criticalSizePane_->axis(QCPAxis::atLeft)->setLabel(tr("n* (molecules)"));
    rateNote_ = noteIn(p, *ratePane_);
    criticalSizeNote_ = noteIn(p, *criticalSizePane_);
    rebuild();
}

double RatePlot::positionOf(std::size_t index) const {
    return sweep_ ? sweep_->values.at(index) : double(index + 1);
}

void RatePlot::labelHorizontalAxes() {
    for (QCPAxisRect* pane : {ratePane_, criticalSizePane_}) {
        QCPAxis* axis = pane->axis(QCPAxis::atBottom);
        if (sweep_) {
            axis->setTicker(QSharedPointer<QCPAxisTicker>::create());
            axis->setLabel(QString::fromStdString(sweep_->key) + tr(" (swept parameter)"));
            const auto [low, high] =
                std::minmax_element(sweep_->values.begin(), sweep_->values.end());
            const double margin = std::max(0.08 * (*high - *low), 1e-9 + 0.05 * std::abs(*high));
            axis->setRange(*low - margin, *high + margin);
        } else {
            auto ticker = QSharedPointer<QCPAxisTickerText>::create();
            for (std::size_t i = 0; i < runs().size(); ++i)
                ticker->addTick(positionOf(i), runs()[i].name);
            axis->setTicker(ticker);
            axis->setLabel(tr("run"));
            axis->setRange(0.5, double(std::max<std::size_t>(runs().size(), 1)) + 0.5);
        }
    }
}

void RatePlot::drawPane(QCPAxisRect& pane, QCPItemText& note, bool rates) {
    QCustomPlot& p = plot();
    QCPAxis* x = pane.axis(QCPAxis::atBottom);
    QCPAxis* y = pane.axis(QCPAxis::atLeft);
    std::vector<double> found;
    QStringList missing; // one line per method
    for (const Method method : kMethods) {
        std::vector<std::pair<double, double>> line; // (position, value) of the found points
        QStringList notFound;
        for (std::size_t i = 0; i < runs().size(); ++i) {
            const Estimate e = estimateOf(*runs()[i].run, method);
            const std::optional<double> value = rates ? e.rate : e.criticalSize;
            if (!value || (rates && *value <= 0.0)) {
                notFound << runs()[i].name;
                continue;
            }
            found.push_back(*value);
            line.emplace_back(positionOf(i), *value);
            QCPGraph* point = p.addGraph(x, y);
            point->setName(runs()[i].title);
            point->setLineStyle(QCPGraph::lsNone);
            point->setPen(QPen(runs()[i].colour));
            point->setScatterStyle(markerOf(method, runs()[i].colour));
            point->addData(positionOf(i), *value);
            point->removeFromLegend();
        }
        if (!notFound.isEmpty())
            missing << tr("%1 not found: %2").arg(methodName(method), notFound.join(", "));
        if (sweep_ && line.size() >= 2) {
            std::sort(line.begin(), line.end());
            QCPGraph* joined = p.addGraph(x, y);
            joined->setPen(QPen(kMethodColour, 1.0,
                                method == Method::Threshold ? Qt::SolidLine : Qt::DashLine));
            for (const auto& [position, value] : line)
                joined->addData(position, value);
            joined->setLayer(QStringLiteral("grid"));
            joined->removeFromLegend();
        }
    }
    const bool logarithmic = rates && !found.empty();
    y->setScaleType(logarithmic ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
    if (logarithmic) {
        y->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
        y->setNumberFormat(QStringLiteral("eb"));
        y->setNumberPrecision(0);
        // Two decades at least about the values: QCustomPlot's log ticker falls back to linear
        // ticks below 1.6.
        const auto [low, high] = std::minmax_element(found.begin(), found.end());
        const double middle = std::sqrt(*low * *high);
        const double half = std::max(std::sqrt(*high / *low) * 2.0, 10.0);
        y->setRange(middle / half, middle * half);
    } else {
        y->setTicker(QSharedPointer<QCPAxisTicker>::create());
        y->setNumberFormat(QStringLiteral("gb"));
        y->setNumberPrecision(6);
        const double high = found.empty() ? 1.0 : *std::max_element(found.begin(), found.end());
        y->setRange(0.0, high * 1.25);
    }
    note.setText(missing.join(QLatin1Char('\n')));
}

void RatePlot::rebuild() {
    QCustomPlot& p = plot();
    p.clearGraphs();
    std::vector<const model::ClusterRunInfo*> infos;
    for (const PlotRun& r : runs())
        infos.push_back(&r.run->info());
    sweep_ = findRunSweep(infos);
    labelHorizontalAxes();
    std::set<QString> units;
    for (const PlotRun& r : runs())
        for (const Method method : kMethods)
            if (const Estimate e = estimateOf(*r.run, method); !e.rateUnit.isEmpty())
                units.insert(e.rateUnit);
    ratePane_->axis(QCPAxis::atLeft)
        ->setLabel(units.size() == 1 ? tr("J (%1)").arg(*units.begin())
                   : units.empty()   ? tr("J")
                                     : tr("J (each run's unit)"));
    drawPane(*ratePane_, *rateNote_, true);
    drawPane(*criticalSizePane_, *criticalSizeNote_, false);
    // The legend: graphs without data, one per run by its colour, then the methods' markers.
    const auto addKey = [&](const QString& name, const QCPScatterStyle& marker) {
        QCPGraph* key =
            p.addGraph(ratePane_->axis(QCPAxis::atBottom), ratePane_->axis(QCPAxis::atLeft));
        key->setName(name);
        key->setLineStyle(QCPGraph::lsNone);
        key->setScatterStyle(marker);
    };
    for (const PlotRun& r : runs())
        addKey(r.title, QCPScatterStyle(QCPScatterStyle::ssSquare, r.colour, r.colour, 9));
    for (const Method method : kMethods)
        addKey(methodName(method), markerOf(method, kMethodColour));
    p.legend->setVisible(!runs().empty());
    p.replot(QCustomPlot::rpQueuedReplot);
}

PlotTable RatePlot::table() const {
    PlotTable table;
    table.header = {QStringLiteral("run"),         QStringLiteral("swept_parameter"),
                    QStringLiteral("swept_value"), QStringLiteral("method"),
                    QStringLiteral("J"),           QStringLiteral("J_unit"),
                    QStringLiteral("J_found"),     QStringLiteral("n_star"),
                    QStringLiteral("n_star_found")};
    const auto text = [](const std::optional<double>& value) {
        return value ? number(*value) : QString();
    };
    for (std::size_t i = 0; i < runs().size(); ++i)
        for (const Method method : kMethods) {
            const Estimate e = estimateOf(*runs()[i].run, method);
            table.rows.push_back(
                {runs()[i].name, sweep_ ? QString::fromStdString(sweep_->key) : QString(),
                 sweep_ ? number(sweep_->values[i]) : QString(), methodKey(method), text(e.rate),
                 e.rateUnit, e.rate ? QStringLiteral("true") : QStringLiteral("false"),
                 text(e.criticalSize),
                 e.criticalSize ? QStringLiteral("true") : QStringLiteral("false")});
        }
    return table;
}

} // namespace coalesce::views
