#pragma once
// Wire-level facts of the Pololu Maestro compact protocol and MEXI's LED extension,
// shared by the firmware (parser) and the host (encoder). See docs/protocol.md.

#include <cstddef>
#include <cstdint>

namespace mexi::fw {

/// Channels a Maestro can have (Mini Maestro 24); MEXI uses 15.
inline constexpr std::size_t kMaxChannels = 24;
/// Eyebrow LED blocks (4 per brow); must equal mexi::kLedBlockCount (checked on the host).
inline constexpr std::size_t kLedBlocks = 8;
/// Coupled limits the firmware can hold.
inline constexpr std::size_t kMaxCoupledLimits = 8;

// compact protocol command bytes (MSB set); data bytes carry 7 bits each
inline constexpr std::uint8_t kCmdSetTarget = 0x84;           // ch, lo7, hi7
inline constexpr std::uint8_t kCmdSetSpeed = 0x87;            // ch, lo7, hi7
inline constexpr std::uint8_t kCmdSetAcceleration = 0x89;     // ch, lo7, hi7
inline constexpr std::uint8_t kCmdGetPosition = 0x90;         // ch -> lo8, hi8
inline constexpr std::uint8_t kCmdGetMovingState = 0x93;      // -> 0 | 1
inline constexpr std::uint8_t kCmdSetMultipleTargets = 0x9F;  // n, first_ch, (lo7, hi7) x n
inline constexpr std::uint8_t kCmdGetErrors = 0xA1;           // -> lo8, hi8 (read-and-clear)
inline constexpr std::uint8_t kCmdGoHome = 0xA2;
inline constexpr std::uint8_t kPololuStart = 0xAA;  // Pololu protocol start / baud detection
/// MEXI extension, unused by any Maestro: n, first_block, level7 x n.
inline constexpr std::uint8_t kCmdSetLedLevels = 0xC0;
/// Device number the Pololu protocol (0xAA, dev, cmd & 0x7F, ...) answers to (Maestro default).
inline constexpr std::uint8_t kDefaultDeviceNumber = 12;

// Get Errors bits, numbered as on a Maestro (user's guide §4.b)
inline constexpr std::uint16_t kErrSerialSignal = 1u << 0;   // framing (never set here)
inline constexpr std::uint16_t kErrSerialOverrun = 1u << 1;  // UART overrun (never set here)
inline constexpr std::uint16_t kErrSerialRxBufferFull = 1u << 2;
inline constexpr std::uint16_t kErrSerialCrc = 1u << 3;       // CRC disabled: never set
inline constexpr std::uint16_t kErrSerialProtocol = 1u << 4;  // malformed packet
inline constexpr std::uint16_t kErrSerialTimeout = 1u << 5;   // watchdog fired

// units
inline constexpr std::uint32_t kSpeedPeriodUs = 10000;  // speed: qus per 10 ms
inline constexpr std::uint32_t kAccelPeriodUs = 80000;  // accel: speed units per 80 ms
inline constexpr std::uint32_t kPwmPeriodUs = 20000;    // 50 Hz servo frames
inline constexpr std::uint16_t kMaxTargetQus = 0x3FFF;  // 14 bits

/// Splits a 14-bit value into the two 7-bit data bytes (low first).
constexpr std::uint8_t Lo7(std::uint16_t v) { return static_cast<std::uint8_t>(v & 0x7F); }
constexpr std::uint8_t Hi7(std::uint16_t v) { return static_cast<std::uint8_t>((v >> 7) & 0x7F); }
constexpr std::uint16_t Join7(std::uint8_t lo, std::uint8_t hi) {
  return static_cast<std::uint16_t>((lo & 0x7F) | ((hi & 0x7F) << 7));
}

/// LED levels travel as 7 bits: 0..255 -> 0..127 on the wire, back to 0..255 (0 and 255 exact).
constexpr std::uint8_t LedLevelToWire(std::uint8_t level) { return level >> 1; }
constexpr std::uint8_t LedLevelFromWire(std::uint8_t v7) {
  return static_cast<std::uint8_t>(((v7 & 0x7F) << 1) | ((v7 & 0x7F) >> 6));
}

}  // namespace mexi::fw
