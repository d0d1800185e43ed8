/**
 * @file ParticleAOTimer.h
 * @brief Wall-clock milliseconds (steady clock) for stage timings; no GL involved.
 * A header of ParticleAO::Filters for other modules (installed): Filters/Parallel times its
 * stages with it.
 */
#ifndef ParticleAOTimer_h
#define ParticleAOTimer_h

#include "particleaoFiltersModule.h" // For export macro

namespace particleao
{
/// Milliseconds since a fixed, arbitrary point (std::chrono::steady_clock).
PARTICLEAOFILTERS_EXPORT double NowMs();
}

#endif
