#include "report/experiment_report.h"

#include "dsp/statistics.h"

#include <algorithm>
#include <cmath>

namespace accelnav::report {

const char* toString(Unmatched::Kind kind)
{
    switch (kind) {
    case Unmatched::Kind::ExtraStroke: return "extra-stroke";
    case Unmatched::Kind::MissedStroke: return "missed-stroke";
    case Unmatched::Kind::NoStrokes: return "no-strokes";
    }
    return "extra-stroke";
}

int ExperimentReport::bestConfiguration() const
{
    int best = -1;
    for (std::size_t k = 0; k < configurations.size(); ++k) {
        const ConfigurationReport& c = configurations[k];
        if (c.isThesisAppendix() || c.statistics.strokes == 0)
            continue;
        // Strictly lower, so a tie goes to the configuration named first.
        if (best < 0 || c.statistics.rmsErrorCm < configurations[static_cast<std::size_t>(best)].statistics.rmsErrorCm)
            best = static_cast<int>(k);
    }
    return best;
}

std::vector<int> errorHistogram(const std::vector<StrokeRow>& rows, double binCm)
{
    std::vector<int> counts;
    for (const StrokeRow& row : rows) {
        const auto bin = static_cast<std::size_t>(std::floor(row.match.errorCm / binCm));
        if (bin >= counts.size())
            counts.resize(bin + 1, 0);
        ++counts[bin];
    }
    return counts;
}

void computeStatistics(ConfigurationReport& configuration, std::size_t truthCount, std::size_t resultCount)
{
    std::vector<dsp::StrokeMatch> matches;
    std::vector<double> durations, accelMeans, accelStds, distances;
    for (const StrokeRow& row : configuration.strokes) {
        matches.push_back(row.match);
        durations.push_back(row.durationS);
        accelMeans.push_back(row.accelMeanCmS2);
        accelStds.push_back(row.accelStdCmS2);
        distances.push_back(row.match.estimatedCm);
    }
    configuration.statistics = dsp::summarise(matches, truthCount, resultCount);
    configuration.averages.durationS = dsp::meanAndStd(durations).mean;
    configuration.averages.accelMeanCmS2 = dsp::meanAndStd(accelMeans).mean;
    configuration.averages.accelStdCmS2 = dsp::meanAndStd(accelStds).mean;
    configuration.averages.distanceCm = dsp::meanAndStd(distances).mean;
    configuration.histogram = errorHistogram(configuration.strokes);
}

std::vector<Configuration> defaultConfigurations()
{
    std::vector<Configuration> configurations;
    auto add = [&](dsp::Preset preset, std::optional<dsp::IntegratorKind> integrator) {
        dsp::PipelineChoice choice;
        choice.preset = preset;
        choice.integrator = integrator;
        configurations.push_back({choice.spec(), choice});
    };
    add(dsp::Preset::Improved, std::nullopt);
    add(dsp::Preset::Thesis, std::nullopt);
    for (dsp::IntegratorKind kind : {dsp::IntegratorKind::RunningSum, dsp::IntegratorKind::Trapezoid,
                                     dsp::IntegratorKind::Simpson13, dsp::IntegratorKind::Simpson38,
                                     dsp::IntegratorKind::Simpson38Printed})
        add(dsp::Preset::Thesis, kind);
    return configurations;
}

std::vector<Configuration> configurationsOf(const std::vector<dsp::PipelineChoice>& choices)
{
    std::vector<Configuration> configurations;
    for (const dsp::PipelineChoice& choice : choices) {
        // Named as written back, so "thesis,zvc=linear,integrator=trapezoid" and its
        // reordering are one configuration.
        Configuration c{choice.spec(), choice};
        const bool known = std::any_of(configurations.begin(), configurations.end(),
                                       [&](const Configuration& other) { return other.name == c.name; });
        if (!known)
            configurations.push_back(c);
    }
    return configurations;
}

std::optional<std::vector<Configuration>> parseConfigurations(const std::vector<std::string>& specs, std::string& error)
{
    std::vector<dsp::PipelineChoice> choices;
    for (const std::string& spec : specs) {
        std::string problem;
        const std::optional<dsp::PipelineChoice> choice = dsp::parsePipelineChoice(spec, problem);
        if (!choice) {
            error = "--config '" + spec + "': " + problem;
            return std::nullopt;
        }
        choices.push_back(*choice);
    }
    return configurationsOf(choices);
}

} // namespace accelnav::report
