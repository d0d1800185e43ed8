// After a scatter: d(v) = min(1, accumulated coverage), in place (float bits).
layout(std430, binding = 0) buffer Density { float density[]; };

uniform uint uCount;

void main()
{
  uint v = ParticleAOLinearIndex();
  if (v < uCount)
  {
    density[v] = min(density[v], 1.0);
  }
}
