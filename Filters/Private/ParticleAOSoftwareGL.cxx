#include "ParticleAOSoftwareGL.h"

#include <algorithm>
#include <cctype>

namespace particleao
{

bool IsSoftwareGL(const std::string& renderer)
{
  std::string r = renderer;
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* software : { "llvmpipe", "softpipe", "swrast", "swiftshader" })
  {
    if (r.find(software) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

}
