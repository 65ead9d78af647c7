// Scripted sessions: the samples a perfect recording of a SimulatedHand would hold. The sample
// session scenarios/falcon/pull-spike-session.csv is pull_spike_hand() through this.
#pragma once

#include <string>

#include "io/falcon/falcon_log.h"
#include "io/falcon/falcon_simulated.h"

namespace gs::falcon {

// Samples every 1 / rate_hz seconds from 0 to `seconds`, mode from the mode button's presses.
FalconLog scripted_session(const SimulatedHand& hand, double seconds, double rate_hz,
                           int mode_button);

// The whole log as text, as FalconLogWriter writes it.
std::string format_log(const FalconLog& log);

}  // namespace gs::falcon
