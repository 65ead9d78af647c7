// Prints the sample session (scenarios/falcon/pull-spike-session.csv) on stdout.
#include <cstdio>

#include "io/falcon/falcon_session.h"

int main() {
  using namespace gs::falcon;
  const FalconLog log = scripted_session(pull_spike_hand(), kPullSpikeSessionSeconds, 250, 1);
  std::fputs(format_log(log).c_str(), stdout);
  return 0;
}
