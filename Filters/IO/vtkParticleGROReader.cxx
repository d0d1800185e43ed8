#include "vtkParticleGROReader.h"

#include "ParticleAOElementRadii.h"
#include "ParticleAOLineReader.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <string>
#include <vector>

using particleao::LineReader;

vtkStandardNewMacro(vtkParticleGROReader);

vtkParticleGROReader::vtkParticleGROReader() = default;

vtkParticleGROReader::~vtkParticleGROReader() = default;

namespace
{
// "t= 12.5" in a title (GROMACS writes "... t= %g step= %d"); false when there is none.
bool TitleTime(const std::string& title, double& time)
{
  for (std::size_t p = title.find("t="); p != std::string::npos; p = title.find("t=", p + 1))
  {
    if (p == 0 || title[p - 1] == ' ' || title[p - 1] == '\t')
    {
      std::vector<std::string_view> tokens;
      LineReader::Split(std::string_view(title).substr(p + 2), tokens);
      return !tokens.empty() && LineReader::ParseDouble(tokens[0], time);
    }
  }
  return false;
}

std::string AtomLineExpected(std::size_t i, std::size_t n, std::size_t countLine)
{
  return "atom line " + std::to_string(i + 1) + " of the " + std::to_string(n) + " that line " +
    std::to_string(countLine) + " announces";
}

std::size_t AtomCount(LineReader& reader)
{
  const char* expected = "the number of atoms (line 2 of a GRO frame)";
  reader.Expect(expected);
  const long long n = reader.ToInteger(reader.Line(), expected);
  if (n < 0)
  {
    reader.Fail("negative number of atoms; expected a count >= 0");
  }
  return static_cast<std::size_t>(n);
}

// The box line: 3 numbers (rectangular) or 9 (triclinic), in nm.
void BoxLine(LineReader& reader, std::size_t count, std::size_t countLine, std::vector<double>* box)
{
  const std::string expected = "the box line (3 or 9 numbers in nm) after the " +
    std::to_string(count) + " atoms that line " + std::to_string(countLine) + " announces";
  reader.Expect(expected);
  std::vector<std::string_view> tokens;
  LineReader::Split(reader.Line(), tokens);
  if (tokens.size() != 3 && tokens.size() != 9)
  {
    reader.Fail("found " + std::to_string(tokens.size()) + " fields; expected " + expected);
  }
  for (auto token : tokens)
  {
    const double v = reader.ToDouble(token, expected);
    if (box)
    {
      box->push_back(v);
    }
  }
}
}

bool vtkParticleGROReader::ScanFrames(LineReader& reader)
{
  std::vector<Frame> frames;
  bool titleTimes = true;
  while (reader.Next())
  {
    if (LineReader::IsBlank(reader.Line()) && reader.RestIsBlank())
    {
      break; // blank lines at the end (a blank title is still a title)
    }
    Frame frame;
    frame.Offset = reader.Where().Offset;
    frame.Line = reader.LineNumber();
    frame.Time = static_cast<double>(frames.size());
    double t = 0.0;
    titleTimes = titleTimes && TitleTime(reader.Line(), t);
    if (titleTimes)
    {
      frame.Time = t;
    }
    const std::size_t n = AtomCount(reader);
    const std::size_t countLine = reader.LineNumber();
    for (std::size_t i = 0; i < n; ++i)
    {
      reader.Expect([&] { return AtomLineExpected(i, n, countLine); });
    }
    BoxLine(reader, n, countLine, nullptr);
    frames.push_back(frame);
  }
  for (std::size_t i = 1; titleTimes && i < frames.size(); ++i)
  {
    titleTimes = frames[i].Time > frames[i - 1].Time;
  }
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    if (!titleTimes)
    {
      frames[i].Time = static_cast<double>(i);
    }
    this->AddFrame(frames[i]);
  }
  return frames.size() > 1;
}

void vtkParticleGROReader::ReadFrame(LineReader& reader, const Frame&, vtkPolyData* output)
{
  reader.Expect("the title line of a GRO frame");
  const std::size_t n = AtomCount(reader);
  const std::size_t countLine = reader.LineNumber();

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  // Reserve no more than the file can hold (the count comes from the file; the scan only counted
  // lines): an atom line has at least 20 + 3 * 4 characters and its line ending.
  points->Allocate(static_cast<vtkIdType>(reader.ReserveFor(n, 33)));
  vtkNew<vtkDoubleArray> radius, velocity;
  vtkNew<vtkIntArray> element, id, residue;
  vtkNew<vtkStringArray> atomName, residueName;
  radius->SetName("radius");
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  element->SetName("element");
  id->SetName("id");
  residue->SetName("residue");
  atomName->SetName("atom_name");
  residueName->SetName("residue_name");

  std::size_t width = 8; // %8.3f
  bool velocities = false;
  const char* axes[3] = { "x", "y", "z" };
  for (std::size_t i = 0; i < n; ++i)
  {
    reader.Expect([&] { return AtomLineExpected(i, n, countLine); });
    const std::string& line = reader.Line();
    if (i == 0)
    {
      // Field width = distance between the first two decimal points (GROMACS' rule).
      const std::size_t p1 = line.find('.', 20);
      const std::size_t p2 = p1 == std::string::npos ? p1 : line.find('.', p1 + 1);
      if (p2 != std::string::npos && p2 - p1 >= 4 && p2 - p1 <= 20)
      {
        width = p2 - p1;
      }
      velocities = line.size() >= 20 + 6 * width &&
        !LineReader::IsBlank(reader.Columns(21 + 3 * width, 20 + 6 * width));
    }
    const std::size_t needed = 20 + (velocities ? 6 : 3) * width;
    if (line.size() < needed)
    {
      reader.Fail("the atom line has " + std::to_string(line.size()) + " characters; expected " +
        std::to_string(needed) + " (" + (velocities ? "x y z vx vy vz" : "x y z") +
        " in columns 21-" + std::to_string(needed) + ", " + std::to_string(width) +
        " characters each" + (velocities ? ", velocities as on the first atom line)" : ")"));
    }
    double x[3];
    for (std::size_t k = 0; k < 3; ++k)
    {
      const std::size_t first = 21 + k * width;
      x[k] = reader.ToDouble(reader.Columns(first, first + width - 1), [&] {
        return std::string("the ") + axes[k] + " coordinate in nm in columns " +
          std::to_string(first) + "-" + std::to_string(first + width - 1);
      });
    }
    if (velocities)
    {
      double v[3];
      for (std::size_t k = 0; k < 3; ++k)
      {
        const std::size_t first = 21 + (3 + k) * width;
        v[k] = reader.ToDouble(reader.Columns(first, first + width - 1), [&] {
          return std::string("the velocity v") + axes[k] + " in nm/ps in columns " +
            std::to_string(first) + "-" + std::to_string(first + width - 1);
        });
      }
      velocity->InsertNextTuple(v);
    }
    const std::string_view resName = LineReader::Trim(reader.Columns(6, 10));
    const std::string_view name = LineReader::Trim(reader.Columns(11, 15));
    long long value = 0;
    residue->InsertNextValue(
      LineReader::ParseInteger(reader.Columns(1, 5), value) ? static_cast<int>(value) : -1);
    id->InsertNextValue(
      LineReader::ParseInteger(reader.Columns(16, 20), value) ? static_cast<int>(value) : -1);
    const int z = particleao::ElementFromAtomName(name, resName);
    points->InsertNextPoint(x);
    element->InsertNextValue(z);
    radius->InsertNextValue(particleao::VdWRadius(z) / 10.0); // Å to nm
    atomName->InsertNextValue(std::string(name));
    residueName->InsertNextValue(std::string(resName));
  }
  std::vector<double> box;
  BoxLine(reader, n, countLine, &box);

  output->SetPoints(points);
  auto* pd = output->GetPointData();
  pd->AddArray(radius);
  pd->AddArray(element);
  pd->AddArray(id);
  pd->AddArray(residue);
  pd->AddArray(atomName);
  pd->AddArray(residueName);
  if (velocities)
  {
    pd->AddArray(velocity);
  }
  vtkNew<vtkDoubleArray> boxArray;
  boxArray->SetName("box");
  for (double b : box)
  {
    boxArray->InsertNextValue(b);
  }
  output->GetFieldData()->AddArray(boxArray);
}

void vtkParticleGROReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
