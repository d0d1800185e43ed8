// Spatial hash: each particle's cell, and its slot there (the cell counter's value before this
// particle's atomic increment). One invocation per particle.
layout(std430, binding = 0) readonly buffer Particles { vec4 particles[]; }; // xyz rel. origin, r
layout(std430, binding = 1) buffer CellCounts { uint cellCounts[]; };
layout(std430, binding = 2) writeonly buffer CellOf { uint cellOf[]; };
layout(std430, binding = 3) writeonly buffer SlotOf { uint slotOf[]; };

uniform uint uCount;
uniform vec3 uInvCellSize;
uniform ivec3 uDims;

void main()
{
  uint i = ParticleAOLinearIndex();
  if (i >= uCount)
  {
    return;
  }
  uint cell = ParticleAOCellIndex(ParticleAOCellOf(particles[i].xyz, uInvCellSize, uDims), uDims);
  cellOf[i] = cell;
  slotOf[i] = atomicAdd(cellCounts[cell], 1u);
}
