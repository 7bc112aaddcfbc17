#pragma once
// The default spdlog logger's output while a CapturedLog lives, for tests of what is logged
// (and how often). Room is reserved up front and no time stamp is written, so that logging
// into it allocates nothing (the no-allocation tests arm a counting operator new around it).

#include <spdlog/details/null_mutex.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <memory>
#include <string>

namespace mexi::testing {

class CapturedLog {
 public:
  CapturedLog() : previous_(spdlog::default_logger()), sink_(std::make_shared<StringSink>()) {
    auto logger = std::make_shared<spdlog::logger>("captured", sink_);
    logger->set_pattern("%l: %v");
    spdlog::set_default_logger(logger);
  }
  ~CapturedLog() { spdlog::set_default_logger(previous_); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;

  const std::string& text() const { return sink_->text; }
  int lines() const { return static_cast<int>(std::count(text().begin(), text().end(), '\n')); }

 private:
  struct StringSink final : spdlog::sinks::base_sink<spdlog::details::null_mutex> {
    StringSink() { text.reserve(1 << 16); }
    void sink_it_(const spdlog::details::log_msg& msg) override {
      spdlog::memory_buf_t formatted;
      formatter_->format(msg, formatted);
      text.append(formatted.data(), formatted.size());
    }
    void flush_() override {}
    std::string text;
  };
  std::shared_ptr<spdlog::logger> previous_;
  std::shared_ptr<StringSink> sink_;
};

}  // namespace mexi::testing
