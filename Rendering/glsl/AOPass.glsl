// The deferred AO pass: one invocation per pixel of the particles' G-buffer, so hidden
// particles cost nothing. Background pixels write (0, 0): no estimate.
void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  if (texCoord.x < -1.0)
  {
    discard; // never: keeps VTK's quad attribute alive (its VAO binds it)
  }
  vec4 position = texelFetch(uGPosition, pixel, 0);
  if (position.w == 0.0)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  vec3 normalVC = texelFetch(uGNormal, pixel, 0).xyz;
  vec3 p = (uVCToScene * vec4(position.xyz, 1.0)).xyz;
  vec3 n = normalize(uNormalToScene * normalVC);
  gl_FragData[0] = ParticleAOEstimate(p, n, pixel);
}
