// console_capture.hpp -- collecting what urdfdom logs through console_bridge during a call.
#ifndef CXB_CONSOLE_CAPTURE_HPP
#define CXB_CONSOLE_CAPTURE_HPP

#include <string>

namespace cxb {

// While alive, everything logged through console_bridge (by urdfdom) at warning
// level or above is collected instead of printed.  console_bridge's handler is
// process-wide, so captures are serialised: one at a time over all threads.
class ConsoleCapture {
 public:
  ConsoleCapture();
  ~ConsoleCapture();
  ConsoleCapture(const ConsoleCapture &) = delete;
  ConsoleCapture &operator=(const ConsoleCapture &) = delete;

  // The messages collected so far, one per line, errors and warnings alike.
  std::string text() const;

 private:
  struct State;
  State *state_;
};

}  // namespace cxb

#endif  // CXB_CONSOLE_CAPTURE_HPP
