#include "io/falcon/falcon_session.h"

#include <cmath>

#include "io/falcon/falcon_driver.h"

namespace gs::falcon {

FalconLog scripted_session(const SimulatedHand& hand, double seconds, double rate_hz,
                           int mode_button) {
  FalconLog log;
  ModeToggle toggle(mode_button);
  const long long n = std::llround(seconds * rate_hz);
  for (long long i = 0; i <= n; ++i) {
    FalconSample s;
    s.time = static_cast<double>(i) / rate_hz;
    s.position = hand.position(s.time);
    s.buttons = hand.buttons(s.time);
    s.mode = toggle.update(s.buttons);
    log.samples.push_back(s);
  }
  return log;
}

std::string format_log(const FalconLog& log) {
  std::string text = std::string(kLogVersionLine) + "\n" +
                     (log.has_force ? kLogColumnsWithForce : kLogColumns) + "\n";
  for (const FalconSample& s : log.samples) text += format_sample(s, log.has_force) + "\n";
  return text;
}

}  // namespace gs::falcon
