#include "dsp/rest_levels.h"

#include "dsp/rotation.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace accelnav::dsp {

namespace {

/// Least squares of the rows (one per rest sample, three axes at once) with an optional
/// ridge on the last unknown; the residual sum of squares over all axes in rss.
template <int N>
Eigen::Matrix<double, N, 3> solveRows(const Eigen::Matrix<double, N, N>& normal, const Eigen::Matrix<double, N, 3>& rhs,
                                      double yy, double& rss)
{
    const Eigen::Matrix<double, N, 3> solution = normal.ldlt().solve(rhs);
    // Σ|y − Xβ|² = Σ|y|² − 2 tr(βᵀXᵀy) + tr(βᵀXᵀXβ)
    rss = std::max(0.0, yy - 2.0 * (solution.transpose() * rhs).trace()
                            + (solution.transpose() * normal * solution).trace());
    return solution;
}

} // namespace

RestLevels fitRestLevels(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG, IndexRange restBefore,
                         IndexRange restAfter, double t1S, double t2S, const RestLevelSettings& settings)
{
    RestLevels levels;
    levels.t1S = t1S;
    levels.t2S = t2S;
    if (restBefore.empty() && restAfter.empty())
        return levels;
    if (restBefore.empty() || restAfter.empty()) {
        // One side only: its mean stands for both, and no turn can be seen.
        const Vec3 mean = meanOver(accelBodyG, restBefore.empty() ? restAfter : restBefore);
        levels.beforeG = mean;
        levels.afterG = mean;
        return levels;
    }
    // Two models of the still reading, both fitted to all rest samples (the design is
    // the same for the three axes, so one solve serves them all):
    //   line:   a = L + s·(t − t1)                        (drift only)
    //   levels: a = L_before + s·(t − t1) before the stroke,
    //           a = L_after + s·(t − t2) after it         (drift and a turn)
    // With a coarse quantiser and little noise a single rest cannot date a drift (one
    // flip of the reading looks like a steep one), while both rests together can; so
    // the levels model earns its extra unknowns only where the data ask for them,
    // judged by the Bayesian information criterion, and the two are blended by it.
    Eigen::Matrix2d lineNormal = Eigen::Matrix2d::Zero();
    Eigen::Matrix<double, 2, 3> lineRhs = Eigen::Matrix<double, 2, 3>::Zero();
    Eigen::Matrix3d levelNormal = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d levelRhs = Eigen::Matrix3d::Zero();
    double yy = 0.0;
    std::size_t count = 0;
    auto accumulate = [&](IndexRange range, int level, double edgeS) {
        for (std::size_t k = range.begin; k < range.end; ++k) {
            const Eigen::Vector2d lineRow(1.0, tS[k] - t1S);
            lineNormal += lineRow * lineRow.transpose();
            lineRhs += lineRow * accelBodyG[k].transpose();
            Eigen::Vector3d row = Eigen::Vector3d::Zero();
            row[level] = 1.0;
            row[2] = tS[k] - edgeS;
            levelNormal += row * row.transpose();
            levelRhs += row * accelBodyG[k].transpose();
            yy += accelBodyG[k].squaredNorm();
            ++count;
        }
    };
    accumulate(restBefore, 0, t1S);
    accumulate(restAfter, 1, t2S);
    if (settings.driftPriorGPerS > 0.0) {
        const double ratio = settings.noisePriorG / settings.driftPriorGPerS;
        levelNormal(2, 2) += ratio * ratio;
    }
    double lineRss = 0.0;
    double levelRss = 0.0;
    const Eigen::Matrix<double, 2, 3> line = solveRows<2>(lineNormal, lineRhs, yy, lineRss);
    const Eigen::Matrix3d twoLevels = solveRows<3>(levelNormal, levelRhs, yy, levelRss);

    RestLevels lineModel = levels;
    lineModel.beforeG = line.row(0).transpose();
    lineModel.driftGPerS = line.row(1).transpose();
    lineModel.afterG = lineModel.beforeG + (t2S - t1S) * lineModel.driftGPerS;
    RestLevels levelModel = levels;
    levelModel.beforeG = twoLevels.row(0).transpose();
    levelModel.afterG = twoLevels.row(1).transpose();
    levelModel.driftGPerS = twoLevels.row(2).transpose();

    // ΔBIC = N·ln(RSS_line / RSS_levels) − k·ln N for the k = 3 extra unknowns; the
    // weight of the levels model is its posterior probability against the line.
    const double samples = 3.0 * static_cast<double>(count);
    const double floorRss = 1e-12 * samples;
    const double cost = settings.complexityPerUnknown > 0.0 ? settings.complexityPerUnknown : std::log(samples);
    const double deltaBic = samples * std::log((lineRss + floorRss) / (levelRss + floorRss)) - 3.0 * cost;
    const double levelWeight = settings.compareWithLine
        ? 1.0 / (1.0 + std::exp(-std::clamp(deltaBic / 2.0, -50.0, 50.0))) : 1.0;
    levels.beforeG = levelWeight * levelModel.beforeG + (1.0 - levelWeight) * lineModel.beforeG;
    levels.afterG = levelWeight * levelModel.afterG + (1.0 - levelWeight) * lineModel.afterG;
    levels.driftGPerS = levelWeight * levelModel.driftGPerS + (1.0 - levelWeight) * lineModel.driftGPerS;
    levels.levelsWeight = levelWeight;
    return levels;
}

void turnShare(const std::vector<double>& tS, IndexRange motion, IndexRange found, const std::vector<double>& progress,
               double linearWeight, std::vector<double>& share)
{
    const std::size_t n = tS.size();
    share.assign(n, 0.0);
    if (motion.empty())
        return;
    IndexRange ramp = found.empty() ? motion : found;
    ramp.end = std::min(ramp.end, n);
    if (ramp.empty())
        ramp = motion;
    const double t1 = tS[ramp.begin];
    const double t2 = tS[ramp.end - 1];
    const double spanS = t2 - t1;
    const bool haveProgress = progress.size() == motion.size();
    const double weight = haveProgress ? std::clamp(linearWeight, 0.0, 1.0) : 1.0;
    for (std::size_t k = 0; k < n; ++k) {
        if (k >= motion.end) {
            share[k] = 1.0;
        } else if (k >= motion.begin) {
            const double linear = spanS > 0.0 ? std::clamp((tS[k] - t1) / spanS, 0.0, 1.0) : 1.0;
            const double alongMotion = haveProgress ? progress[k - motion.begin] : linear;
            share[k] = weight * linear + (1.0 - weight) * alongMotion;
        }
    }
}

void progressAlong(const std::vector<Vec3>& positionM, std::vector<double>& progress)
{
    progress.assign(positionM.size(), 0.0);
    if (positionM.empty())
        return;
    const Vec3 end = positionM.back() - positionM.front();
    const double end2 = end.squaredNorm();
    double reached = 0.0;
    for (std::size_t k = 0; k < positionM.size(); ++k) {
        const double along = end2 > 0.0 ? (positionM[k] - positionM.front()).dot(end) / end2 : 1.0;
        reached = std::max(reached, std::clamp(along, 0.0, 1.0));
        progress[k] = reached;
    }
    progress.back() = 1.0;
}

void removeRestLevels(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG, const RestLevels& levels,
                      const std::vector<double>& share, double gravityMs2, std::vector<Vec3>& accelNavMs2,
                      std::vector<Tilt>* tilt, IndexRange range)
{
    const std::size_t n = accelBodyG.size();
    accelNavMs2.assign(n, Vec3::Zero());
    if (tilt)
        tilt->resize(n);
    for (std::size_t k = range.begin; k < std::min(n, range.end); ++k) {
        // before the stroke share = 0 (the level before), after it 1 (the level after).
        const Vec3 gravityG = stillReadingG(levels, tS[k], share[k]);
        accelNavMs2[k] = gravityMs2 * (bodyToNavFromGravity(gravityG) * (accelBodyG[k] - gravityG));
        if (tilt)
            (*tilt)[k] = tiltFromGravity(gravityG);
    }
}

} // namespace accelnav::dsp
