// vtkParticleAOMapper: declarations added to the impostor fragment shader (ParticleAOImpostors.h; before the normal declarations tag).
uniform sampler2D particleAOTexture; // per pixel (sum of A estimates, their count)
uniform ivec2 particleAOOrigin;      // the viewport's lower-left pixel in the window
uniform int particleAOOnly;          // 1: draw A as grey
uniform int particleAOGBuffer;       // 1: this draw fills the G-buffer, no shading needed
flat in int particleAOIdVSOutput;     // the point id (gl_VertexID; the geometry shader passes it on)
