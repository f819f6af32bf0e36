// console_capture.cpp -- a console_bridge OutputHandler that collects urdfdom's messages.
#include "console_capture.hpp"

#include <console_bridge/console.h>

#include <mutex>

namespace cxb {

namespace {

std::mutex capture_mutex;

class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string &text, console_bridge::LogLevel level, const char *,
           int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    if (!collected.empty()) collected += '\n';
    collected += text;
  }
  std::string collected;
};

}  // namespace

struct ConsoleCapture::State {
  std::lock_guard<std::mutex> lock{capture_mutex};
  CollectingHandler handler;
  console_bridge::LogLevel previous_level = console_bridge::getLogLevel();
};

ConsoleCapture::ConsoleCapture() : state_(new State) {
  console_bridge::useOutputHandler(&state_->handler);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
}

ConsoleCapture::~ConsoleCapture() {
  console_bridge::restorePreviousOutputHandler();
  console_bridge::setLogLevel(state_->previous_level);
  delete state_;
}

std::string ConsoleCapture::text() const { return state_->handler.collected; }

}  // namespace cxb
