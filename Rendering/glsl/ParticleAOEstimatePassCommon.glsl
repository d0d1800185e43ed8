#version 430 core
// Shared by both AO estimators: the deferred pass's inputs and small helpers.
// A(p) = (1/pi) \int_Omega V_R(p, w) cos(theta) dw (DESIGN.md). Scene coordinates are the
// estimator's own frame (cone tracing: voxel units from the voxel grid's corner; ray casting:
// world units from the hash grid's origin), set by uVCToScene in double on the CPU.

in vec2 texCoord; // from VTK's full-screen quad (unused: texelFetch by pixel)
//VTK::Output::Dec

uniform sampler2D uGDepth;    // window depth of the visible surface, 1 where no particle is
uniform sampler2D uGNormal;   // xyz: view-coordinate unit normal
uniform mat4 uDCToVC;         // inverse of the projection the impostors were drawn with
uniform vec2 uInvSize;        // 1 / viewport size in pixels
uniform mat4 uVCToScene;
uniform mat3 uNormalToScene;
uniform float uAORadius;      // R in scene units

// An orthonormal basis around unit n (Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited"): branch-free, stable for every n.
void ParticleAOBasis(vec3 n, out vec3 b1, out vec3 b2)
{
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  b1 = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  b2 = vec3(b, s + n.y * n.y * a, -n.y);
}
