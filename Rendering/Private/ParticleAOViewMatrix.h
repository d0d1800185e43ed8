/**
 * @file ParticleAOViewMatrix.h
 * @brief When vtkParticleAOMapper takes two view matrices for the same view.
 *
 * Two 4 x 4 matrices (16 doubles) are the same view when no entry differs by more than 1e-6 of
 * the largest entry of `matrix`: such a change moves no point by more than a thousandth of a
 * pixel (below 1000 pixels across). Compared by value, not by modification time: a screenshot
 * (vtkWindowToImageFilter renders through a copy of the camera) or ParaView's LOD actor (which
 * copies its matrix at every render) must not count as a moved view.
 */
#ifndef ParticleAOViewMatrix_h
#define ParticleAOViewMatrix_h

#include <algorithm>
#include <cmath>

namespace particleao
{

inline bool SameViewMatrix(const double matrix[16], const double reference[16])
{
  double largest = 0.0, change = 0.0;
  for (int i = 0; i < 16; ++i)
  {
    largest = std::max(largest, std::abs(matrix[i]));
    change = std::max(change, std::abs(matrix[i] - reference[i]));
  }
  return change <= 1e-6 * largest;
}

}

#endif
