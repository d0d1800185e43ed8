/**
 * @file ParticleAOTimer.h
 * @brief Wall-clock milliseconds (steady clock) for stage timings; no GL involved.
 */
#ifndef ParticleAOTimer_h
#define ParticleAOTimer_h

namespace particleao
{
/// Milliseconds since a fixed, arbitrary point (std::chrono::steady_clock).
double NowMs();
}

#endif
