// d(v) = min(1, accumulated coverage), in place. uFixedPoint 1: the buffer holds a gather's
// fixed-point sums (ParticleAOFixedPoint.glsl); 0: a scatter's float sums (their bits).
layout(std430, binding = 0) buffer Density { uint density[]; };

uniform uint uCount;
uniform int uFixedPoint;

void main()
{
  uint v = ParticleAOLinearIndex();
  if (v < uCount)
  {
    float d = uFixedPoint != 0 ? paoFixedToDensity(density[v]) : min(uintBitsToFloat(density[v]), 1.0);
    density[v] = floatBitsToUint(d);
  }
}
