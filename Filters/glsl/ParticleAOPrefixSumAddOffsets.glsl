// Second half of a multi-block scan: add each block's scanned offset to its 1,024 values.
layout(std430, binding = 0) buffer Values { uint values[]; };
layout(std430, binding = 1) readonly buffer Offsets { uint offsets[]; };

uniform uint uCount;

void main()
{
  uint i = ParticleAOLinearIndex();
  if (i < uCount)
  {
    values[i] += offsets[i / 1024u];
  }
}
