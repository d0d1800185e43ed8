// The deferred AO pass: one invocation per pixel of the particles' G-buffer, so hidden
// particles cost nothing. Background pixels write (0, 0): no estimate.
void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  if (texCoord.x < -1.0)
  {
    discard; // never: keeps VTK's quad attribute alive (its VAO binds it)
  }
  float depth = texelFetch(uGDepth, pixel, 0).r;
  if (depth >= 1.0)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  // The surface point from the pixel centre and its depth (float32: ample for the tight clipping
  // range VTK sets), through the inverse projection.
  vec4 ndc = vec4((vec2(pixel) + 0.5) * uInvSize * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  vec4 positionVC = uDCToVC * ndc;
  positionVC /= positionVC.w;
  vec3 normalVC = texelFetch(uGNormal, pixel, 0).xyz;
  vec3 p = (uVCToScene * vec4(positionVC.xyz, 1.0)).xyz;
  vec3 n = normalize(uNormalToScene * normalVC);
  gl_FragData[0] = ParticleAOEstimate(p, n, pixel);
}
