#pragma once
// The firmware behind its UART: what a host sees when it talks to the board over a wire
// at a given baud rate. Everything runs in the time the caller passes in.

#include <cstddef>
#include <cstdint>

#include "firmware_sim/firmware_config.h"
#include "firmware_sim/servo_firmware.h"
#include "firmware_sim/virtual_uart.h"

namespace mexi::fw {

class EmulatedBoard {
 public:
  EmulatedBoard(const FirmwareConfig& config, std::uint32_t baud);

  /// Power-on at now_us; the wire is emptied.
  void Reset(std::uint64_t now_us);

  /// The host sends bytes at now_us; returns how many the wire took. Bytes beyond the
  /// wire's capacity (SerialLine::kCapacity in flight) are dropped and set the firmware's
  /// RX-buffer-full error bit.
  std::size_t HostWrite(std::uint64_t now_us, const std::uint8_t* data, std::size_t n);

  /// Delivers every byte that has arrived by now_us (in arrival order, each at its
  /// arrival time), sends the replies back, and runs the firmware up to now_us.
  void AdvanceTo(std::uint64_t now_us);

  /// Reply bytes that have reached the host by now_us (call AdvanceTo first).
  std::size_t HostRead(std::uint64_t now_us, std::uint8_t* out, std::size_t max);

  ServoFirmware& firmware() { return firmware_; }
  const ServoFirmware& firmware() const { return firmware_; }
  const VirtualUart& uart() const { return uart_; }

 private:
  ServoFirmware firmware_;
  VirtualUart uart_;
};

}  // namespace mexi::fw
