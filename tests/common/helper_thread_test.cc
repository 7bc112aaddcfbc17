#include "common/helper_thread.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

namespace mexi {
namespace {

struct Counter {
  std::atomic<int> runs{0};
  std::thread::id ran_on;
};

void Count(void* arg) {
  auto* c = static_cast<Counter*>(arg);
  c->ran_on = std::this_thread::get_id();
  ++c->runs;
}

void Throw(void*) { throw std::runtime_error("job failed"); }

// runs until released, so that the test knows the job is still going
struct Gate {
  std::atomic<bool> open{false};
  std::atomic<int> runs{0};
};
void WaitAtGate(void* arg) {
  auto* g = static_cast<Gate*>(arg);
  while (!g->open.load()) std::this_thread::yield();
  ++g->runs;
}

TEST(HelperThreadTest, RunsEachPostedJobOnceOnItsOwnThread) {
  HelperThread helper;
  Counter c;
  for (int k = 0; k < 1000; ++k) {
    helper.Post(&Count, &c);
    helper.Wait();
    ASSERT_EQ(c.runs.load(), k + 1);
  }
  EXPECT_NE(c.ran_on, std::this_thread::get_id());
  helper.Wait();  // nothing posted: returns at once
  EXPECT_EQ(c.runs.load(), 1000);
}

TEST(HelperThreadTest, WaitRethrowsWhatTheJobThrewAndTheThreadGoesOn) {
  HelperThread helper;
  helper.Post(&Throw, nullptr);
  EXPECT_THROW(helper.Wait(), std::runtime_error);
  Counter c;
  helper.Post(&Count, &c);
  EXPECT_NO_THROW(helper.Wait());
  EXPECT_EQ(c.runs.load(), 1);
}

TEST(HelperThreadTest, ASecondPostBeforeWaitIsRefusedAndTheEndWaitsForTheJob) {
  Gate gate;
  {
    HelperThread helper;
    helper.Post(&WaitAtGate, &gate);
    EXPECT_THROW(helper.Post(&WaitAtGate, &gate), std::logic_error);
    gate.open = true;
  }  // the destructor waits for the posted job
  EXPECT_EQ(gate.runs.load(), 1);
}

}  // namespace
}  // namespace mexi
