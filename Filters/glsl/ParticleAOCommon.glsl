// Shared by every ParticleAO compute shader (prepended after the #version line and the
// PARTICLEAO_LOCAL_SIZE define, which ComputeProgram::Build sets from C++).
layout(local_size_x = PARTICLEAO_LOCAL_SIZE) in;

// Linear invocation index for dispatches that spill past 65,535 groups into y
// (see ComputeProgram::DispatchLinear).
uint ParticleAOLinearIndex()
{
  uint groupsX = gl_NumWorkGroups.x;
  uint group = gl_WorkGroupID.y * groupsX + gl_WorkGroupID.x;
  return group * PARTICLEAO_LOCAL_SIZE + gl_LocalInvocationID.x;
}

// Cell of a position relative to the grid origin: floor(p * invCellSize), clamped to the grid.
// The CPU reference (ParticleAOHashGridLayout.h) computes the same float products.
ivec3 ParticleAOCellOf(vec3 relative, vec3 invCellSize, ivec3 dims)
{
  return clamp(ivec3(floor(relative * invCellSize)), ivec3(0), dims - ivec3(1));
}

uint ParticleAOCellIndex(ivec3 cell, ivec3 dims)
{
  return uint(cell.x) + uint(dims.x) * (uint(cell.y) + uint(dims.y) * uint(cell.z));
}
