#include "continuation_state.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "world.hpp"

namespace granudamp {

namespace {

constexpr std::uint32_t kStateMagic = 0x53434447;  // "GDCS"
// Version 1: one mode. Version 2 adds the modes' count and their q, then q' after the
// particles (a state of one mode is still written as version 1).
constexpr std::uint32_t kStateVersion = 1, kModesVersion = 2;

}  // namespace

void applyContinuation(const ContinuationState& state, ParticleStore& particles) {
  const int n = particles.size();
  if (state.position.size() != static_cast<std::size_t>(3 * n)) {
    throw std::invalid_argument("continuation state holds " +
                                std::to_string(state.position.size() / 3) +
                                " particles, the scene " + std::to_string(n));
  }
  for (int i = 0; i < n; ++i) {
    const std::size_t at = 3 * static_cast<std::size_t>(particles.id[i]);
    for (int a = 0; a < 3; ++a) {
      particles.position(a, i) = state.position[at + a];
      particles.velocity(a, i) = state.velocity[at + a];
      particles.angularVelocity(a, i) = state.angularVelocity[at + a];
    }
  }
}

ContinuationState captureContinuation(const World& world) {
  const ParticleStore& p = world.particles();
  const std::size_t n = static_cast<std::size_t>(p.size());
  ContinuationState s;
  s.position.resize(3 * n);
  s.velocity.resize(3 * n);
  s.angularVelocity.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t at = 3 * static_cast<std::size_t>(p.id[i]);
    const int col = static_cast<int>(i);
    for (int a = 0; a < 3; ++a) {
      s.position[at + a] = p.position(a, col) - (a == 0 ? world.cavityPosition() : 0.0);
      s.velocity[at + a] = p.velocity(a, col);
      s.angularVelocity[at + a] = p.angularVelocity(a, col);
    }
  }
  s.cavityPosition = world.cavityPosition();
  s.cavityVelocity = world.cavityVelocity();
  const PrimarySystem& primary = world.scene().primary;
  if (!primary.moreModes.empty()) {
    const PrimaryState& state = world.primary();
    const auto modes = static_cast<std::ptrdiff_t>(modeCount(primary));
    s.modePosition.assign(state.modePosition.begin(), state.modePosition.begin() + modes);
    s.modeVelocity.assign(state.modeVelocity.begin(), state.modeVelocity.begin() + modes);
  }
  return s;
}

std::vector<unsigned char> ContinuationState::toBytes() const {
  const std::uint32_t modes = static_cast<std::uint32_t>(modePosition.size());
  const std::uint32_t header[3] = {kStateMagic, modes > 0 ? kModesVersion : kStateVersion,
                                   static_cast<std::uint32_t>(position.size() / 3)};
  const std::size_t modeBytes = modes > 0 ? sizeof modes + sizeof(double) * 2 * modes : 0;
  std::vector<unsigned char> bytes(sizeof header + sizeof(double) * (2 + 3 * position.size()) +
                                   modeBytes);
  unsigned char* out = bytes.data();
  const auto put = [&out](const void* data, std::size_t size) {
    std::memcpy(out, data, size);
    out += size;
  };
  put(header, sizeof header);
  const double cavity[2] = {cavityPosition, cavityVelocity};
  put(cavity, sizeof cavity);
  for (const std::vector<double>* v : {&position, &velocity, &angularVelocity}) {
    put(v->data(), sizeof(double) * v->size());
  }
  if (modes > 0) {
    put(&modes, sizeof modes);
    put(modePosition.data(), sizeof(double) * modes);
    put(modeVelocity.data(), sizeof(double) * modes);
  }
  return bytes;
}

ContinuationState ContinuationState::fromBytes(std::span<const unsigned char> bytes) {
  std::uint32_t header[3];
  if (bytes.size() < sizeof header) throw std::invalid_argument("continuation state truncated");
  std::memcpy(header, bytes.data(), sizeof header);
  if (header[0] != kStateMagic || (header[1] != kStateVersion && header[1] != kModesVersion)) {
    throw std::invalid_argument("not a continuation state of this version");
  }
  const std::size_t values = 3 * static_cast<std::size_t>(header[2]);
  const std::size_t particleBytes = sizeof header + sizeof(double) * (2 + 3 * values);
  std::uint32_t modes = 0;
  if (header[1] == kModesVersion && bytes.size() >= particleBytes + sizeof modes) {
    std::memcpy(&modes, bytes.data() + particleBytes, sizeof modes);
  }
  const bool modesFit = header[1] == kStateVersion ||
                        (modes > 0 && modes <= static_cast<std::uint32_t>(kMaxModes));
  const std::size_t modeBytes =
      header[1] == kModesVersion ? sizeof modes + sizeof(double) * 2 * modes : 0;
  if (!modesFit || bytes.size() != particleBytes + modeBytes) {
    throw std::invalid_argument("continuation state truncated");
  }
  const unsigned char* in = bytes.data() + sizeof header;
  const auto take = [&in](void* data, std::size_t size) {
    std::memcpy(data, in, size);
    in += size;
  };
  ContinuationState s;
  double cavity[2];
  take(cavity, sizeof cavity);
  s.cavityPosition = cavity[0];
  s.cavityVelocity = cavity[1];
  for (std::vector<double>* v : {&s.position, &s.velocity, &s.angularVelocity}) {
    v->resize(values);
    take(v->data(), sizeof(double) * values);
  }
  if (modes > 0) {
    take(&modes, sizeof modes);
    for (std::vector<double>* v : {&s.modePosition, &s.modeVelocity}) {
      v->resize(modes);
      take(v->data(), sizeof(double) * modes);
    }
  }
  return s;
}

}  // namespace granudamp
