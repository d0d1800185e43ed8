// Exclusive scan of 1,024-value blocks in shared memory (Blelloch: up-sweep, then down-sweep),
// PARTICLEAO_LOCAL_SIZE (512) invocations per block, two values each. Block b's total goes to sums[b] when uWriteSums != 0,
// so a second level can scan the block totals. Values past uCount read as 0 and are not written.
layout(std430, binding = 0) buffer Values { uint values[]; };
layout(std430, binding = 1) writeonly buffer Sums { uint sums[]; };

uniform uint uCount;
uniform uint uWriteSums;

shared uint block[2u * PARTICLEAO_LOCAL_SIZE];

void main()
{
  uint groupIndex = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  uint base = groupIndex * 1024u;
  uint t = gl_LocalInvocationID.x;
  uint a = base + 2u * t;
  block[2u * t] = a < uCount ? values[a] : 0u;
  block[2u * t + 1u] = a + 1u < uCount ? values[a + 1u] : 0u;

  // Up-sweep: build partial sums in a balanced tree.
  uint offset = 1u;
  for (uint d = 512u; d > 0u; d >>= 1u)
  {
    barrier();
    if (t < d)
    {
      uint ai = offset * (2u * t + 1u) - 1u;
      uint bi = offset * (2u * t + 2u) - 1u;
      block[bi] += block[ai];
    }
    offset <<= 1u;
  }
  barrier();
  if (t == 0u)
  {
    if (uWriteSums != 0u && base < uCount)
    {
      sums[groupIndex] = block[1023];
    }
    block[1023] = 0u;
  }
  // Down-sweep: push the sums back down, turning them into exclusive prefixes.
  for (uint d = 1u; d < 1024u; d <<= 1u)
  {
    offset >>= 1u;
    barrier();
    if (t < d)
    {
      uint ai = offset * (2u * t + 1u) - 1u;
      uint bi = offset * (2u * t + 2u) - 1u;
      uint left = block[ai];
      block[ai] = block[bi];
      block[bi] += left;
    }
  }
  barrier();
  if (a < uCount)
  {
    values[a] = block[2u * t];
  }
  if (a + 1u < uCount)
  {
    values[a + 1u] = block[2u * t + 1u];
  }
}
