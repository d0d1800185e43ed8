// Order-independent sums of coverages in [0, 1], shared by the gather shader and its CPU
// reference (ParticleAOGLSLShim.h). A coverage becomes an integer count of 2^-30 (rounded to
// nearest, ties to even: exact for every float >= 2^-7); counts add with saturation at 2^32 - 1.
// Saturating addition of non-negative integers gives min(2^32 - 1, the exact total) in any
// order, and the total is only used through min(1, total): the clamped density has the same bits
// however the particles are ordered, split over passes, threads or MPI ranks.
// Resolution: 9.3e-10 per particle and voxel, below float's 6e-8 at density 1.

uint paoToFixed(float coverage)
{
  return uint(roundEven(coverage * 1073741824.0f));
}

uint paoAddFixed(uint sum, uint value)
{
  return sum > 0xFFFFFFFFu - value ? 0xFFFFFFFFu : sum + value;
}

// `copies` identical values added at once (a merged duplicate sphere): the same as adding
// `value` `copies` times, min(2^32 - 1, sum + copies * value).
uint paoAddFixedTimes(uint sum, uint value, uint copies)
{
  if (value == 0u)
  {
    return sum;
  }
  return copies > 0xFFFFFFFFu / value ? 0xFFFFFFFFu : paoAddFixed(sum, copies * value);
}

// min(1, sum * 2^-30) as a float.
float paoFixedToDensity(uint sum)
{
  return sum >= 1073741824u ? 1.0f : float(sum) * (1.0f / 1073741824.0f);
}
