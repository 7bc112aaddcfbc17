#include "firmware_sim/emulated_board.h"

namespace mexi::fw {

EmulatedBoard::EmulatedBoard(const FirmwareConfig& config, std::uint32_t baud) : firmware_(config), uart_(baud) {}

void EmulatedBoard::Reset(std::uint64_t now_us) {
  firmware_.Reset(now_us);
  uart_.to_device.Clear();
  uart_.to_host.Clear();
}

std::size_t EmulatedBoard::HostWrite(std::uint64_t now_us, const std::uint8_t* data, std::size_t n) {
  const std::size_t accepted = uart_.to_device.Write(now_us, data, n);
  if (accepted < n) firmware_.ReportRxOverflow();
  return accepted;
}

void EmulatedBoard::AdvanceTo(std::uint64_t now_us) {
  std::uint8_t byte = 0;
  std::uint64_t arrival_us = 0;
  while (uart_.to_device.Pop(now_us, &byte, &arrival_us)) {
    firmware_.ReceiveByte(byte, arrival_us);
    std::uint8_t reply[ServoFirmware::kTxCapacity];
    const std::size_t n = firmware_.ReadTx(reply, sizeof(reply));
    if (n > 0) uart_.to_host.Write(arrival_us, reply, n);
  }
  firmware_.AdvanceTo(now_us);
}

std::size_t EmulatedBoard::HostRead(std::uint64_t now_us, std::uint8_t* out, std::size_t max) {
  std::size_t n = 0;
  while (n < max && uart_.to_host.Pop(now_us, &out[n], nullptr)) ++n;
  return n;
}

}  // namespace mexi::fw
