//VTK::System::Dec
// vtkParticleAOMapper's last pass: the G-buffer's shaded colour times A (or A as grey), with the
// G-buffer's depth, drawn over the renderer's viewport so that other actors composite by depth.
// Pixels without a particle are left as they are.
in vec2 texCoord;
uniform sampler2D uColour;
uniform sampler2D uDepth;
uniform sampler2D uAO;
uniform ivec2 uOrigin; // the viewport's lower-left pixel in the window
uniform int uAOOnly;
//VTK::Output::Dec

void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy) - uOrigin;
  float depth = texelFetch(uDepth, pixel, 0).r;
  if (depth >= 1.0 || texCoord.x < -1.0)
  {
    discard;
  }
  vec2 sum = texelFetch(uAO, pixel, 0).rg;
  float A = sum.g > 0.0 ? sum.r / sum.g : 1.0;
  vec4 colour = texelFetch(uColour, pixel, 0);
  gl_FragData[0] = uAOOnly != 0 ? vec4(vec3(A), 1.0) : vec4(colour.rgb * A, colour.a);
  gl_FragDepth = depth;
}
