// Counting sort: particle i moves to cellStarts[cell(i)] + slot(i), carrying its id.
layout(std430, binding = 0) readonly buffer Particles { vec4 particles[]; };
layout(std430, binding = 1) readonly buffer CellStarts { uint cellStarts[]; };
layout(std430, binding = 2) readonly buffer CellOf { uint cellOf[]; };
layout(std430, binding = 3) readonly buffer SlotOf { uint slotOf[]; };
layout(std430, binding = 4) writeonly buffer SortedParticles { vec4 sortedParticles[]; };
layout(std430, binding = 5) writeonly buffer SortedIds { uint sortedIds[]; };

uniform uint uCount;

void main()
{
  uint i = ParticleAOLinearIndex();
  if (i >= uCount)
  {
    return;
  }
  uint dst = cellStarts[cellOf[i]] + slotOf[i];
  sortedParticles[dst] = particles[i];
  sortedIds[dst] = i;
}
