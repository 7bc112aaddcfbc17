#include "hardware/servo_bus.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "hardware/test_calibration.h"

namespace mexi {
namespace {

GTEST_TEST(ServoBusTest, LifecycleGatesWrites) {
  ServoBusOptions options;
  options.backend = ServoBackend::kMock;
  auto dut = MakeServoBus(test::MexiCalibration(), options);
  ServoStates states;
  EXPECT_EQ(dut->state(), BusState::kUnconfigured);
  EXPECT_EQ(dut->Write(0.0, ServoCommands{}), BusStatus::kNotConfigured);
  EXPECT_EQ(dut->Read(0.0, &states), BusStatus::kNotConfigured);
  EXPECT_EQ(dut->Activate(0.0), BusStatus::kNotConfigured);
  ASSERT_EQ(dut->Configure(), BusStatus::kOk);
  EXPECT_EQ(dut->state(), BusState::kInactive);
  EXPECT_EQ(dut->Write(0.0, ServoCommands{}), BusStatus::kNotActive);
  EXPECT_EQ(dut->Read(0.0, &states), BusStatus::kOk);
  ASSERT_EQ(dut->Activate(0.0), BusStatus::kOk);
  EXPECT_EQ(dut->state(), BusState::kActive);
  EXPECT_EQ(dut->Write(0.0, ServoCommands{}), BusStatus::kOk);
  ASSERT_EQ(dut->Deactivate(1.0), BusStatus::kOk);
  EXPECT_EQ(dut->Write(1.0, ServoCommands{}), BusStatus::kNotActive);
  EXPECT_STREQ(ToString(BusStatus::kDisconnected), "disconnected");
}

GTEST_TEST(ServoBusTest, FactoryPicksBackendByName) {
  ServoBusOptions options;
  for (const char* name : {"sim", "serial", "mock"}) {
    const std::optional<ServoBackend> backend = ParseServoBackend(name);
    ASSERT_TRUE(backend.has_value()) << name;
    EXPECT_EQ(ToString(*backend), name);
    options.backend = *backend;
    EXPECT_EQ(MakeServoBus(test::MexiCalibration(), options)->backend(), name);
  }
  EXPECT_FALSE(ParseServoBackend("maestro").has_value());
  EXPECT_FALSE(ParseServoBackend("Sim").has_value());
}

}  // namespace
}  // namespace mexi
