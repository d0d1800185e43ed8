// ParticleAOReferenceAO: an independent ambient-occlusion reference (ground truth) for particles
// rendered as spheres, ray traced with Embree 3. It shares no code with the ParticleAO mapper.
//
// Definition (DESIGN.md). For a visible surface point p with outward unit normal n and AO
// radius R:
//   A(p) = (1/pi) * integral over the hemisphere around n of V_R(p, w) cos(theta) dw,
//   V_R(p, w) = 0 if a sphere is hit within distance R along w, else 1   (1 open, 0 occluded).
// Estimate: K x K stratified cosine-weighted directions (one jittered sample per stratum of the
// unit square, Shirley-Chiu concentric map to the disc, lifted to the hemisphere: Malley), so
// A ~= (number of unoccluded directions) / K^2. The jitter comes from a generator seeded with a
// hash of the pixel (or point) index: the output is reproducible and independent of the threads.
//
// Self-occlusion is handled exactly rather than with an origin offset: a ray starts at p itself
// (tnear 0, tfar R), and a hit on a sphere is discarded when the origin is not inside it (within
// 1e-4 of its radius) and the direction points away from its centre - such a ray cannot meet
// that sphere, so only rounding could have produced the hit.
//
// Camera (vtkCamera's conventions). d = normalize(focal - eye); right = normalize(d x up);
// up' = right x d (view-up orthogonalized). Image W x H, aspect W/H; pixel (i, j) with i = 0..W-1
// left to right and j = 0..H-1 bottom to top (VTK's image order); its centre has
// NDC x = (i + 0.5)/W*2 - 1, y = (j + 0.5)/H*2 - 1.
//   perspective: from the eye along normalize(d + x*tan(a/2)*aspect*right + y*tan(a/2)*up'),
//                a = ViewAngle, the full vertical angle; no window centre, no off-axis.
//   parallel:    from eye + x*s*aspect*right + y*s*up' along d, s = ParallelScale (half the
//                viewport height in world units).
// The first hit (nearest t > 0) is refined in double precision on the sphere Embree reports;
// the normal there is (hit - centre) / |hit - centre|.
//
// Usage:
//   ParticleAOReferenceAO image --spheres S.bin --size W H --eye x y z --focal x y z
//       --up x y z --view-angle DEG --parallel 0|1 --parallel-scale S --radius R
//       --rays-sqrt K --out OUT.bin
//   ParticleAOReferenceAO points --spheres S.bin --points P.bin --radius R --rays-sqrt K
//       --out OUT.bin
// Files are little-endian (the byte order of every platform Embree runs on):
//   S.bin    float64 N x 4 (x, y, z, radius), world coordinates
//   P.bin    float64 N x 6 (px, py, pz, nx, ny, nz)
//   OUT.bin  image:  three planes of W*H values, row order (j major, i minor): float32 A (NaN
//                    where no sphere is hit), float32 t (distance of the first hit from the ray
//                    origin, +inf where none), int32 index of the hit sphere (-1 where none)
//            points: float32 A for each point
// Bad arguments or input files: a message on stderr and exit status 2.

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace
{

constexpr double kPi = 3.14159265358979323846;
// An origin this close inside a sphere (relative to its radius) counts as on its surface.
constexpr double kSurfaceTolerance = 1e-4;

struct InputError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Vec3
{
  double x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b) { return { a.x + b.x, a.y + b.y, a.z + b.z }; }
Vec3 operator-(Vec3 a, Vec3 b) { return { a.x - b.x, a.y - b.y, a.z - b.z }; }
Vec3 operator*(double s, Vec3 a) { return { s * a.x, s * a.y, s * a.z }; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
double length(Vec3 a) { return std::sqrt(dot(a, a)); }
Vec3 normalized(Vec3 a) { return (1.0 / length(a)) * a; }

struct Sphere
{
  Vec3 centre;
  double radius;
};

struct SurfacePoint
{
  Vec3 position;
  Vec3 normal;
};

// ---------------------------------------------------------------------------------------------
// Random numbers: SplitMix64, one stream per pixel or point.

std::uint64_t mix64(std::uint64_t z)
{
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Random
{
public:
  explicit Random(std::uint64_t index) : State(mix64(index + 0x5A0C1E5EEDull)) {}
  double uniform() // in [0, 1)
  {
    this->State += 0x9E3779B97F4A7C15ull;
    return static_cast<double>(mix64(this->State) >> 11) * 0x1.0p-53;
  }

private:
  std::uint64_t State;
};

// ---------------------------------------------------------------------------------------------
// Cosine-weighted hemisphere directions.

// Shirley-Chiu concentric map of the unit square onto the unit disc, then lifted to the
// hemisphere around +z (Malley's method): the result is cosine distributed.
Vec3 cosineDirection(double u1, double u2)
{
  const double a = 2 * u1 - 1, b = 2 * u2 - 1;
  double r = 0, phi = 0;
  if (std::abs(a) > std::abs(b))
  {
    r = a;
    phi = (kPi / 4) * (b / a);
  }
  else if (b != 0)
  {
    r = b;
    phi = kPi / 2 - (kPi / 4) * (a / b);
  }
  const double x = r * std::cos(phi), y = r * std::sin(phi);
  return { x, y, std::sqrt(std::max(0.0, 1 - x * x - y * y)) };
}

// Orthonormal basis (t1, t2, n) for a unit vector n (Duff et al. 2017, branch on the sign of z).
void tangentBasis(Vec3 n, Vec3& t1, Vec3& t2)
{
  const double sign = std::copysign(1.0, n.z);
  const double a = -1 / (sign + n.z);
  const double b = n.x * n.y * a;
  t1 = { 1 + sign * n.x * n.x * a, sign * b, -sign * n.x };
  t2 = { b, sign + n.y * n.y * a, -n.y };
}

// ---------------------------------------------------------------------------------------------
// Embree scene.

// Occlusion filter: drops a hit on a sphere that the ray starts on or outside of and leaves
// (direction away from its centre); such a ray cannot intersect it.
void dropHitsLeavingTheSphere(const RTCFilterFunctionNArguments* args)
{
  const auto* spheres = static_cast<const Sphere*>(args->geometryUserPtr);
  for (unsigned int i = 0; i < args->N; ++i)
  {
    if (args->valid[i] != -1)
    {
      continue;
    }
    const Sphere& s = spheres[RTCHitN_primID(args->hit, args->N, i)];
    const Vec3 origin{ RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
      RTCRayN_org_z(args->ray, args->N, i) };
    const Vec3 direction{ RTCRayN_dir_x(args->ray, args->N, i),
      RTCRayN_dir_y(args->ray, args->N, i), RTCRayN_dir_z(args->ray, args->N, i) };
    const Vec3 fromCentre = origin - s.centre;
    const double inner = s.radius * (1 - kSurfaceTolerance);
    if (dot(fromCentre, fromCentre) >= inner * inner && dot(direction, fromCentre) >= 0)
    {
      args->valid[i] = 0;
    }
  }
}

void reportEmbreeError(void*, RTCError code, const char* message)
{
  std::cerr << "ParticleAOReferenceAO: Embree error " << code << ": " << message << "\n";
  std::exit(1);
}

// Owns the Embree device and scene; `spheres` must outlive it (the filter reads them).
class Scene
{
public:
  explicit Scene(const std::vector<Sphere>& spheres)
  {
    this->Device = rtcNewDevice(nullptr);
    if (!this->Device)
    {
      throw std::runtime_error("cannot create an Embree device");
    }
    rtcSetDeviceErrorFunction(this->Device, reportEmbreeError, nullptr);
    RTCGeometry geometry = rtcNewGeometry(this->Device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry,
      RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), spheres.size()));
    for (std::size_t k = 0; k < spheres.size(); ++k)
    {
      vertices[4 * k + 0] = static_cast<float>(spheres[k].centre.x);
      vertices[4 * k + 1] = static_cast<float>(spheres[k].centre.y);
      vertices[4 * k + 2] = static_cast<float>(spheres[k].centre.z);
      vertices[4 * k + 3] = static_cast<float>(spheres[k].radius);
    }
    rtcSetGeometryUserData(geometry, const_cast<Sphere*>(spheres.data()));
    rtcSetGeometryOccludedFilterFunction(geometry, dropHitsLeavingTheSphere);
    rtcCommitGeometry(geometry);
    this->Handle = rtcNewScene(this->Device);
    rtcSetSceneFlags(this->Handle, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(this->Handle, RTC_BUILD_QUALITY_HIGH);
    rtcAttachGeometry(this->Handle, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(this->Handle);
  }
  ~Scene()
  {
    rtcReleaseScene(this->Handle);
    rtcReleaseDevice(this->Device);
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Index of the first sphere hit by the ray (unit direction), or -1.
  int firstHit(Vec3 origin, Vec3 direction) const
  {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query{};
    setRay(query.ray, origin, direction, std::numeric_limits<float>::infinity());
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(this->Handle, &context, &query);
    return query.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1 : static_cast<int>(query.hit.primID);
  }

  bool occluded(Vec3 origin, Vec3 direction, float maxDistance) const
  {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    setRay(ray, origin, direction, maxDistance);
    rtcOccluded1(this->Handle, &context, &ray);
    return ray.tfar < 0; // Embree sets tfar to -inf on a hit
  }

private:
  static void setRay(RTCRay& ray, Vec3 origin, Vec3 direction, float maxDistance)
  {
    ray.org_x = static_cast<float>(origin.x);
    ray.org_y = static_cast<float>(origin.y);
    ray.org_z = static_cast<float>(origin.z);
    ray.dir_x = static_cast<float>(direction.x);
    ray.dir_y = static_cast<float>(direction.y);
    ray.dir_z = static_cast<float>(direction.z);
    ray.tnear = 0;
    ray.tfar = maxDistance;
    ray.mask = 0xFFFFFFFFu;
  }

  RTCDevice Device = nullptr;
  RTCScene Handle = nullptr;
};

// A(p) with K x K stratified cosine-weighted directions.
double ambientOcclusion(const Scene& scene, const SurfacePoint& point, double aoRadius,
  int raysSqrt, std::uint64_t seed)
{
  Vec3 t1, t2;
  tangentBasis(point.normal, t1, t2);
  Random random(seed);
  const float maxDistance = static_cast<float>(aoRadius);
  int open = 0;
  for (int a = 0; a < raysSqrt; ++a)
  {
    for (int b = 0; b < raysSqrt; ++b)
    {
      const double u1 = (a + random.uniform()) / raysSqrt;
      const double u2 = (b + random.uniform()) / raysSqrt;
      const Vec3 local = cosineDirection(u1, u2);
      const Vec3 w = local.x * t1 + local.y * t2 + local.z * point.normal;
      open += scene.occluded(point.position, w, maxDistance) ? 0 : 1;
    }
  }
  return static_cast<double>(open) / (static_cast<double>(raysSqrt) * raysSqrt);
}

// Distance along the ray (unit direction) to the sphere: the front intersection, or the back one
// when the origin is inside. Grazing rays that Embree counts as hits meet the tangent point.
double distanceToSphere(Vec3 origin, Vec3 direction, const Sphere& s)
{
  const Vec3 toCentre = s.centre - origin;
  const double along = dot(toCentre, direction);
  const Vec3 perpendicular = toCentre - along * direction;
  const double half =
    std::sqrt(std::max(0.0, s.radius * s.radius - dot(perpendicular, perpendicular)));
  return along - half > 0 ? along - half : along + half;
}

// Runs body(k) for k = 0..count-1 on all cores, handing out indices one at a time.
void parallelFor(int count, const std::function<void(int)>& body)
{
  std::atomic<int> next{ 0 };
  auto worker = [&] {
    for (int k = next++; k < count; k = next++)
    {
      body(k);
    }
  };
  std::vector<std::thread> threads(std::max(1u, std::thread::hardware_concurrency()) - 1);
  for (auto& thread : threads)
  {
    thread = std::thread(worker);
  }
  worker();
  for (auto& thread : threads)
  {
    thread.join();
  }
}

// ---------------------------------------------------------------------------------------------
// Command line and files.

class Arguments
{
public:
  Arguments(int argc, char** argv, const std::map<std::string, int>& arity)
  {
    for (int k = 2; k < argc;)
    {
      const std::string name = argv[k++];
      const auto known = arity.find(name);
      if (known == arity.end())
      {
        throw InputError("unknown option " + name);
      }
      if (this->Values.count(name))
      {
        throw InputError("option " + name + " given twice");
      }
      if (k + known->second > argc)
      {
        throw InputError(name + " needs " + std::to_string(known->second) + " value(s)");
      }
      this->Values[name].assign(argv + k, argv + k + known->second);
      k += known->second;
    }
    for (const auto& option : arity)
    {
      if (!this->Values.count(option.first))
      {
        throw InputError("missing option " + option.first);
      }
    }
  }

  std::string text(const std::string& name) const { return this->Values.at(name)[0]; }

  double number(const std::string& name, int index = 0) const
  {
    const std::string& value = this->Values.at(name)[index];
    char* end = nullptr;
    const double result = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || std::isnan(result))
    {
      throw InputError(name + ": not a number: " + value);
    }
    return result;
  }

  int integer(const std::string& name, int index = 0) const
  {
    const std::string& value = this->Values.at(name)[index];
    char* end = nullptr;
    const long result = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || result < std::numeric_limits<int>::min() ||
      result > std::numeric_limits<int>::max())
    {
      throw InputError(name + ": not an integer: " + value);
    }
    return static_cast<int>(result);
  }

  Vec3 vector(const std::string& name) const
  {
    const Vec3 v{ this->number(name, 0), this->number(name, 1), this->number(name, 2) };
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    {
      throw InputError(name + ": values must be finite");
    }
    return v;
  }

private:
  std::map<std::string, std::vector<std::string>> Values;
};

// Reads a file of float64 records of `width` values each (at least one record, every value
// finite); record k becomes make(a pointer to its values, k), which throws InputError for a bad
// one.
template <typename T, typename Make>
std::vector<T> readRecords(const std::string& path, std::size_t width, Make make)
{
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file)
  {
    throw InputError("cannot open " + path);
  }
  const auto bytes = static_cast<std::size_t>(file.tellg());
  const std::size_t recordBytes = width * sizeof(double);
  if (bytes == 0 || bytes % recordBytes != 0)
  {
    throw InputError(path + ": " + std::to_string(bytes) + " bytes is not a positive multiple of " +
      std::to_string(recordBytes) + " (float64 N x " + std::to_string(width) + ")");
  }
  std::vector<double> values(bytes / sizeof(double));
  file.seekg(0);
  if (!file.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(bytes)))
  {
    throw InputError("cannot read " + path);
  }
  for (double v : values)
  {
    if (!std::isfinite(v))
    {
      throw InputError(path + ": values must be finite");
    }
  }
  std::vector<T> records;
  records.reserve(values.size() / width);
  for (std::size_t k = 0; k < values.size() / width; ++k)
  {
    records.push_back(make(values.data() + width * k, k));
  }
  return records;
}

std::vector<Sphere> readSpheres(const std::string& path)
{
  std::vector<Sphere> spheres = readRecords<Sphere>(path, 4, [&](const double* v, std::size_t k) {
    const Sphere sphere{ { v[0], v[1], v[2] }, v[3] };
    if (!(sphere.radius > 0))
    {
      throw InputError(path + ": sphere " + std::to_string(k) + " has radius " +
        std::to_string(sphere.radius) + " (must be > 0)");
    }
    return sphere;
  });
  if (spheres.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
  {
    throw InputError(path + ": too many spheres");
  }
  return spheres;
}

std::vector<SurfacePoint> readPoints(const std::string& path)
{
  return readRecords<SurfacePoint>(path, 6, [&](const double* v, std::size_t k) {
    const Vec3 normal{ v[3], v[4], v[5] };
    if (!(length(normal) > 0))
    {
      throw InputError(path + ": point " + std::to_string(k) + " has a zero normal");
    }
    return SurfacePoint{ { v[0], v[1], v[2] }, normalized(normal) };
  });
}

template <typename T>
void writeValues(std::ofstream& file, const std::vector<T>& values)
{
  file.write(reinterpret_cast<const char*>(values.data()),
    static_cast<std::streamsize>(values.size() * sizeof(T)));
}

void checkWritten(const std::ofstream& file, const std::string& path)
{
  if (!file)
  {
    throw std::runtime_error("cannot write " + path);
  }
}

double aoRadiusOf(const Arguments& args)
{
  const double radius = args.number("--radius");
  if (!(radius > 0))
  {
    throw InputError("--radius must be > 0");
  }
  return radius;
}

int raysSqrtOf(const Arguments& args)
{
  const int k = args.integer("--rays-sqrt");
  if (k < 1 || k > 4096)
  {
    throw InputError("--rays-sqrt must be in 1..4096");
  }
  return k;
}

// ---------------------------------------------------------------------------------------------
// Modes.

struct Camera
{
  Vec3 eye, direction, right, up;
  bool parallel = false;
  double halfHeight = 0; // tan(ViewAngle/2) (perspective) or ParallelScale (parallel)
  double aspect = 1;

  void primaryRay(double ndcX, double ndcY, Vec3& origin, Vec3& rayDirection) const
  {
    const Vec3 offset = (ndcX * this->halfHeight * this->aspect) * this->right +
      (ndcY * this->halfHeight) * this->up;
    origin = this->parallel ? this->eye + offset : this->eye;
    rayDirection = this->parallel ? this->direction : normalized(this->direction + offset);
  }
};

Camera cameraOf(const Arguments& args, int width, int height)
{
  Camera camera;
  camera.eye = args.vector("--eye");
  const Vec3 view = args.vector("--focal") - camera.eye;
  if (!(length(view) > 0))
  {
    throw InputError("--eye and --focal coincide");
  }
  camera.direction = normalized(view);
  const Vec3 side = cross(camera.direction, args.vector("--up"));
  if (!(length(side) > 1e-12))
  {
    throw InputError("--up is zero or parallel to the view direction");
  }
  camera.right = normalized(side);
  camera.up = cross(camera.right, camera.direction);
  camera.aspect = static_cast<double>(width) / height;
  const int parallel = args.integer("--parallel");
  if (parallel != 0 && parallel != 1)
  {
    throw InputError("--parallel must be 0 or 1");
  }
  camera.parallel = parallel == 1;
  if (camera.parallel)
  {
    camera.halfHeight = args.number("--parallel-scale");
    if (!(camera.halfHeight > 0) || !std::isfinite(camera.halfHeight))
    {
      throw InputError("--parallel-scale must be > 0");
    }
  }
  else
  {
    const double angle = args.number("--view-angle");
    if (!(angle > 0 && angle < 180))
    {
      throw InputError("--view-angle must be in (0, 180) degrees");
    }
    camera.halfHeight = std::tan(angle * kPi / 360);
  }
  return camera;
}

void runImage(const Arguments& args, std::uint64_t& covered, std::uint64_t& rays)
{
  const int width = args.integer("--size", 0), height = args.integer("--size", 1);
  if (width < 1 || height < 1 || static_cast<long long>(width) * height > (1ll << 30))
  {
    throw InputError("--size must be two positive integers (at most 2^30 pixels)");
  }
  const Camera camera = cameraOf(args, width, height);
  const double aoRadius = aoRadiusOf(args);
  const int raysSqrt = raysSqrtOf(args);
  const std::vector<Sphere> spheres = readSpheres(args.text("--spheres"));
  const Scene scene(spheres);

  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  std::vector<float> ao(pixels, std::numeric_limits<float>::quiet_NaN());
  std::vector<float> distance(pixels, std::numeric_limits<float>::infinity());
  std::vector<std::int32_t> ids(pixels, -1);
  parallelFor(height, [&](int j) {
    for (int i = 0; i < width; ++i)
    {
      Vec3 origin, direction;
      camera.primaryRay((i + 0.5) / width * 2 - 1, (j + 0.5) / height * 2 - 1, origin, direction);
      const int id = scene.firstHit(origin, direction);
      if (id < 0)
      {
        continue;
      }
      const Sphere& s = spheres[id];
      const double t = distanceToSphere(origin, direction, s);
      const Vec3 hit = origin + t * direction;
      const std::size_t pixel = static_cast<std::size_t>(j) * width + i;
      ao[pixel] = static_cast<float>(
        ambientOcclusion(scene, { hit, normalized(hit - s.centre) }, aoRadius, raysSqrt, pixel));
      distance[pixel] = static_cast<float>(t);
      ids[pixel] = id;
    }
  });

  const std::string out = args.text("--out");
  std::ofstream file(out, std::ios::binary);
  writeValues(file, ao);
  writeValues(file, distance);
  writeValues(file, ids);
  checkWritten(file, out);
  covered = static_cast<std::uint64_t>(
    std::count_if(ids.begin(), ids.end(), [](std::int32_t id) { return id >= 0; }));
  rays = covered * raysSqrt * raysSqrt;
}

void runPoints(const Arguments& args, std::uint64_t& count, std::uint64_t& rays)
{
  const double aoRadius = aoRadiusOf(args);
  const int raysSqrt = raysSqrtOf(args);
  const std::vector<Sphere> spheres = readSpheres(args.text("--spheres"));
  const std::vector<SurfacePoint> points = readPoints(args.text("--points"));
  if (points.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
  {
    throw InputError("too many points");
  }
  const Scene scene(spheres);

  std::vector<float> ao(points.size());
  parallelFor(static_cast<int>(points.size()), [&](int k) {
    ao[k] = static_cast<float>(ambientOcclusion(scene, points[k], aoRadius, raysSqrt, k));
  });

  const std::string out = args.text("--out");
  std::ofstream file(out, std::ios::binary);
  writeValues(file, ao);
  checkWritten(file, out);
  count = points.size();
  rays = count * raysSqrt * raysSqrt;
}

const char* const kUsage =
  "usage: ParticleAOReferenceAO image --spheres S.bin --size W H --eye x y z --focal x y z\n"
  "           --up x y z --view-angle DEG --parallel 0|1 --parallel-scale S --radius R\n"
  "           --rays-sqrt K --out OUT.bin\n"
  "       ParticleAOReferenceAO points --spheres S.bin --points P.bin --radius R --rays-sqrt K\n"
  "           --out OUT.bin\n";

} // namespace

int main(int argc, char** argv)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string mode = argc > 1 ? argv[1] : "";
  try
  {
    std::uint64_t done = 0, rays = 0;
    if (mode == "image")
    {
      runImage(Arguments(argc, argv,
                 { { "--spheres", 1 }, { "--size", 2 }, { "--eye", 3 }, { "--focal", 3 },
                   { "--up", 3 }, { "--view-angle", 1 }, { "--parallel", 1 },
                   { "--parallel-scale", 1 }, { "--radius", 1 }, { "--rays-sqrt", 1 },
                   { "--out", 1 } }),
        done, rays);
    }
    else if (mode == "points")
    {
      runPoints(Arguments(argc, argv,
                  { { "--spheres", 1 }, { "--points", 1 }, { "--radius", 1 },
                    { "--rays-sqrt", 1 }, { "--out", 1 } }),
        done, rays);
    }
    else
    {
      throw InputError("the first argument must be the mode, image or points");
    }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s %llu, rays %llu, seconds %.3f\n",
      mode == "image" ? "pixels covered" : "points", static_cast<unsigned long long>(done),
      static_cast<unsigned long long>(rays), seconds);
    return 0;
  }
  catch (const InputError& e)
  {
    std::cerr << "ParticleAOReferenceAO: error: " << e.what() << "\n" << kUsage;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "ParticleAOReferenceAO: error: " << e.what() << "\n";
    return 1;
  }
}
