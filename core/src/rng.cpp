#include "cganrrt/core/rng.hpp"

namespace cganrrt::core {
namespace {
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

void Rng::reseed(std::uint64_t seed) {
  std::uint64_t state = seed;
  for (auto& s : s_) s = splitmix64(state);
}

Rng Rng::for_stream(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t state = seed ^ 0x5851f42d4c957f2dULL;
  const std::uint64_t a = splitmix64(state);
  state = index + 0x2545f4914f6cdd1dULL;
  const std::uint64_t b = splitmix64(state);
  return Rng(a ^ (b * 0xd1342543de82ef95ULL));
}

}  // namespace cganrrt::core
