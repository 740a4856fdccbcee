// The node's loop: work posted from other threads and long jobs off the loop.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/node.hpp"

namespace aras::runtime {
namespace {

NodeOptions test_options() {
  NodeOptions options = load_node_options(ConfigNode::from_string("", "(test)"), "loop_test");
  options.clock = ClockMode::kWall;
  return options;
}

TEST(NodeLoop, PostedTasksRunOnTheSpinThread) {
  Node node(test_options());
  std::thread::id spin_thread;
  std::thread::id task_thread;
  node.every(0.01, [&] { spin_thread = std::this_thread::get_id(); });
  std::thread other([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    node.post([&] {
      task_thread = std::this_thread::get_id();
      node.request_stop();
    });
  });
  EXPECT_EQ(node.spin(), 0);
  other.join();
  EXPECT_EQ(task_thread, std::this_thread::get_id());
  EXPECT_EQ(spin_thread, std::this_thread::get_id());
}

TEST(NodeLoop, AJobRunsOffTheLoopWhileTimersKeepTicking) {
  Node node(test_options());
  int ticks = 0;
  int ticks_during_job = -1;
  std::thread::id job_thread;
  std::thread::id done_thread;
  bool second_refused = false;
  node.every(0.01, [&] {
    ++ticks;
    if (ticks == 1) {
      ASSERT_TRUE(node.start_job(
          [&] {
            job_thread = std::this_thread::get_id();
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
          },
          [&] {
            done_thread = std::this_thread::get_id();
            ticks_during_job = ticks - 1;
            node.request_stop();
          }));
      second_refused = !node.start_job([] {}, [] {});
    }
  });
  EXPECT_EQ(node.spin(), 0);
  EXPECT_TRUE(second_refused);
  EXPECT_NE(job_thread, std::this_thread::get_id());
  EXPECT_EQ(done_thread, std::this_thread::get_id());
  // 200 ms of job at 100 Hz: the loop went on (a behaviour, not a rate: any load passes).
  EXPECT_GE(ticks_during_job, 2);
  EXPECT_FALSE(node.job_running());
}

// A job that throws does not take the worker thread (and the process) down: spin() rethrows it
// on the loop's thread, where the node's error handling reports it.
TEST(NodeLoop, AJobsExceptionEndsSpinOnTheLoopThread) {
  Node node(test_options());
  bool started = false;
  node.every(0.01, [&] {
    if (!started) {
      started = true;
      node.start_job([] { throw std::runtime_error("solver exploded"); }, [] {});
    }
  });
  try {
    node.spin();
    ADD_FAILURE() << "spin() returned";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "solver exploded");
  }
  EXPECT_FALSE(node.job_running());
}

TEST(NodeLoop, AKeyedTopicsWriterOwnsOneInstanceAndSendsNoOther) {
  Node node(test_options());
  EXPECT_THROW(node.advertise(aras::bus::kWarning), NodeError);
  aras::msg::Warning sample;
  sample.function(aras::msg::ARAS_FUNCTION_CURVE_WARNING);
  auto& writer = node.advertise(aras::bus::kWarning, sample);
  EXPECT_TRUE(writer.publish(sample));
  sample.function(aras::msg::ARAS_FUNCTION_SPEED_ALERT);
  EXPECT_FALSE(writer.publish(sample)) << "readers would refuse it";
  EXPECT_EQ(writer.last_sequence_number(), 1u);
}

}  // namespace
}  // namespace aras::runtime
