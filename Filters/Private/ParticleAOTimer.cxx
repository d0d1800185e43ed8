#include "ParticleAOTimer.h"

#include <chrono>

namespace particleao
{
double NowMs()
{
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double, std::milli>(clock::now().time_since_epoch()).count();
}
}
