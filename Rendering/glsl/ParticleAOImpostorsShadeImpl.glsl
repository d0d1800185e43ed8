  // vtkParticleAOMapper (before the depth-peeling tag): the shaded colour times A, or A as
  // grey. The G-buffer's second output is the normal and the point id + 1; in the other draws
  // the second and third are the surface point and the normal, as vtkSSAOPass writes them.
  if (particleAOGBuffer == 0)
  {
    vec2 particleAOSum = texelFetch(particleAOTexture, ivec2(gl_FragCoord.xy) - particleAOOrigin, 0).rg;
    float particleAOA = particleAOSum.g > 0.0 ? particleAOSum.r / particleAOSum.g : 1.0;
    if (particleAOOnly != 0)
    {
      gl_FragData[0] = vec4(vec3(particleAOA), 1.0);
    }
    else
    {
      gl_FragData[0].rgb *= particleAOA;
    }
  }
  if (particleAOGBuffer != 0)
  {
    gl_FragData[1] = vec4(normalVCVSOutput, float(particleAOIdVSOutput) + 1.0);
  }
  else
  {
    gl_FragData[1] = vec4(vertexVC.xyz, 1.0);
    gl_FragData[2] = vec4(normalVCVSOutput, 0.0);
  }
