// ParticleAOCoverageExact.glsl -- exact volume of sphere ∩ unit cube, written in the subset of GLSL 4.50 and C++
// (GLM) that both accept: shaders include it verbatim, the C++ reference through ParticleAOGLSLShim.h.
// No #version, no #include, no arrays, no out parameters.
//
// paoCoverageExact(c, r) = |ball(c, r) ∩ [0,1]^3| in [0,1]; c and r in voxel units relative to the
// voxel's min corner (c = (centre - voxelMin) / h, r = radius / h).
//
// Math. F(p) = (p - c)/3 (1 - r^3/|p - c|^3) has div F = 1 - (4/3) pi r^3 delta_c and vanishes on the
// sphere, so the divergence theorem over ball ∩ cube keeps only the six faces:
//   V = chi (4/3) pi r^3 + (1/3) sum_f E_f,   E_f = ∫∫_{face ∩ ball} d (1 - r^3/rho^3) dA
//     = d Area - r^3 SolidAngle  of face ∩ disc,
// chi = solid-angle fraction of the cube at c (1, 1/2, 1/4, 1/8, 0), d = signed distance from c to the
// face plane (> 0 when c is on the inner side), rho = |p - c|, disc radius a = sqrt(r^2 - d^2) about
// the foot of c. face ∩ disc = convex polygon (arcs replaced by chords) + one circular segment per chord:
//  * polygon: fan of triangles; per triangle Van Oosterom-Strackee tan(Omega/2) = 2 A d / Den, with E
//    rewritten as -d A (4r^3 - Den)/Den + 2r^3 (X - atan X), X = 2 A d/Den, and 4r^3 - Den a sum of
//    non-negative terms of u_i = r^2 - |P_i|^2 and local edge lengths. The integrand vanishes on the
//    sphere, so all terms stay O(1) at large r (no O(r^3) terms cancelling).
//  * segment: the radial potential G(rho) = (r - rho)^2 (rho + 2r)/(2 rho) vanishes on the arc, so
//    E_seg = -2 d ∫_chord G dtheta (+ a point term if the foot lies in the segment), closed form K;
//    for thin chords (l^2/eps^2 < 0.05: always when r > 3.3) K is evaluated through its convergent
//    expansion in l^2/eps^2 with exact coefficients (truncation below float rounding).
//  * disc inside the face: E = -2 pi d G(|d|).
// Cheap exits: disjoint -> 0, cube inside ball -> 1, ball inside cube -> (4/3) pi r^3.

const float PAO_PI = 3.14159265358979f;

// atan(x) to about 1 ulp. The built-in's precision is implementation-defined (Mesa llvmpipe: 2e-5
// relative, its asin 4e-4 absolute), too coarse here; this keeps the GPU and the CPU alike.
float paoAtan(float x)
{
  float t = abs(x), base = 0.0f;
  if (t > 2.41421356f) { t = -1.0f / t; base = 0.5f * PAO_PI; } // pi/2 - atan(1/t)
  else if (t > 0.41421356f) { t = (t - 1.0f) / (t + 1.0f); base = 0.25f * PAO_PI; } // pi/4 + atan(..)
  float z = t * t; // |t| <= tan(pi/8); minimax fit of (atan t - t)/t^3, relative error 2e-8
  float a = base + (t + t * z * (-0.333329491f + z * (0.199777103f + z * (-0.138776815f + z * 0.0805373151f))));
  return x < 0.0f ? -a : a;
}

// atan2(y, x) in [-pi, pi] (0 for 0, 0).
float paoAtan2(float y, float x)
{
  float ax = abs(x), ay = abs(y);
  if (ay == 0.0f && ax == 0.0f) return 0.0f;
  float a = ay <= ax ? paoAtan(ay / ax) : 0.5f * PAO_PI - paoAtan(ax / ay);
  if (x < 0.0f) a = PAO_PI - a;
  return y < 0.0f ? -a : a;
}

// r^2 - |P|^2, factoring the largest component so that large nearly-equal terms are not subtracted.
float paoRadialGap(vec3 P, float r)
{
  vec3 a = abs(P);
  float m = a.z, rest = a.x * a.x + a.y * a.y;
  if (a.x >= a.y && a.x >= a.z) { m = a.x; rest = a.y * a.y + a.z * a.z; }
  else if (a.y >= a.z) { m = a.y; rest = a.x * a.x + a.z * a.z; }
  return (r - m) * (r + m) - rest;
}

// X - atan(X), accurate for small X.
float paoAtanRemainder(float X)
{
  float x2 = X * X; // series below 0.1 (truncation 1e-12 relative)
  if (abs(X) >= 0.1f) return X - paoAtan(X);
  return X * x2 * (1.0f / 3.0f - x2 * (0.2f - x2 * (1.0f / 7.0f - x2 * (1.0f / 9.0f - x2 / 11.0f))));
}

// |P||Q| + P.Q for P = (p.x, p.y, d), Q = (q.x, q.y, d) of lengths mp, mq; via |P x Q|^2 / (|P||Q| - P.Q)
// when the vectors point apart, where the direct sum would cancel.
float paoPairSum(vec3 p, vec3 q, float mp, float mq, float d)
{
  float dt = p.x * q.x + p.y * q.y + d * d;
  if (dt >= 0.0f) return mp * mq + dt;
  float cz = p.x * q.y - p.y * q.x;
  float cr2 = d * d * ((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y)) + cz * cz;
  return cr2 / (mp * mq - dt);
}

// d*Area - r^3*SolidAngle of the triangle (V0, V1, V2) lying in a face plane at signed distance d from
// the centre. Each vertex is vec3(x, y, u): in-plane coordinates relative to the foot of c (counter-
// clockwise seen from outside) and u = r^2 - |P|^2 >= 0 (the vertices are inside the ball).
float paoTriangleE(float d, float r, vec3 V0, vec3 V1, vec3 V2)
{
  float A = 0.5f * ((V1.x - V0.x) * (V2.y - V0.y) - (V1.y - V0.y) * (V2.x - V0.x));
  if (A == 0.0f) return 0.0f;
  float r2 = r * r, d2 = d * d;
  float m0 = sqrt(V0.x * V0.x + V0.y * V0.y + d2); // |P_i|
  float m1 = sqrt(V1.x * V1.x + V1.y * V1.y + d2);
  float m2 = sqrt(V2.x * V2.x + V2.y * V2.y + d2);
  float b0 = V0.z / (r + m0), b1 = V1.z / (r + m1), b2 = V2.z / (r + m2); // r - |P_i|
  // w_ij = r^2 - P_i.P_j >= 0, from the gaps and the local edge lengths only
  float w01 = 0.5f * (V0.z + V1.z + (V0.x - V1.x) * (V0.x - V1.x) + (V0.y - V1.y) * (V0.y - V1.y));
  float w02 = 0.5f * (V0.z + V2.z + (V0.x - V2.x) * (V0.x - V2.x) + (V0.y - V2.y) * (V0.y - V2.y));
  float w12 = 0.5f * (V1.z + V2.z + (V1.x - V2.x) * (V1.x - V2.x) + (V1.y - V2.y) * (V1.y - V2.y));
  // Van Oosterom-Strackee denominator m0 m1 m2 + (P0.P1) m2 + (P0.P2) m1 + (P1.P2) m0, in a form without
  // cancellation: exact for an apex at the foot of c, symmetric in the pair sums otherwise.
  float s12 = paoPairSum(V1, V2, m1, m2, d);
  float den = (V0.x == 0.0f && V0.y == 0.0f) ? m0 * s12 + d2 * (m1 + m2)
    : m0 * s12 + m1 * paoPairSum(V0, V2, m0, m2, d) + m2 * paoPairSum(V0, V1, m0, m1, d) - 2.0f * m0 * m1 * m2;
  float X = 2.0f * A * d / den;
  if (den > 0.0f && abs(X) < 0.5f)
  {
    float gap = r2 * (2.0f * b0 + b1 + b2) + m0 * (r * b1 + m1 * b2) + w01 * m2 + w02 * m1 + w12 * m0; // 4r^3 - den
    return -d * A * gap / den + 2.0f * r * r2 * paoAtanRemainder(X);
  }
  return d * A - 2.0f * r * r2 * paoAtan2(2.0f * A * d, den);
}

// d * G(|d|), G(D) = (r - D)^2 (D + 2r) / (2D)
float paoDG(float r, float d)
{
  return sign(d) * 0.5f * (r - abs(d)) * (r - abs(d)) * (abs(d) + 2.0f * r);
}

// K = ∫_0^l G(rho(z)) y / (y^2 + z^2) dz for a chord of half-length l whose ends lie on the sphere,
// at in-plane distance y >= 0 from the foot; D = |d|, eps2 = D^2 + y^2 = r^2 - l^2 (distance from c to
// the chord line, squared).
float paoChordK(float r, float D, float l, float y, float eps2)
{
  float eps = sqrt(eps2);
  float V2 = l * l / eps2;
  float th = paoAtan2(l, y);
  float rme = l * l / (r + eps); // r - eps
  float K = th * rme * rme * (eps + 2.0f * r) / (2.0f * eps);
  if (V2 < 0.05f)
  { // K = th G(eps) + l^2 V^2 [-J_1 (R^2+R+1)/(2(R+1)) + R^3 sum_{j>=2} c_j V^(2j-4) J_j], with V = l/eps,
    // R = r/eps, J_j = tan(th)^-2j ∫_0^th tan^2j, c_j the coefficients of (1 + T)^(-1/2).
    float R = r / eps, J = th, J1 = 0.0f, sum = 0.0f, cj = -0.5f, vp = 1.0f, W = y / l;
    bool smallTan = y * 0.6f >= l; // tan(th) <= 0.6
    float U2 = smallTan ? l * l / (y * y) : 0.0f;
    for (int j = 1; j <= 6; ++j)
    {
      float fj = float(j);
      if (smallTan)
      { // J_j = tan(th) sum_i (-tan(th)^2)^i / (2j + 2i + 1)
        float sj = 0.0f, p = 1.0f;
        for (int i = 0; i < 16 && abs(p) > 1.0e-8f; ++i) { sj += p / (2.0f * (fj + float(i)) + 1.0f); p *= -U2; }
        J = sj * l / y;
      }
      else J = W / (2.0f * fj - 1.0f) - W * W * J; // upward recursion from J_0 = th
      if (j == 1) J1 = J;
      else { cj *= (1.0f - 2.0f * fj) / (2.0f * fj); sum += cj * vp * J; vp *= V2; }
      if (vp < 1.0e-8f) break; // remaining terms below float rounding
    }
    return K + l * l * V2 * (R * R * R * sum - J1 * (R * R + R + 1.0f) / (2.0f * (R + 1.0f)));
  }
  // direct: K = th G(eps) + (y l - y^2 th)/2 - (r^3/eps)(th - asin(k sin th)/k), k = D/eps (r < 3.3)
  float st = l / sqrt(l * l + y * y), ct = y / sqrt(l * l + y * y);
  float k = min(D / sqrt(eps2), 1.0f), x = k * st;
  float P1; // th - asin(k sin th)/k, without cancellation near k = 1
  if (k < 0.5f) P1 = th - st * (x > 1.0e-3f ? paoAtan2(x, sqrt(1.0f - x * x)) / x : 1.0f + x * x / 6.0f);
  else
  {
    float m = y * y / eps2; // 1 - k^2
    float cpsi = sqrt(ct * ct + m * st * st), psi = paoAtan2(x, cpsi); // psi = asin(k sin th)
    float cs = cpsi + k * ct;
    float sd = cs > 0.0f ? min(st * m / cs, 1.0f) : 0.0f; // sin(th - psi)
    float dpsi = paoAtan2(sd, sqrt((1.0f - sd) * (1.0f + sd)));
    P1 = dpsi - psi * m / (k * (1.0f + k));
  }
  return K + 0.5f * (y * l - y * y * th) - (r * r * r / eps) * P1;
}

// E of the circular segment cut off by the chord p -> q (both on the circle, .xy used), the polygon
// being on the left of the chord. a2 = disc radius squared.
float paoSegmentE(float d, float r, float a2, vec3 p, vec3 q)
{
  float ex = q.x - p.x, ey = q.y - p.y, L = sqrt(ex * ex + ey * ey), l = 0.5f * L;
  if (L == 0.0f) return 0.0f;
  float yc = (0.5f * (p.x + q.x) * ey - 0.5f * (p.y + q.y) * ex) / L; // foot side: > 0 = polygon side
  // offset of the chord line from the foot, and eps^2 = d^2 + y^2, from whichever data is exact
  bool nearDiameter = yc * yc < 0.5f * a2;
  float y = nearDiameter ? abs(yc) : sqrt(max(a2 - l * l, 0.0f));
  float eps2 = nearDiameter ? d * d + y * y : (r - l) * (r + l);
  float K = paoChordK(r, abs(d), l, y, eps2);
  float footIn = yc < 0.0f ? 1.0f : (yc == 0.0f ? 0.5f : 0.0f);
  return -2.0f * sign(yc) * d * K - 2.0f * PAO_PI * footIn * paoDG(r, d);
}

// E for the face of the unit cube with normal axis k on side s (0: plane 0, normal -e_k; 1: plane 1).
float paoFaceE(vec3 c, float r, int k, int s)
{
  float plane = float(s) - c[k], d = s == 1 ? plane : -plane, D = abs(d);
  if (d == 0.0f || D >= r) return 0.0f;
  float a2 = (r - D) * (r + D);
  int i = s == 1 ? (k + 1) % 3 : (k + 2) % 3; // (e_i, e_j, outward normal) right-handed
  int j = s == 1 ? (k + 2) % 3 : (k + 1) % 3;
  float x0 = -c[i], x1 = 1.0f - c[i], y0 = -c[j], y1 = 1.0f - c[j];
  float E = 0.0f;
  bool started = false, pending = false;
  // Fan apex: the foot of c when it is near the face (every triangle then has a solid angle below
  // 2 pi and Den > 0), otherwise the first polygon vertex (keeps the triangles local for far feet).
  bool footApex = x0 <= 1.0f && x1 >= -1.0f && y0 <= 1.0f && y1 >= -1.0f;
  vec3 O = vec3(0.0f, 0.0f, a2), first = vec3(0.0f), exitPt = vec3(0.0f);
  for (int e = 0; e < 4; ++e)
  { // edges counter-clockwise: corner e -> corner e+1; even edges run along x, odd along y
    float ax = (e == 1 || e == 2) ? x1 : x0, ay = e >= 2 ? y1 : y0;
    float bx = (e == 0 || e == 1) ? x1 : x0, by = (e == 1 || e == 2) ? y1 : y0;
    vec3 P = vec3(0.0f);
    P[k] = plane; P[i] = ax; P[j] = ay;
    float uA = paoRadialGap(P, r); // corner gaps, computed the same way for every face sharing them
    P[i] = bx; P[j] = by;
    float uB = paoRadialGap(P, r);
    bool alongX = (e == 0 || e == 2);
    float sA = alongX ? ax : ay, sB = alongX ? bx : by, h = alongX ? ay : ax;
    if (alongX) P[i] = 0.0f; else P[j] = 0.0f;
    float m2 = paoRadialGap(P, r); // r^2 - (distance from c to the edge line)^2
    float m = sqrt(max(m2, 0.0f));
    float dir = sB > sA ? 1.0f : -1.0f;
    float s0 = sA, s1 = sB;
    if (uA < 0.0f && uB < 0.0f)
    {
      if (!(m2 > 0.0f && min(sA, sB) < m && max(sA, sB) > -m)) continue;
      s0 = -dir * m; s1 = dir * m;
    }
    else if (uA < 0.0f) s0 = (sB + dir * m) * dir < 0.0f ? sB : -dir * m; // entry, kept on the edge
    else if (uB < 0.0f) s1 = (dir * m - sA) * dir < 0.0f ? sA : dir * m; // exit
    vec3 S = alongX ? vec3(s0, h, max(uA, 0.0f)) : vec3(h, s0, max(uA, 0.0f));
    vec3 T = alongX ? vec3(s1, h, max(uB, 0.0f)) : vec3(h, s1, max(uB, 0.0f));
    if (!started) { started = true; first = S; if (!footApex) O = S; }
    if (pending) { E += paoTriangleE(d, r, O, exitPt, S) + paoSegmentE(d, r, a2, exitPt, S); pending = false; }
    E += paoTriangleE(d, r, O, S, T);
    if (uB < 0.0f) { pending = true; exitPt = T; }
  }
  if (pending) E += paoTriangleE(d, r, O, exitPt, first) + paoSegmentE(d, r, a2, exitPt, first);
  if (!started && x0 <= 0.0f && x1 >= 0.0f && y0 <= 0.0f && y1 >= 0.0f)
    E = -2.0f * PAO_PI * paoDG(r, d); // the whole disc lies inside the face
  return E;
}

float paoCoverageExact(vec3 c, float r)
{
  if (!(r > 0.0f)) return 0.0f;
  vec3 outside = max(max(-c, c - vec3(1.0f)), vec3(0.0f));
  vec3 farthest = max(c, vec3(1.0f) - c);
  float r2 = r * r;
  if (dot(outside, outside) >= r2) return 0.0f;
  if (dot(farthest, farthest) <= r2) return 1.0f;
  float ball = 4.0f / 3.0f * PAO_PI * r * r2;
  if (min(c.x, min(c.y, c.z)) >= r && max(c.x, max(c.y, c.z)) <= 1.0f - r) return ball;
  float chi = 1.0f, sum = 0.0f;
  for (int k = 0; k < 3; ++k)
  {
    chi *= (c[k] > 0.0f && c[k] < 1.0f) ? 1.0f : ((c[k] == 0.0f || c[k] == 1.0f) ? 0.5f : 0.0f);
    sum += paoFaceE(c, r, k, 0) + paoFaceE(c, r, k, 1);
  }
  return clamp(chi * ball + sum / 3.0f, 0.0f, 1.0f);
}
