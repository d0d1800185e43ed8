#include "vtkParticleXYZReader.h"

#include "ParticleAOElementRadii.h"
#include "ParticleAOLineReader.h"

#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <string>
#include <vector>

using particleao::LineReader;

vtkStandardNewMacro(vtkParticleXYZReader);

vtkParticleXYZReader::vtkParticleXYZReader() = default;

vtkParticleXYZReader::~vtkParticleXYZReader() = default;

namespace
{
// The count line of frame `frame` (0-based); the reader is on it.
std::size_t AtomCount(LineReader& reader, std::size_t frame)
{
  std::vector<std::string_view> tokens;
  LineReader::Split(reader.Line(), tokens);
  const long long n = reader.ToInteger(tokens.empty() ? std::string_view() : tokens[0], [&] {
    return "the number of atoms of frame " + std::to_string(frame + 1) +
      (frame > 0 ? " (or the previous frame's count is too small)" : "");
  });
  if (n < 0)
  {
    reader.Fail("negative number of atoms; expected a count >= 0");
  }
  return static_cast<std::size_t>(n);
}

std::string AtomLineExpected(std::size_t i, std::size_t n, std::size_t countLine)
{
  return "atom line " + std::to_string(i + 1) + " of the " + std::to_string(n) + " that line " +
    std::to_string(countLine) + " announces (element x y z)";
}
}

bool vtkParticleXYZReader::ScanFrames(LineReader& reader)
{
  std::size_t frames = 0;
  while (reader.Next())
  {
    if (LineReader::IsBlank(reader.Line()) && reader.RestIsBlank())
    {
      break; // blank lines at the end
    }
    Frame frame;
    frame.Offset = reader.Where().Offset;
    frame.Line = reader.LineNumber();
    frame.Time = static_cast<double>(frames);
    const std::size_t n = AtomCount(reader, frames);
    const std::size_t countLine = reader.LineNumber();
    reader.Expect("the comment line (line 2 of an XYZ frame)");
    for (std::size_t i = 0; i < n; ++i)
    {
      reader.Expect([&] { return AtomLineExpected(i, n, countLine); });
    }
    this->AddFrame(frame);
    ++frames;
  }
  return frames > 1;
}

void vtkParticleXYZReader::ReadFrame(LineReader& reader, const Frame& frame, vtkPolyData* output)
{
  reader.Expect("the number of atoms (line 1 of an XYZ frame)");
  const std::size_t n = AtomCount(reader, static_cast<std::size_t>(frame.Time));
  const std::size_t countLine = reader.LineNumber();
  reader.Expect("the comment line (line 2 of an XYZ frame)");

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  // Reserve no more than the file can hold (the count comes from the file; the scan only counted
  // lines): an atom line "e x y z" has at least 7 characters and its line ending.
  points->Allocate(static_cast<vtkIdType>(reader.ReserveFor(n, 8)));
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  vtkNew<vtkIntArray> element;
  element->SetName("element");
  std::vector<std::string_view> tokens;
  const char* axes[3] = { "the x coordinate in Å (field 2)", "the y coordinate in Å (field 3)",
    "the z coordinate in Å (field 4)" };
  for (std::size_t i = 0; i < n; ++i)
  {
    reader.Expect([&] { return AtomLineExpected(i, n, countLine); });
    LineReader::Split(reader.Line(), tokens);
    if (tokens.size() < 4)
    {
      reader.Fail("found " + std::to_string(tokens.size()) +
        " fields; expected 4 or more (element x y z)");
    }
    double x[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = reader.ToDouble(tokens[1 + k], axes[k]);
    }
    long long number = 0;
    int z = 0;
    if (LineReader::ParseInteger(tokens[0], number))
    {
      z = (number > 0 && number < 119) ? static_cast<int>(number) : 0;
    }
    else
    {
      z = particleao::ElementFromSymbol(tokens[0]);
      z = z ? z : particleao::ElementFromAtomName(tokens[0], "");
    }
    points->InsertNextPoint(x);
    element->InsertNextValue(z);
    radius->InsertNextValue(particleao::VdWRadius(z));
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(radius);
  output->GetPointData()->AddArray(element);
}

void vtkParticleXYZReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
