#pragma once

// Small tools the checks share: a deterministic generator seeded by the input itself (so a
// crash reproduces from the saved input alone, and libFuzzer's mutations also move the read
// splits and the random settings), and the splitting of bytes into reads.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace accelnav::fuzz {

/// FNV-1a of the input: the seed of everything random a check does.
[[nodiscard]] inline std::uint64_t inputHash(std::span<const std::uint8_t> input)
{
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const std::uint8_t byte : input) {
        hash ^= byte;
        hash *= 0x100000001b3ULL;
    }
    return hash;
}

/// splitmix64: tiny, fast and good enough to choose splits and settings.
class SplitMix final {
public:
    explicit SplitMix(std::uint64_t seed)
        : m_state(seed)
    {
    }

    [[nodiscard]] std::uint64_t next()
    {
        std::uint64_t z = (m_state += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    /// Uniform in [low, high] (inclusive).
    [[nodiscard]] std::size_t between(std::size_t low, std::size_t high)
    {
        return low + static_cast<std::size_t>(next() % (static_cast<std::uint64_t>(high - low) + 1));
    }
    [[nodiscard]] bool chance(unsigned percent) { return next() % 100 < percent; }
    /// Uniform in [low, high).
    [[nodiscard]] double uniform(double low, double high)
    {
        return low + (high - low) * static_cast<double>(next() >> 11) * 0x1.0p-53;
    }

private:
    std::uint64_t m_state;
};

/// Read sizes that cover `total` bytes: mostly small (1–`maxChunk`), sometimes a single byte,
/// so frame and line boundaries fall everywhere.
[[nodiscard]] inline std::vector<std::size_t> readSplits(std::size_t total, SplitMix& rng, std::size_t maxChunk)
{
    std::vector<std::size_t> sizes;
    std::size_t done = 0;
    while (done < total) {
        const std::size_t size = rng.chance(20) ? 1 : rng.between(1, maxChunk);
        const std::size_t taken = size < total - done ? size : total - done;
        sizes.push_back(taken);
        done += taken;
    }
    return sizes;
}

/// Bit-exact equality of doubles (NaN equal to itself), for comparing two decodes of the same bytes.
[[nodiscard]] inline bool sameBits(double a, double b)
{
    return a == b || (std::isnan(a) && std::isnan(b));
}

/// The bytes as text, for the readers that take strings.
[[nodiscard]] inline std::string asString(std::span<const std::uint8_t> input)
{
    return std::string(reinterpret_cast<const char*>(input.data()), input.size());
}

} // namespace accelnav::fuzz
