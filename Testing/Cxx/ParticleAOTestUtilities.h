/**
 * @file ParticleAOTestUtilities.h
 * @brief Small helpers shared by ParticleAO's C++ tests: particle sets, data files, checks.
 */
#ifndef ParticleAOTestUtilities_h
#define ParticleAOTestUtilities_h

#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPDBReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace paotest
{

/// ctest's SKIP_RETURN_CODE for tests that cannot run here (never reported as passed).
constexpr int Skip = 125;

/// Failure with a message; tests return the count of failures (0 = pass).
inline int Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAIL: " << what << std::endl;
  }
  return ok ? 0 : 1;
}

/// Uniform random spheres in a box, radius in [rmin, rmax], array "radius".
inline vtkSmartPointer<vtkPolyData> RandomParticles(
  vtkIdType n, double extent, double rmin, double rmax, unsigned seed = 1)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, extent), rad(rmin, rmax);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  radius->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, pos(rng), pos(rng), pos(rng));
    radius->SetValue(i, rad(rng));
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->GetPointData()->AddArray(radius);
  return poly;
}

/// A bundled data file: $PARTICLEAO_DATA/<name> (set by CMake to the source tree's Data/).
inline std::string DataFile(const char* name)
{
  const char* dir = std::getenv("PARTICLEAO_DATA");
  return std::string(dir ? dir : "Data") + "/" + name;
}

/// Atoms of a PDB file with van der Waals radii ("radius", from vtkPDBReader).
inline vtkSmartPointer<vtkPolyData> ReadPDB(const char* name)
{
  vtkNew<vtkPDBReader> reader;
  reader->SetFileName(DataFile(name).c_str());
  reader->Update();
  return reader->GetOutput();
}

/// The last frame of a LAMMPS dump with columns x y z and radius (or diameter), "radius" array.
/// A test helper only: enough for the bundled drum.lammpstrj (the readers are the product's).
inline vtkSmartPointer<vtkPolyData> ReadLAMMPSDumpLastFrame(const char* name)
{
  std::ifstream in(DataFile(name));
  std::string line;
  std::vector<double> xyzr;
  while (std::getline(in, line))
  {
    if (line.rfind("ITEM: ATOMS", 0) != 0)
    {
      continue;
    }
    std::istringstream header(line.substr(11));
    std::vector<std::string> columns;
    for (std::string c; header >> c;)
    {
      columns.push_back(c);
    }
    auto col = [&](const char* n) {
      return int(std::find(columns.begin(), columns.end(), n) - columns.begin());
    };
    const int x = col("x"), y = col("y"), z = col("z"), r = col("radius"), d = col("diameter");
    xyzr.clear();
    while (in.peek() != 'I' && std::getline(in, line))
    {
      std::istringstream row(line);
      std::vector<double> v;
      for (double value; row >> value;)
      {
        v.push_back(value);
      }
      if (v.size() == columns.size())
      {
        xyzr.insert(xyzr.end(), { v[x], v[y], v[z], r < int(v.size()) ? v[r] : 0.5 * v[d] });
      }
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  for (std::size_t i = 0; i < xyzr.size(); i += 4)
  {
    points->InsertNextPoint(xyzr[i], xyzr[i + 1], xyzr[i + 2]);
    radius->InsertNextValue(xyzr[i + 3]);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->GetPointData()->AddArray(radius);
  return poly;
}

/// Spheres of a LAMMPS data file, atom style sphere ("Atoms # sphere": id type diameter density
/// x y z ...), "radius" array. A test helper only, for the bundled data.powerlaw.
inline vtkSmartPointer<vtkPolyData> ReadLAMMPSDataSpheres(const char* name)
{
  std::ifstream in(DataFile(name));
  std::string line;
  while (std::getline(in, line) && line.rfind("Atoms", 0) != 0)
  {
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  while (std::getline(in, line))
  {
    std::istringstream row(line);
    double id, type, diameter, density, x, y, z;
    if (line.empty() || !(row >> id >> type >> diameter >> density >> x >> y >> z))
    {
      if (points->GetNumberOfPoints() > 0)
      {
        break; // the next section
      }
      continue;
    }
    points->InsertNextPoint(x, y, z);
    radius->InsertNextValue(0.5 * diameter);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->GetPointData()->AddArray(radius);
  return poly;
}

/// Counts errors and warnings an object reports, and keeps the last message.
class MessageCounter : public vtkCommand
{
public:
  static MessageCounter* New() { return new MessageCounter; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)++;
    this->Last = data ? static_cast<const char*>(data) : "";
  }
  void Observe(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  int Errors = 0;
  int Warnings = 0;
  std::string Last;
};

/// Per-cell sorted id lists from starts and ids; used to compare grids whose in-cell order
/// differs (atomic slot order).
inline std::vector<std::vector<vtkIdType>> CellSets(vtkIdTypeArray* starts, vtkIdTypeArray* ids)
{
  std::vector<std::vector<vtkIdType>> sets(starts->GetNumberOfValues() - 1);
  for (std::size_t c = 0; c < sets.size(); ++c)
  {
    for (vtkIdType k = starts->GetValue(c); k < starts->GetValue(c + 1); ++k)
    {
      sets[c].push_back(ids->GetValue(k));
    }
    std::sort(sets[c].begin(), sets[c].end());
  }
  return sets;
}

}

#endif
