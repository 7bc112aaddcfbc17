#pragma once
// A firmware config like config/servos.yaml, written out by hand so the firmware tests
// need nothing from src/.

#include <cstdint>

#include "firmware_sim/firmware_config.h"
#include "firmware_sim/protocol.h"

namespace mexi::fw::test {

inline FirmwareConfig MexiLikeConfig() {
  FirmwareConfig c;
  c.channel_count = 15;
  for (std::uint8_t ch = 0; ch < 15; ++ch) c.channels[ch] = {4000, 8000, 6000};  // 1000..2000 us
  c.channels[1] = {5200, 6800, 6000};                                            // neck_tilt 1300..1700 us
  // lower lip corner (13) minus upper (11), both direction +1: (p13-h) - (p11-h) <= 300 qus
  c.coupled_limit_count = 1;
  c.coupled_limits[0] = {13, 1, 11, -1, 300};
  c.watchdog_timeout_us = 0;  // tests that want it switch it on
  c.home_speed = 10;
  return c;
}

}  // namespace mexi::fw::test
