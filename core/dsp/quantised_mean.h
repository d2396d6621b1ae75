#pragma once

// Means of readings seen through a quantiser (the ZSTAR3's 1/64 g steps): the plain mean
// of readings whose noise is below a step is biased towards the nearest level, so the
// still-pose detector and the wizard's pose capture take the maximum-likelihood mean of
// a Gaussian read through the quantiser instead. Plain C++, no Qt.

#include <vector>

namespace accelnav::dsp {

/// Mean of readings quantised to `step`, freed of the quantiser's bias: when the noise is
/// smaller than a step (the ZSTAR3's 4 mg against 15.6 mg) the plain mean is off by up to
/// ≈ step/π·exp(−2π²σ²/step²), over 1 mg; the maximum-likelihood mean of a Gaussian seen
/// through the quantiser is not. `noiseSigma` (raw units) is the noise before quantisation,
/// ≤ 0 to estimate it from these readings alone. Returns the plain mean when the readings
/// are not on the grid of `step` or the noise is a step or more (the bias is then negligible).
[[nodiscard]] double unquantisedMean(const std::vector<double>& values, double step, double noiseSigma = 0.0);

/// Noise σ before quantisation shared by several windows of readings (maximum likelihood,
/// each window its own mean), raw units; 0 when no window is quantised below a step of noise.
[[nodiscard]] double quantisedNoiseSigma(const std::vector<std::vector<double>>& windows, double step);

} // namespace accelnav::dsp
