// engine/continuation_state: the state a chain hands its next point, through its bytes.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "continuation_state.hpp"

namespace granudamp {
namespace {

TEST(ContinuationState, BytesRoundTripExactlyAndRejectDamage) {
  ContinuationState s;
  s.position = {1.0, 2.0, 3.0};
  s.velocity = {-1.5, 0.25, 1e-300};
  s.angularVelocity = {7.0, 8.0, 9.0};
  s.cavityPosition = 1.0 / 3.0;
  s.cavityVelocity = -2.0 / 7.0;
  std::vector<unsigned char> bytes = s.toBytes();
  const ContinuationState back = ContinuationState::fromBytes(bytes);
  EXPECT_EQ(back.position, s.position);
  EXPECT_EQ(back.velocity, s.velocity);
  EXPECT_EQ(back.angularVelocity, s.angularVelocity);
  EXPECT_EQ(back.cavityPosition, s.cavityPosition);
  EXPECT_EQ(back.cavityVelocity, s.cavityVelocity);
  bytes.pop_back();
  EXPECT_THROW(ContinuationState::fromBytes(bytes), std::invalid_argument);
  EXPECT_THROW(ContinuationState::fromBytes(std::vector<unsigned char>(40, 0)),
               std::invalid_argument);
}

// One mode keeps format 1 (12 header bytes, the cavity's 2 doubles, the particles'); several
// modes add their count and q, q' (format 2), read back exactly, a damaged count refused.
TEST(ContinuationState, ModesRoundTripAndOneModeKeepsItsFormat) {
  ContinuationState s;
  s.position = {1.0, 2.0, 3.0};
  s.velocity = {0.0, 0.5, 0.0};
  s.angularVelocity = {0.0, 0.0, 1.0};
  EXPECT_EQ(s.toBytes().size(), 12u + 8u * (2 + 9));
  EXPECT_EQ(s.toBytes()[4], 1);  // the version, little-endian
  s.modePosition = {1e-3, -2e-4};
  s.modeVelocity = {0.1, 1.0 / 3.0};
  std::vector<unsigned char> bytes = s.toBytes();
  EXPECT_EQ(bytes[4], 2);
  const ContinuationState back = ContinuationState::fromBytes(bytes);
  EXPECT_EQ(back.modePosition, s.modePosition);
  EXPECT_EQ(back.modeVelocity, s.modeVelocity);
  EXPECT_EQ(back.position, s.position);
  bytes[12 + 8 * 11] = 7;  // more modes than kMaxModes
  EXPECT_THROW(ContinuationState::fromBytes(bytes), std::invalid_argument);
}

}  // namespace
}  // namespace granudamp
